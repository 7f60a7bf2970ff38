# Drift experiment (issue 3, after paper 000 A2). One robot drives three laps
# of a 6 x 6 grid of 300 mm cells (about 3.5 minutes) with a 1.2 % wheel-size
# error on both encoders and 1 % random slip. RFID tags lie on every cell
# centre, i.e. every 30 cm along its way (r = 30 mm): the firmware resets its
# position estimate at each read (A2) and, with heading_fix, corrects its
# heading from the way between fixes (our extension, firmware/core/headfix.h).
# Grid moves are aimed from the estimate (re-centred at every cell), so a good
# estimate also keeps the robot on its tags. scenarios/drift_no_tags.yaml is
# the same run without tags; tools/exp_drift.py runs both and plots them.
name: drift_tags
seed: 3
duration_s: 300
arena: {x_mm: [0, 2100], y_mm: [0, 2100], walls: true}
grid: {cols: 6, rows: 6, cell_mm: 300, origin_mm: [150, 150]}
rfid:
  radius_mm: 30
  reader_offset_mm: 50          # reader 50 mm ahead of the axle
  heading_fix: true            # our extensions (see the comment above)
  fix_at_entry: true
  cell_centres: true
faults:
  encoder_scale: [1.012, 1.012]
  slip_std: 0.01
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 300, theta_deg: 90}   # cell (0, 0), facing N
    tasks_repeat: 3
    tasks:
      - grid: "FFFFFRFFFFFRFFFFFRFFFFFR"
