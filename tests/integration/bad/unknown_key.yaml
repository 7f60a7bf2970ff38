# expect: :6: robot_modle: unknown key
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robot_modle: {wheel_radius_mm: 30}
robots:
  - {id: 1, start: {x_mm: 500, y_mm: 500}}
