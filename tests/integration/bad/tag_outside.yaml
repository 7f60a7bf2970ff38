# expect: :9: rfid.tags[1]: tag 2 at (1500, 200) mm is outside the arena
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
rfid:
  radius_mm: 30
  tags: [{id: 1, x_mm: 100, y_mm: 200},
         {id: 2, x_mm: 1500, y_mm: 200}]
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
