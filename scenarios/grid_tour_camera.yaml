# Grid experiment as paper 003 runs it: the robot knows its cell from the
# overhead camera, no tags. The tour, encoders and faults of
# scenarios/grid_tour.yaml (360-tick encoders, 1 % slip, wheels +1 % /
# -0.5 %, turn error N(0, 3 deg) per turn); the camera (640 x 480, 30 fps,
# default noise and distortion) runs in master mode: the command center
# takes the robot's position and heading from CAMERA_POSES and sends it
# position fixes (POSE_FIX_R01). tools/exp/exp_grid.py runs it over 20 seeds
# with the UMBmark calibration (tools/exp/calibrate.py) appended.
name: grid_tour_camera
seed: 1
duration_s: 200
arena: {x_mm: [0, 1290], y_mm: [0, 1290], walls: true}
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [50, 50]}
robot_model:
  ticks_per_rev: 360
faults:
  encoder_scale: [1.01, 0.995]
  slip_std: 0.01
  turn_error_std_deg: 3
robots:
  - id: 1
    start: {x_mm: 135, y_mm: 135, theta_deg: 90}    # cell (0, 0), facing N
    tasks:
      - grid: "FFFFFFRFFFFFFRFFFFFFRFFFFFRFFFFRFFFRFFLS"
camera:
  calibration: oracle   # the renderer's own intrinsics: the figures documented for this scenario were measured so
  fps: 30
  master: true
