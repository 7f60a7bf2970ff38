# S002-1 (paper 002, section 5.1): three robots form a wedge; robot 3 meets
# the 3PLL singularity. The paper's cm are mm x 10 here. make exp-002-kin and
# make exp-002 run it on the arena's kinematic engine (ideal unicycles).
# In the arena (make sim SCENARIO=...) every robot's firmware runs the
# procedure and the laws (firmware/core/robot002.h) on the radio.
name: paper002_wedge
seed: 1
duration_s: 50
tick_ms: 1
status_period_ms: 100
goal: duration
physics: {engine: kinematic, step_ms: 1}   # the paper's dt = 1e-3 s
arena: {x_mm: [-1000, 4000], y_mm: [-2000, 2000], walls: false}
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
    tasks: [{straight_mm: 2500, speed_mm_s: 50}]
  - id: 2
    start: {x_mm: 0, y_mm: -500, theta_deg: 0}
  - id: 3
    start: {x_mm: 200, y_mm: -900, theta_deg: 57.29578}   # 1 rad
init002:
  leader: 1
  head_mm: 10                              # d = 1 cm
  lambda_per_s: [1, 2]
  radius_mm: 130                           # d_safe = 26 cm
  points_mm: [[0, 120], [0, 60], [60, 90]] # A, B (paper), C (ours: A and B are collinear)
  ramp_s: 3
  s_min: 0.2                               # ours: the paper gives no threshold
  s_hysteresis: 0.1
  fixed_leaders: [1, 2]                    # 5.1: robot 3's 3PLL leaders are robots 1 and 2 ...
  fixed_l_des_mm: [1000, 500]              # ... with l^d_13 = 100 cm, l^d_23 = 50 cm
  step_s: 0                                # one step: both followers at once
  min_step_s: 0
  group_size: 2
  slots:
    - {id: 2, right_mm: 400, back_mm: 300}
    - {id: 3, right_mm: -400, back_mm: 300}
