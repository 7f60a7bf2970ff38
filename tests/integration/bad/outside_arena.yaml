# expect: :7: robots[0].start: robot at (1200, 500) mm does not fit inside the arena
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots:
  - {id: 1, start: {x_mm: 1200, y_mm: 500}}
