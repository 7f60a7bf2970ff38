# expect: :10: robots[1].modes: robot 2: its atmega16 image is not built with mode formation, which formation asks of it (its modes: none, the chip's default); a 16 KB chip's image cannot hold it: run robot 2 on a larger chip
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 4000], y_mm: [0, 2000]}
radio: {range_mm: 5000, period_ms: 100}
robots:
  - id: 1
    start: {x_mm: 1500, y_mm: 1000}
  - id: 2
    firmware: atmega16
    start: {x_mm: 500, y_mm: 1000}
formation: {target: 1, followers: [2], start: line}
