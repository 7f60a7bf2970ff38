# expect: :17: init002.fixed_leaders: robot 3 is neither the group leader (1) nor the follower activated first (2, the nearest its slot at the start)
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [-1000, 4000], y_mm: [-2000, 2000]}
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 0, theta_deg: 0}
  - id: 2
    start: {x_mm: 0, y_mm: -500, theta_deg: 0}
  - id: 3
    start: {x_mm: 200, y_mm: -900, theta_deg: 57.29578}
# S002-1's robots and slots: robot 2 is the nearest its slot, so it is activated first (priority 2);
# robot 3 (priority 3) cannot be a fixed 3PLL leader
init002:
  leader: 1
  fixed_leaders: [1, 3]
  fixed_l_des_mm: [1000, 500]
  slots:
    - {id: 2, right_mm: 400, back_mm: 300}
    - {id: 3, right_mm: -400, back_mm: 300}
