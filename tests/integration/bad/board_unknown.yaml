# expect: :8: robots[0].board: 'nosuch' is not a board (boards/nosuch.h does not exist; boards: 
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
robots:
  - id: 1
    board: nosuch
    start: {x_mm: 500, y_mm: 500}
