# expect: :8: robots[0].firmware: 'atmega8' is not a firmware target (a chip of boards/chips.h: atmega16,
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
robots:
  - id: 1
    firmware: atmega8
    start: {x_mm: 500, y_mm: 500}
