# Paper 003's Drill over its own Wi-Fi chain (docs/mqtt.md): the layout,
# object, camera and plan of paper003_drill.yaml, but the three robots are
# Spark V boards (ATmega16 at 7.3728 MHz, boards/sparkv.h) running their real
# images under simavr, each UART behind an ESP8266 relay (build/bin/relay),
# through the run's Mosquitto broker to the command center's MQTT bridge:
# every grid command and camera fix travels cc -> LCM -> mqtt-bridge ->
# broker -> relay -> UART, every status back. On the wall clock, like
# --avr-serial: tools/launch/run.py scenarios/paper003_drill_mqtt.yaml --speed 1
# (tools/log/chain_log.py RUN_DIR: command-to-motion latency, messages per topic).
# The run ends when the Drill is done: 53 s of wall time here at load 5.
# duration_s (ours) leaves room for a loaded machine: with the two cores
# shared by about ten busy processes, placing the robots took 90 s instead
# of 33 and a 120 s run ended with the object half-way.
name: paper003_drill_mqtt
seed: 1
duration_s: 300
arena: {x_mm: [0, 1390], y_mm: [0, 1390], walls: true}   # 100 mm between the grid and the walls
grid: {cols: 7, rows: 7, cell_mm: 170, origin_mm: [100, 100]}
faults:
  turn_error_std_deg: 3
objects:
  - {name: drill, box: {size_mm: [320, 160], height_mm: 60}, x_mm: 610, y_mm: 695, mass_kg: 0.3, floor_mu: 0.3}
robots:
  - {id: 1, firmware: atmega16, board: sparkv, link: mqtt, start: {x_mm: 355, y_mm: 185, theta_deg: 90}}    # cell (1, 0), N
  - {id: 2, firmware: atmega16, board: sparkv, link: mqtt, start: {x_mm: 1035, y_mm: 185, theta_deg: 90}}   # cell (5, 0), N
  - {id: 3, firmware: atmega16, board: sparkv, link: mqtt, start: {x_mm: 1205, y_mm: 695, theta_deg: 180}}  # cell (6, 3), W
camera:
  fps: 30
  master: true
  ref_col: 6
  ref_row: 0
drill:
  object: drill
  planner: d1
  goal_cell: [0, 6]
  tolerance_mm: 85
