# One robot turning 90 degrees left in place (integration test: within 1 degree).
name: turn
seed: 1
duration_s: 20
arena: {x_mm: [0, 1000], y_mm: [0, 1000], walls: true}
robots:
  - id: 1
    start: {x_mm: 500, y_mm: 500, theta_deg: 0}
    tasks:
      - rotate_deg: 90
