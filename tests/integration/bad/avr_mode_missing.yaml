# expect: :12: robots[1].modes: robot 2: its atmega328p image is not built with mode lf, which leader_follower asks of it (its modes: formation); add lf to robots[1].modes
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 4000], y_mm: [0, 2000]}
radio: {range_mm: 5000, period_ms: 100}
robots:
  - id: 1
    start: {x_mm: 1500, y_mm: 1000}
  - id: 2
    firmware: atmega328p
    modes: [formation]
    start: {x_mm: 500, y_mm: 1000}
leader_follower:
  leader: 1
  followers: [{id: 2, law: lpsi, l_mm: 1000, phi_deg: 180}]
