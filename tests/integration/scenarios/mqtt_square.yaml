# Paper 003's Wi-Fi chain on two robots: R01 and R02 on their ATmega16 images under simavr, each UART behind
# an ESP8266 relay (build/bin/relay), through the run's Mosquitto broker to the command center's MQTT bridge;
# R03 host-built on the bus as usual. Each drives 600 mm and turns 90 deg left, twice.
name: mqtt_square
seed: 1
duration_s: 60
tick_ms: 10
status_period_ms: 100

arena:
  x_mm: [0, 3000]
  y_mm: [0, 3000]
  walls: true
  substep_ms: 2

robot_model:
  wheel_radius_mm: 30
  wheel_base_mm: 120
  ticks_per_rev: 1440
  mass_kg: 0.5
  no_load_speed_mm_s: 160
  stall_torque_mNm: 25
  cruise_speed_mm_s: 120

robots:
  - id: 1
    firmware: atmega16
    link: mqtt            # UART -> relay -> broker -> mqtt-bridge -> the bus
    start: {x_mm: 400, y_mm: 400, theta_deg: 0}
    tasks_repeat: 2
    tasks:
      - straight_mm: 600
      - rotate_deg: 90
  - id: 2
    firmware: atmega16
    link: mqtt
    start: {x_mm: 1800, y_mm: 400, theta_deg: 0}
    tasks_repeat: 2
    tasks:
      - straight_mm: 600
      - rotate_deg: 90
  - id: 3
    start: {x_mm: 1100, y_mm: 1700, theta_deg: 0}
    tasks_repeat: 2
    tasks:
      - straight_mm: 600
      - rotate_deg: 90
