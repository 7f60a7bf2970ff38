# expect: :12: robots[0].tasks: grid command 3 (F) at cell (6, 0) facing E leaves the 7 x 7 grid
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1290], y_mm: [0, 1290]}
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [50, 50]}
robots:
  - id: 1
    start: {x_mm: 815, y_mm: 135, theta_deg: 0}
    tasks:
      - grid: "FF"
      - grid: "SF"
