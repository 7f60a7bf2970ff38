# Paper 003's grid commands on the real robot path: R01 runs its atmega16
# image under simavr (built with this grid and its start cell: make GRID=
# START=, tools/launch/run.py), R02 the host build; both drive F/L/R/S on a 7 x 7
# grid of 170 mm cells 100 mm inside the walls (as paper003_drill.yaml).
name: avr_grid
seed: 1
duration_s: 60
arena: {x_mm: [0, 1390], y_mm: [0, 1390], walls: true}
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [100, 100]}
robots:
  - id: 1
    start: {x_mm: 185, y_mm: 185, theta_deg: 90}    # cell (0, 0), facing N
    firmware: atmega16
    tasks:
      - grid: "FFRFFLFS"
  - id: 2
    start: {x_mm: 1205, y_mm: 185, theta_deg: 90}   # cell (6, 0), facing N
    tasks:
      - grid: "FFLFFRFS"
