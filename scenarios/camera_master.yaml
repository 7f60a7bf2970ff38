# Camera master mode (paper 003's PC as master): the camera scenario
# (camera.yaml) with the left wheel 4 % larger than the firmware thinks and
# 2 % slip, so odometry alone drifts (tens of mm and degrees in 10 s). With
# camera.master the command center takes the robots' positions from
# CAMERA_POSES and sends each robot a position fix (POSE_FIX_Rnn) once a
# status period; the run's summary shows the odometry error that remains.
#   make sim SCENARIO=scenarios/camera_master.yaml SPEED=max
# (The same file as tests/integration/scenarios/camera_master.yaml.)
name: camera_master
seed: 3
duration_s: 20
arena: {x_mm: [0, 1200], y_mm: [0, 1200], walls: true}
faults:
  encoder_scale: [1.04, 1.0]
  slip_std: 0.02
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 300, theta_deg: 0}
    tasks:
      - straight_mm: 500
      - rotate_deg: 90
      - straight_mm: 300
  - id: 2
    start: {x_mm: 900, y_mm: 400, theta_deg: 90}
    tasks:
      - straight_mm: 400
      - rotate_deg: -135
      - straight_mm: 200
  - id: 3
    start: {x_mm: 500, y_mm: 900, theta_deg: 180}
    tasks:
      - rotate_deg: 45
      - straight_mm: 250
camera:
  calibration: oracle   # the renderer's own intrinsics: the figures documented for this scenario were measured so
  fps: 30
  master: true
