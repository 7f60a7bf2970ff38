# expect: :9: robots[0].board: board uno is an atmega328p (boards/uno.h: BOARD_MCU), not atmega16 (firmware)
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
robots:
  - id: 1
    firmware: atmega16
    board: uno
    start: {x_mm: 500, y_mm: 500}
