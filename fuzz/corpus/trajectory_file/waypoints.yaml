time_step: 0.005
lateral_acceleration_limit_g: 0.5
waypoints:
  - {x: 0,  y: 0,  v: 2.0, beta_deg: 0}
  - {x: 10, y: 10, v: 2.0}
  - {x: 20, y: 0,  v: 2.0, shape: line}
  - {x: 30, y: 5,  v: 0.5, shape: arc}
