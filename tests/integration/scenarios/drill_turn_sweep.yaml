# The Drill with a turn in place beside a passing robot: scenarios/
# paper003_drill.yaml's grid, object and camera, but R1 starts at (2,1)
# facing E, one cell from its role cell (2,2), and R2 at (1,0) facing E,
# diagonally behind R1, its path east through (2,0). R1's L to the north
# swings its back corners (123.1 mm from the axle, 170 mm cells) through
# (1,1), (1,0) and (2,0) (griddrill_turn_sweep()): the command center must
# hold the turn while R2 is in those cells or driving into them, and keep
# R2 out of them while R1 turns. R3 starts at (6,4) facing W (team B).
name: drill_turn_sweep
seed: 1
duration_s: 90
arena: {x_mm: [0, 1390], y_mm: [0, 1390], walls: true}   # 100 mm between the grid and the walls
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [100, 100]}
faults:
  turn_error_std_deg: 3
objects:
  - {name: drill, box: {size_mm: [320, 160], height_mm: 60}, x_mm: 610, y_mm: 695, mass_kg: 0.3, floor_mu: 0.3}
robots:
  - {id: 1, start: {x_mm: 525, y_mm: 355, theta_deg: 0}}      # cell (2, 1), facing E
  - {id: 2, start: {x_mm: 355, y_mm: 185, theta_deg: 0}}      # cell (1, 0), facing E
  - {id: 3, start: {x_mm: 1205, y_mm: 865, theta_deg: 180}}   # cell (6, 4), facing W
camera:
  fps: 30
  master: true
  ref_col: 6
  ref_row: 0
drill:
  object: drill
  planner: d1
  goal_cell: [0, 6]
  tolerance_mm: 85
