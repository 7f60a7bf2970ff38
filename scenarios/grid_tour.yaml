# Grid experiment, tags variant (paper 003's grid, paper 000's method): one
# robot runs a 40-primitive tour (a spiral with right and left turns) of a
# 7 x 7 grid of 170 mm cells with coarse 360-tick encoders, 1 % random slip,
# unequal wheels (+1 % / -0.5 %) and paper 003's turn error, N(0, 3 deg) per
# turn (docs/algorithms.md, paper 003; the arena turns the robot, the encoders do not
# see it). Tags at the cell centres re-centre it (A2 at each read; grid moves
# are aimed from the estimate). Paper 003's own robots know their cell from
# the overhead camera instead: scenarios/grid_tour_camera.yaml.
# tools/exp/exp_grid.py runs both over 20 seeds, each with the UMBmark
# calibration (tools/exp/calibrate.py) appended.
name: grid_tour
seed: 1
duration_s: 200
arena: {x_mm: [0, 1290], y_mm: [0, 1290], walls: true}
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [50, 50]}
robot_model:
  ticks_per_rev: 360
rfid:
  radius_mm: 30
  reader_offset_mm: 40
  fix_at_entry: true
  cell_centres: true
faults:
  encoder_scale: [1.01, 0.995]
  slip_std: 0.01
  turn_error_std_deg: 3
robots:
  - id: 1
    start: {x_mm: 135, y_mm: 135, theta_deg: 90}    # cell (0, 0), facing N
    tasks:
      - grid: "FFFFFFRFFFFFFRFFFFFFRFFFFFRFFFFRFFFRFFLS"
