# Paper 000 (Cen & Zhou, "Distributed Coordination Control of Multi-Robot
# with Electronic Tags"), experiment S000-1: four followers (robots 2-5)
# keep a formation around a moving target (robot 1) through a narrow road
# between two walls, past one obstacle, on RFID tags every 30 cm. The
# followers know only their encoders, the tags, their range sensors and
# what they hear on the radio; the target's path is unknown to them. The
# command center assigns the slots and starts them in line; the followers
# decide the switches (A9) and tell one another on the radio: to column when
# one finds itself near the road, to wedge once the last one is almost
# through. The paper gives the
# target's start and end, the followers' start positions, the 0-0.5 cm
# disturbance per cycle and the coordination period; everything else
# (walls, obstacle, path, speeds, thresholds) is our assumption, stated in
# docs/paper000.md. Units: mm, degrees (paper: cm).
name: paper000_track
seed: 1
duration_s: 70
tick_ms: 10
status_period_ms: 100

arena: {x_mm: [0, 3000], y_mm: [0, 3000], walls: false}   # Fig. 8's extent; not walls

robot_model:
  wheel_base_mm: 150            # L = 15 cm
  cruise_speed_mm_s: 120
  range_sensors:                # IR rays from the axle centre, body frame
    - {angle_deg: 0, max_range_mm: 600, noise_std_mm: 5}
    - {angle_deg: 40, max_range_mm: 600, noise_std_mm: 5}
    - {angle_deg: -40, max_range_mm: 600, noise_std_mm: 5}
    - {angle_deg: 80, max_range_mm: 600, noise_std_mm: 5}
    - {angle_deg: -80, max_range_mm: 600, noise_std_mm: 5}

obstacles:
  # the narrow road: a wall band y in [1700, 1900] with a gap x in [1250, 1750]
  - wall: {from_mm: [0, 1800], to_mm: [1250, 1800], thickness_mm: 200}      # W1
  - wall: {from_mm: [1750, 1800], to_mm: [3000, 1800], thickness_mm: 200}   # W2
  - box: {x_mm: 675, y_mm: 1125, size_mm: [250, 250]}                       # O1 [550,800] x [1000,1250]

rfid:
  radius_mm: 30                 # r = 3 cm
  pattern: {spacing_mm: 300, offset_mm: [150, 150]}   # tags at (15 + 30 i, 15 + 30 j) cm

faults:
  disturbance: {period_s: 1.0, max_mm: 5, max_deg: 0.5}   # per cycle: U[0, 0.5] cm, U[-0.5, 0.5] deg

radio: {range_mm: 5000, loss_probability: 0.1, latency_ms: 20, period_ms: 100}

formation:
  target: 1
  followers: [2, 3, 4, 5]       # slots 0-3 = the paper's robots 2-5
  start: line
  spacing_mm: 400               # s
  column_spacing_mm: 300        # s_c
  switch:
    by: robots                  # the follower whose condition fires decides (the paper); command_center: ours
    column_within_mm: 300       # -> column once a follower is within 30 cm of W1 or W2
    wedge_below_y_mm: 1750      # -> wedge once robot 5 is within 5 cm of the road's exit face
  cycle_ms: 1000                # T
  v_max_mm_s: 125               # v_max * T = 12.5 cm

goal: duration

robots:
  # the target: (120, 288) -> (120, 230) -> (150, 215) -> (150, 110) -> (180, 5) cm at 6 cm/s
  - id: 1
    start: {x_mm: 1200, y_mm: 2880, theta_deg: -90}
    tasks:
      - {straight_mm: 580, speed_mm_s: 60}
      - {rotate_deg: 63.435}
      - {straight_mm: 335.4, speed_mm_s: 60}
      - {rotate_deg: -63.435}
      - {straight_mm: 1050, speed_mm_s: 60}
      - {rotate_deg: 15.945}
      - {straight_mm: 1092.0, speed_mm_s: 60}
  - {id: 2, start: {x_mm: 800, y_mm: 2400, theta_deg: -90}}
  - {id: 3, start: {x_mm: 2000, y_mm: 2800, theta_deg: -90}}
  - {id: 4, start: {x_mm: 500, y_mm: 2700, theta_deg: -90}}
  - {id: 5, start: {x_mm: 2600, y_mm: 2500, theta_deg: -90}}
