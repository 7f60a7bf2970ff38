# expect: :8: rfid.pattern: more than 128 tags: the firmware's tag map holds 128
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 3000], y_mm: [0, 3000]}
rfid:
  radius_mm: 30
  pattern: {spacing_mm: 100}
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
