# Drift experiment without tags: the run of scenarios/drift_tags.yaml (three
# laps of a 6 x 6 grid of 300 mm cells, 1.2 % wheel-size error, 1 % slip)
# with no RFID tags, so nothing corrects the odometry.
name: drift_no_tags
seed: 3
duration_s: 300
arena: {x_mm: [0, 2100], y_mm: [0, 2100], walls: true}
grid: {cols: 6, rows: 6, cell_mm: 300, origin_mm: [150, 150]}
faults:
  encoder_scale: [1.012, 1.012]
  slip_std: 0.01
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 300, theta_deg: 90}
    tasks_repeat: 3
    tasks:
      - grid: "FFFFFRFFFFFRFFFFFRFFFFFR"
