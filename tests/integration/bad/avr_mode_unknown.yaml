# expect: :9: robots[0].modes: 'lead' is not a controller mode (firmware/core/modes/mode_<name>.c: formation,lf,init002)
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 4000], y_mm: [0, 2000]}
robots:
  - id: 1
    board: uno
    modes: [formation, lead]
    start: {x_mm: 500, y_mm: 1000}
