# What tools/exp/calibrate.py calibrates under in test_calibrate_in_arena: the
# left encoder counts 1 % too many (E_d = 1.01), nothing random, so UMBmark
# must find the ratio of the encoder scales.
name: calibrate
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000], walls: true}
faults:
  encoder_scale: [1.01, 1.0]
robots:
  - id: 1
    start: {x_mm: 500, y_mm: 500, theta_deg: 0}
    tasks: [{straight_mm: 100}]
