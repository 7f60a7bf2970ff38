# Two robots, a short move each: used for fault-injection tests.
name: short
seed: 7
duration_s: 30
arena: {x_mm: [0, 2000], y_mm: [0, 2000], walls: true}
robots:
  - id: 1
    start: {x_mm: 400, y_mm: 400, theta_deg: 0}
    tasks:
      - straight_mm: 300
      - rotate_deg: -45
  - id: 2
    start: {x_mm: 400, y_mm: 1200, theta_deg: 90}
    tasks:
      - straight_mm: 300
