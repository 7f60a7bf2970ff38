# Drift experiment (paper 000, A2). One robot drives four laps of a 6 x 6
# grid of 300 mm cells (about 4.7 minutes) under paper 000's faults: unequal
# wheels (the left encoder counts 1.2 % too many, the right 0.4 % too few),
# 1 % random wheel slip, and paper 000's disturbance: every second an unseen
# push of up to 5 mm in a random direction and a turn of up to 0.5 deg. The
# firmware's wheel base and wheel-diameter ratio come from a UMBmark
# calibration (tools/exp/calibrate.py), which tools/exp/exp_drift.py runs first and
# appends as a calibration section. RFID tags lie on every cell centre,
# every 30 cm along its way (r = 30 mm); at each read the firmware resets
# its position estimate (A2, heading kept), placing the reader r before the
# tag along its way (fix_at_entry, ours: a read fires on entering the
# radius). Grid moves are aimed from the estimate, so a good estimate also
# keeps the robot on its tags. scenarios/drift_no_tags.yaml is the same run
# without tags.
name: drift_tags
seed: 3
duration_s: 400
arena: {x_mm: [0, 2100], y_mm: [0, 2100], walls: true}
grid: {cols: 6, rows: 6, cell_mm: 300, origin_mm: [150, 150]}
rfid:
  radius_mm: 30
  reader_offset_mm: 50          # reader 50 mm ahead of the axle
  fix_at_entry: true
  cell_centres: true
faults:                        # paper 000's stated disturbance, unequal wheels
  encoder_scale: [1.012, 0.996] # left counts 1.2 % too many, right 0.4 % too few
  slip_std: 0.01
  disturbance: {period_s: 1.0, max_mm: 5, max_deg: 0.5}   # paper 000: U[0, 0.5] cm, U[-0.5, 0.5] deg a cycle
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 300, theta_deg: 90}   # cell (0, 0), facing N
    tasks_repeat: 4
    tasks:
      - grid: "FFFFFRFFFFFRFFFFFRFFFFFR"
