# One robot, one straight 1 m move (integration test: ends within 5 mm).
name: straight
seed: 1
duration_s: 30
arena: {x_mm: [0, 2000], y_mm: [0, 1000], walls: true}
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 500, theta_deg: 0}
    tasks:
      - straight_mm: 1000
