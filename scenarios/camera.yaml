# Overhead camera (paper 003's "visual GPS"): three robots wearing shape
# markers (R01 triangle, R02 pentagon, R03 hexagon; the camera tells only
# robots 1-3 apart) drive short paths in a 1.2 m arena under the emulated
# camera at 30 fps. The tracker publishes CAMERA_POSES (shape, world
# position, heading, grid cell, quality); see sim/camera/README.md. Camera
# fields not given take the defaults of common/scenario_camera.h (640 x 480,
# 1.6 m up, lens k1 -0.03, noise 2 gray levels).
#   make sim SCENARIO=scenarios/camera.yaml SPEED=max
#   make export LOG=runs/<run>/bus.lcmlog     # CAMERA_POSES.poses.csv: every detection
# (The same file as tests/integration/scenarios/camera.yaml, which the
# integration tests run.)
name: camera
seed: 3
duration_s: 20
arena: {x_mm: [0, 1200], y_mm: [0, 1200], walls: true}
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
