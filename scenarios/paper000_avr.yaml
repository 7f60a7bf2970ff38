# A formation with AVR followers (issue 23): paper 000's laws on R02 and R03,
# each on its ATmega328P image (the Uno board) under simavr, around a
# host-built target R01 that drives 1.2 m, turns 45 deg and drives 0.6 m at
# 60 mm/s. S000-1's robot (wheel base 150 mm), radio (10 % loss, 20 ms), T
# and v_max; a line of spacing 400 mm. No tags, range sensors, obstacles or
# disturbance: the AVR HAL reads neither tags nor range sensors yet
# (docs/hardware.md). make exp-000 AVR=1 (tools/exp/exp_000.py avr) and
# it_paper000 test_formation_avr run it beside the same scenario all host-built.
name: paper000_avr
seed: 1
duration_s: 40
tick_ms: 10
status_period_ms: 100
goal: duration
arena: {x_mm: [0, 3000], y_mm: [0, 3000], walls: false}
robot_model:
  wheel_base_mm: 150
  cruise_speed_mm_s: 120
radio: {range_mm: 5000, loss_probability: 0.1, latency_ms: 20, period_ms: 100}
formation:
  target: 1
  followers: [2, 3]
  start: line
  spacing_mm: 400
  cycle_ms: 1000
  v_max_mm_s: 125
robots:
  - id: 1
    start: {x_mm: 1500, y_mm: 600, theta_deg: 90}
    tasks:
      - {straight_mm: 1200, speed_mm_s: 60}
      - {rotate_deg: 45}
      - {straight_mm: 600, speed_mm_s: 60}
  - {id: 2, board: uno, modes: [formation], start: {x_mm: 1850, y_mm: 500, theta_deg: 90}}
  - {id: 3, board: uno, modes: [formation], start: {x_mm: 1150, y_mm: 500, theta_deg: 90}}
