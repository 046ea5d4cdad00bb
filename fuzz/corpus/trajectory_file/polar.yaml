mode: robot
polar:
  start: {x: 0, y: 0, v: 0.5, beta_deg: 0}
  points:
    - {distance: 15, direction_deg: 0, v: 2.0, beta_deg: 0, shape: auto}
    - {distance: 10, direction_deg: 45, v: 2.0, beta_deg: 10, shape: arc}
    - {distance: 5, direction_deg: 90, v: 0.3, shape: line}
