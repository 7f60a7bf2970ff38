# expect: :9: robots[0].tasks[1]: needs exactly one of straight_mm, rotate_deg, stop_ms, grid (got 2)
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots:
  - id: 1
    start: {x_mm: 500, y_mm: 500}
    tasks: [{straight_mm: 100}, {straight_mm: 100, rotate_deg: 90}]
