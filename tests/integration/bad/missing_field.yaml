# expect: :3: duration_s: missing (required)
# The required duration_s is absent; the error points at the top mapping.
name: bad
seed: 1
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
