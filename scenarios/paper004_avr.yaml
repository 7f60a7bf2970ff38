# S004-1 with its four followers on ATmega328P images (issue 23 part 2):
# robots 2..5 each on its Uno image (modes: [lf]) under simavr in lockstep,
# the leader robot 1 host-built. As scenarios/paper004_s1.yaml (its leader
# on the polyline (0,0)-(6,0)-(10,3)-(16,3) m by pure pursuit at 300 mm/s,
# turning at most 6 deg/s; followers k = 1..4 in the wedge of 600 mm steps
# by l-psi, k = 1 1/s, d = 150 mm; 10 Hz states, 5 % lost; 1 % wheel slip;
# the P3-DX's geometry, encoders and motor), but without the box and the
# eight sonars (ours): the AVR HAL reads no range sensor
# (firmware/port/avr/hal_avr.c), and the robot model is the scenario's,
# so no robot sees an obstacle and the formation stays a wedge for the
# whole run; the column at the box is not exercised here. Each image is
# built for this scenario (tools/launch/run.py: make firmware PROFILE= this
# file, ROBOT_ID=, START= its start pose): robot-profile writes its
# leader-follower configuration as the host robot takes it
# (ROBOT_P_LF_CFG, modes/mode_lf.h). mode: distributed here; make exp-004
# AVR=1 (tools/exp/exp_004.py --avr) runs it centralized too, each beside
# the same scenario all host-built; it_lf test_lf_avr runs it short.
name: paper004_avr
seed: 1
duration_s: 60
goal: duration
tick_ms: 10
status_period_ms: 100
arena: {x_mm: [-4000, 18000], y_mm: [-3000, 6000], walls: true, substep_ms: 2}
robot_model:
  wheel_radius_mm: 97.5
  wheel_base_mm: 330
  wheel_width_mm: 50
  chassis_length_mm: 455
  chassis_width_mm: 381
  chassis_height_mm: 237
  mass_kg: 9.0
  no_load_speed_mm_s: 1200
  stall_torque_mNm: 2500
  wheel_mu: 1.0
  ticks_per_rev: 3830
  cruise_speed_mm_s: 400
faults: {slip_std: 0.01}
radio: {range_mm: 30000, loss_probability: 0.05, latency_ms: 0, period_ms: 100}
robots:
  - id: 1
    start: {x_mm: -150, y_mm: 0, theta_deg: 0}
  - {id: 2, board: uno, modes: [lf], start: {x_mm: -1200, y_mm: 800, theta_deg: 0}}
  - {id: 3, board: uno, modes: [lf], start: {x_mm: -1200, y_mm: -400, theta_deg: 0}}
  - {id: 4, board: uno, modes: [lf], start: {x_mm: -1800, y_mm: 1400, theta_deg: 0}}
  - {id: 5, board: uno, modes: [lf], start: {x_mm: -1800, y_mm: -1000, theta_deg: 0}}
leader_follower:
  leader: 1
  followers: [{id: 2, law: lpsi}, {id: 3, law: lpsi}, {id: 4, law: lpsi}, {id: 5, law: lpsi}]
  mode: distributed
  wedge: {back_mm: 600, side_mm: 600, column_mm: 800, clear_ms: 2000, obstacle_mm: 1000}
  path: [{x_mm: 0, y_mm: 0}, {x_mm: 6000, y_mm: 0}, {x_mm: 10000, y_mm: 3000}, {x_mm: 16000, y_mm: 3000}]
  path_mm_s: 300
  lookahead_mm: 500
  path_max_deg_s: 6
  k_per_s: 1
  h_mm: 150
  max_mm_s: 500
  max_deg_s: 85.94
  wander_mm_s: 100
  avoid_deg_s: 60
  guard_mm: 500
  predict: true
