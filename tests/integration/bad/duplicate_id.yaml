# expect: :8: robots[1]: id 1 is used twice
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
  - {id: 1, start: {x_mm: 1500, y_mm: 500}}
