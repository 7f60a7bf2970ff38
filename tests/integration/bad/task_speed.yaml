# expect: :12: robots[0].tasks[1].speed_mm_s: 900 mm/s exceeds robot_model.no_load_speed_mm_s 160
name: bad
seed: 1
duration_s: 5
arena: {x_mm: [0, 3000], y_mm: [0, 3000], walls: true}
robots:
  - id: 1
    start: {x_mm: 400, y_mm: 400, theta_deg: 0}
    tasks:
      - straight_mm: 100
      - straight_mm: 100
        speed_mm_s: 900
