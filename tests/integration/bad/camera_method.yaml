# expect: :13: camera.method: 'bbox' must be calibrated or paper
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1390], y_mm: [0, 1390], walls: true}
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [100, 100]}
objects:
  - {name: drill, box: {size_mm: [320, 160], height_mm: 60}, x_mm: 610, y_mm: 695, mass_kg: 0.3, floor_mu: 0.3}
robots:
  - {id: 1, start: {x_mm: 355, y_mm: 185, theta_deg: 90}}
  - {id: 2, start: {x_mm: 1035, y_mm: 185, theta_deg: 90}}
  - {id: 3, start: {x_mm: 1205, y_mm: 695, theta_deg: 180}}
camera: {fps: 30, master: true, ref_col: 6, ref_row: 0, method: bbox}
drill: {object: drill, planner: d1, goal_cell: [0, 6]}
