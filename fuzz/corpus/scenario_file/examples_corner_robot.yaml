# 90° corner at (15, 0) in robot mode (thesis §4.4.3, Fig. 4.42 ff.): straight pieces with a kink
# at the corner. The body yaw stays fixed (φ = ψ − β = 0): β = 0 on the first leg and 90° on the
# second; at a kink the builder keeps φ continuous, so the second leg starts at β = 90°. The robot
# slows to 0.3 m/s at the corner, where all four wheels re-steer by 90° (reported as a warning).
# Run: omnisteer trajectory scenarios/examples/corner_robot.yaml --csv corner.csv
time_step: 0.005
waypoints:
  - {x: 0,  y: 0,  v: 0.0, beta_deg: 0}
  - {x: 12, y: 0,  v: 1.5, beta_deg: 0}
  - {x: 15, y: 0,  v: 0.3, beta_deg: 0}
  - {x: 15, y: 3,  v: 1.5, beta_deg: 90, shape: line}
  - {x: 15, y: 15, v: 0.0, beta_deg: 90}
