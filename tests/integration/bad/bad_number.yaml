# expect: :9: robots[0].start.x_mm: expected a number, got '12abc'
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots:
  - id: 1
    start:
      x_mm: 12abc
      y_mm: 500
