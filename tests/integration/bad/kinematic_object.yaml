# expect: :8: objects: needs the ODE engine (physics: {engine: ode}); the kinematic one has none
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 2000], y_mm: [0, 1000]}
physics: {engine: kinematic, step_ms: 1}
objects:
  - {name: drill, box: {size_mm: [300, 140]}, x_mm: 1450, y_mm: 500}
robots:
  - id: 1
    start: {x_mm: 300, y_mm: 500, theta_deg: 0}
