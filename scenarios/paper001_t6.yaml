# S001-T6 (paper 001, Table 1 row 6: l^d 1000 mm, phi^d 135 deg) in the
# ODE arena with the robots' own firmware: R1 leads by SafeWander (160 mm/s,
# 4 deg/s: a 2292 mm circle about (0, 2292)), R2 follows with eq 3 (k1 = k2 =
# 0.5515 1/s [paper], h = 114 mm [ours, by the robot's geometry,
# not fitted: the front edge of the body; the P3-DX model's axle sits a
# quarter body length ahead of its centre, 455/2 - 455/4 = 114 mm]) on R1's state heard on the radio
# every 200 ms (5 Hz [paper]), 5 % of them lost [ours], and its own odometry
# with 1 % slip per wheel and tick [ours]. R2 starts at its reference point
# shifted by (-200, +150) mm with a heading offset of 0.2 rad (11.46 deg)
# [ours]. Differences from the paper's set-up, and why: the law runs every
# 10 ms control tick on the last heard state brought up to now by its age
# (predict: ours), not as a 5 Hz zero-order hold; the leader's circle comes
# from its wander behaviour in closed loop on its wheel speed controllers
# over ODE, not an exact path. Role switching on, as the paper's table
# reports errors "before and after switching of roles" [paper]: R2 asks for
# the lead when a return within +-45 deg is closer than 800 mm, R1 grants
# and follows it at phi^d + 180 deg (eq 4), R2 leads by its behaviours and
# hands the lead back after 2 s with nothing within 800 mm [T_clear ours].
# What makes it switch [ours, by a rule, not fitted; the paper says only
# "obstacle ... in the follower path"]: one box of the paper's smaller size,
# 200 x 180 mm (400 mm high), its long side along the follower's path,
# beside the path the follower's reference point runs on the leader's ideal
# circle, at the place it reaches at t = 75 s (the middle of the 30-120 s
# statistics window), on the side away from the leader, its near edge on
# the follower's body edge (centre 381/2 + 180/2 = 280.5 mm off the path):
# in the follower's sonars' reach, outside the leader's lane in every row.
# tools/exp/exp_001.py table_box() computes it and checks this file's box.
# Statistics over t in [30, 120] s, before the grant and after it: make
# exp-001 (tools/exp/exp_001.py). Rows 1 and 2 (and 3 and 4) of
# the paper are the same set-up; ours differ by the seed.
name: paper001_t6
seed: 6
duration_s: 120
goal: duration
tick_ms: 10
status_period_ms: 100
arena: {x_mm: [-4500, 4500], y_mm: [-2500, 7000], walls: false, substep_ms: 2}
robot_model: p3dx
faults: {slip_std: 0.01}
obstacles:
  - box: {x_mm: -1447, y_mm: 2141, size_mm: [200, 180], theta_deg: 120, height_mm: 400}
radio: {range_mm: 20000, loss_probability: 0.05, latency_ms: 0, period_ms: 200}
robots:
  - id: 1
    start: {x_mm: 0, y_mm: 0, theta_deg: 0}
  - id: 2
    start: {x_mm: -956.1, y_mm: 847.2, theta_deg: 11.46}
leader_follower:
  leader: 1
  followers: [{id: 2, l_mm: 1000, phi_deg: 135}]
  k_per_s: 0.5515
  h_mm: 114
  predict: true
  role_switching: true
