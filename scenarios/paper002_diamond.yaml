# S002-2 (paper 002, section 5.2): five robots are initialised into a diamond
# in two steps of 30 s (robots 2 and 3, then 4 and 5), with the reactive
# Scheme 1 for pairs. The paper's cm are mm x 10 here. make exp-002-kin and
# make exp-002 run it on the arena's kinematic engine, as written and with guard: true.
# In the arena (make sim SCENARIO=...) every robot's firmware runs the
# procedure and the laws (firmware/core/robot002.h) on the radio.
name: paper002_diamond
seed: 1
duration_s: 80
tick_ms: 1
status_period_ms: 100
goal: duration
physics: {engine: kinematic, step_ms: 1}
arena: {x_mm: [-1000, 5000], y_mm: [-2500, 2500], walls: false}
# The paper's robots are unicycles with no size but r: ours are small ones
# (20 mm wheel base, 70 x 70 mm body, disc radius 50 mm) whose wheels reach
# the paper's speeds (up to ~4.7 m/s and ~250 rad/s in its first ms).
robot_model: {wheel_radius_mm: 10, wheel_base_mm: 20, wheel_width_mm: 4, chassis_length_mm: 70,
              chassis_width_mm: 70, no_load_speed_mm_s: 5000, ticks_per_rev: 4096}
# every robot hears every other each tick (the paper's robots know each other's poses)
radio: {range_mm: 100000, loss_probability: 0, latency_ms: 0, period_ms: 1}
robots:
  - id: 1                                  # group leader: straight at v1 = 5 cm/s
    start: {x_mm: 300, y_mm: 0, theta_deg: 0}
    tasks: [{straight_mm: 4000, speed_mm_s: 50}]
  - id: 2
    start: {x_mm: 0, y_mm: 0, theta_deg: 0}
  - id: 3
    start: {x_mm: 100, y_mm: 500, theta_deg: 0}
  - id: 4
    start: {x_mm: 1500, y_mm: 1800, theta_deg: 114.59156}  # 2 rad
  - id: 5
    start: {x_mm: 1500, y_mm: -1500, theta_deg: 90}
init002:
  leader: 1
  head_mm: 10
  lambda_per_s: [1, 2]                     # not given for 5.2: 5.1's (ours)
  radius_mm: 110                           # d_safe = 22 cm
  points_mm: [[0, 120], [0, 60], [60, 90]] # as 5.1 (ours)
  ramp_s: 3
  s_min: 0.2
  s_hysteresis: 0.1
  deltas_mm: [60, 60]                      # Scheme 1 margins (ours: ~0.25 * 2r)
  step_s: 30                               # the paper's step
  group_size: 2
  guard: false                             # ours; make exp-002(-kin) also runs a copy with true
  slots:
    - {id: 2, right_mm: 850, back_mm: 400}
    - {id: 3, right_mm: -850, back_mm: 400}
    - {id: 4, right_mm: 0, back_mm: 400}
    - {id: 5, right_mm: 0, back_mm: 800}
