# expect: :9: robots[0].start: a robot with grid tasks must start within 10 mm of a cell centre
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1290], y_mm: [0, 1290]}
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [50, 50]}
robots:
  - id: 1
    start: {x_mm: 170, y_mm: 135, theta_deg: 0}
    tasks: [{grid: "FL"}]
