# expect: :4: duration_s: expected a number, got '10'
name: bad
seed: 1
duration_s: "10"
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
