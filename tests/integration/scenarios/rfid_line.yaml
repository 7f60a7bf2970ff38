# One robot drives 1 m along y = 500 over three tags (integration test of
# where and when RFID reads fire): tag 1 on its line, tag 2 20 mm beside it
# (inside the 30 mm radius), tag 3 100 mm beside it (never read).
name: rfid_line
seed: 1
duration_s: 20
arena: {x_mm: [0, 1600], y_mm: [0, 1000], walls: true}
rfid:
  radius_mm: 30
  reader_offset_mm: 40
  tags:
    - {id: 1, x_mm: 800, y_mm: 500}
    - {id: 2, x_mm: 1100, y_mm: 520}
    - {id: 3, x_mm: 1200, y_mm: 600}
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 500, theta_deg: 0}
    tasks:
      - straight_mm: 1000
