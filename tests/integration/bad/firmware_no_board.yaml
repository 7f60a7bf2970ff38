# expect: :8: robots[0].firmware: atmega644p has no default board (boards/chips.h): name one with board:
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
robots:
  - id: 1
    firmware: atmega644p
    start: {x_mm: 500, y_mm: 500}
