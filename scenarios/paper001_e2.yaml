# S001-E2 (paper 001, experiment 2) in the ODE arena with the robots' own
# firmware: R1 leads by SafeWander (160 mm/s, 4 deg/s) and AvoidObstacle
# (800 mm [paper], +-45 deg sector and 30 deg/s turn [ours]); R2 keeps
# l^d 900 mm, phi^d 270 deg [paper] with eq 3 (k1 = k2 = 0.5515 1/s
# [paper], h = 50 mm [ours]) on R1's state heard at 5 Hz [paper];
# ideal odometry and no radio loss (the design notes' ideal run; make exp-001
# ARENA=1 also runs it with 1 % wheel slip per tick and 5 % loss).
# R2 starts at l = 1019 mm, phi = 258 deg [paper]: (-212, -997), heading 0.
# Role switching [paper, section 3]: R2 sends LEAD_REQUEST when a return
# within +-45 deg is closer than 800 mm, R1 grants and follows R2 at
# phi^d 90 deg (eq 4), R2 leads by its behaviours and sends LEAD_RELEASE
# after 2 s with nothing within 800 mm on any sonar [T_clear ours]. The
# obstacles' sizes are the paper's; their places [ours, as the design notes ask]
# put R2's first detection near the paper's 8.4 s and 26 s; 400 mm high
# [ours: the paper gives no height; the range rays leave the P3-DX's
# chassis centre, ~150 mm up, and pass over the arena's default 100 mm].
# Times and settling: make exp-001 ARENA=1 (tools/exp/exp_001.py --arena).
name: paper001_e2
seed: 1
duration_s: 40
goal: duration
tick_ms: 10
status_period_ms: 100
arena: {x_mm: [-6000, 6000], y_mm: [-4000, 6000], walls: true, substep_ms: 2}
robot_model: p3dx
radio: {range_mm: 20000, loss_probability: 0, latency_ms: 0, period_ms: 200}
obstacles:
  - box: {x_mm: 2600, y_mm: -310, size_mm: [550, 400], height_mm: 400}
  - box: {x_mm: 1323, y_mm: 3398, size_mm: [200, 180], height_mm: 400}
robots:
  - id: 1
    start: {x_mm: 0, y_mm: 0, theta_deg: 0}
  - id: 2
    start: {x_mm: -212, y_mm: -997, theta_deg: 0}
leader_follower:
  leader: 1
  followers: [{id: 2, l_mm: 900, phi_deg: 270}]
  k_per_s: 0.5515
  h_mm: 50
  predict: true
  role_switching: true
