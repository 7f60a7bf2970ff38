# expect: :8: robots[0]: link: mqtt without firmware or board: the relay carries an AVR's UART
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
robots:
  - id: 1
    link: mqtt
    start: {x_mm: 500, y_mm: 500}
