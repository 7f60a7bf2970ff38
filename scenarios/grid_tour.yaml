# Grid experiment (issue 3, paper 003's arena): one robot runs a 40-primitive
# tour (a spiral with right and left turns) of a 7 x 7 grid of 170 mm cells
# with noisy encoders: coarse 360-tick encoders, 1 % random slip, a 1 %
# wheel-size error (turns calibrated). Tags at the cell centres re-centre it
# (A2 at each read; grid moves are aimed from the estimate). Paper 003 saw
# its robots miss 90 deg turns; tools/exp_grid.py runs this over 20 seeds and
# checks the end cell and the true heading after every turn.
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
  encoder_scale: [1.01, 1.01]
  slip_std: 0.01
  turns_calibrated: true
robots:
  - id: 1
    start: {x_mm: 135, y_mm: 135, theta_deg: 90}    # cell (0, 0), facing N
    tasks:
      - grid: "FFFFFFRFFFFFFRFFFFFFRFFFFFRFFFFRFFFRFFLS"
