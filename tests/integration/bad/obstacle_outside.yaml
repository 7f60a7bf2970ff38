# expect: :7: obstacles[0]: the wall at (5500, 5000) mm lies wholly outside the arena x [0, 3000], y [0, 3000] mm
name: bad
seed: 1
duration_s: 5
arena: {x_mm: [0, 3000], y_mm: [0, 3000], walls: true}
obstacles:
  - wall: {from_mm: [5000, 5000], to_mm: [6000, 5000], thickness_mm: 200}
robots:
  - id: 1
    start: {x_mm: 400, y_mm: 400, theta_deg: 0}
    tasks:
      - straight_mm: 100
