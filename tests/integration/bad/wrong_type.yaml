# expect: :6: robots: expected a list, got a scalar
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots: 3
