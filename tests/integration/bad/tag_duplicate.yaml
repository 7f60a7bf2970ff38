# expect: :10: rfid.tags[1]: tag id 7 is used twice
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
rfid:
  radius_mm: 30
  tags:
    - {id: 7, x_mm: 100, y_mm: 200}
    - {id: 7, x_mm: 300, y_mm: 200}
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
