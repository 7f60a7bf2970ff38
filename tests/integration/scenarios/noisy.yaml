# Two robots with every noise source on (integration test of determinism):
# encoder scale error and slip, paper 000's disturbance, RFID misses and
# false reads, noisy range sensors.
name: noisy
seed: 11
duration_s: 15
arena: {x_mm: [0, 2000], y_mm: [0, 2000], walls: true}
robot_model:
  range_sensors:
    - {angle_deg: 0, max_range_mm: 800, noise_std_mm: 5}
    - {angle_deg: 90, max_range_mm: 800, noise_std_mm: 5}
rfid:
  radius_mm: 30
  miss_probability: 0.2
  false_read_probability: 0.01
  pattern: {spacing_mm: 200}
faults:
  encoder_scale: [1.005, 0.995]
  slip_std: 0.02
  disturbance: {period_s: 1.0, max_mm: 5, max_deg: 0.5}
robots:
  - id: 1
    start: {x_mm: 500, y_mm: 500, theta_deg: 0}
    tasks: [{straight_mm: 800}, {rotate_deg: 90}, {straight_mm: 400}]
  - id: 2
    start: {x_mm: 1500, y_mm: 1500, theta_deg: 180}
    tasks: [{straight_mm: 600}, {rotate_deg: -90}]
