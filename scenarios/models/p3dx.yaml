# Robot model: Pioneer 3-DX (MobileRobots / Adept), the robot of paper 001
# (Kuppan Chetty, Singaperumal & Nagarajan). A scenario names it with
# `robot_model: p3dx` (common/scenario.c reads models/NAME.yaml next to the
# scenario file; tools/launch/run.py writes it out into the run's scenario.yaml);
# the keys are those of a scenario's robot_model section.
#
# Sources: Pioneer 3 Operations Manual (MobileRobots Inc., version 5, 2007),
# specification table: wheel diameter 195 mm, body 455 x 381 x 237 mm,
# 9 kg, top speed 1.2 m/s (1200 mm/s), rotation 300 deg/s, 500-tick motor
# encoders behind a 38.3:1 gearbox, eight front sonars at 0 +-10, +-30,
# +-50, +-90 deg (range 0.15-5 m). Ours, not in the manual: the wheel base
# (axle track, centre to centre) is the body width less one tyre width,
# 381 - 50 = ~330 mm; the stall torque is sized so a 9 kg robot reaches its
# top speed briskly without spinning its wheels (traction ~30 N a wheel
# x 97.5 mm = ~2.9 N m at mu 1); the encoder is counted on one edge
# per line (500 x 38.3 = 19150 counts a wheel turn), since x4 quadrature
# (76600) is beyond the loader's ticks_per_rev limit of 65535.
# Paper 001's follower needs ~230 mm/s on the leader's 2.3 m circle at
# phi = 270 deg (1000 mm out): far inside 1200, while the default model's
# 160 mm/s no-load speed cannot.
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
ticks_per_rev: 19150
cruise_speed_mm_s: 400
range_sensors:
  - {angle_deg: 90, max_range_mm: 5000, noise_std_mm: 10}
  - {angle_deg: 50, max_range_mm: 5000, noise_std_mm: 10}
  - {angle_deg: 30, max_range_mm: 5000, noise_std_mm: 10}
  - {angle_deg: 10, max_range_mm: 5000, noise_std_mm: 10}
  - {angle_deg: -10, max_range_mm: 5000, noise_std_mm: 10}
  - {angle_deg: -30, max_range_mm: 5000, noise_std_mm: 10}
  - {angle_deg: -50, max_range_mm: 5000, noise_std_mm: 10}
  - {angle_deg: -90, max_range_mm: 5000, noise_std_mm: 10}
