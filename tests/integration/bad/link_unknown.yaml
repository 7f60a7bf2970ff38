# expect: :9: robots[0].link: 'wifi' is not a link (direct, mqtt)
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
robots:
  - id: 1
    firmware: atmega16
    link: wifi
    start: {x_mm: 500, y_mm: 500}
