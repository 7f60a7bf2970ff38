# expect: :5: tick_ms: 0 is out of range [1, 100]
name: bad
seed: 1
duration_s: 10
tick_ms: 0
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
