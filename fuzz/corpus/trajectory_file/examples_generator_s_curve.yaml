# S-curve with curvature jumps (thesis §4.4.6, Fig. 4.72): two 90° arcs of R = 15 m, left then
# right, at 28.8 km/h (a_y = 0.43 g), robot mode.
# Run: omnisteer trajectory scenarios/examples/generator_s_curve.yaml --csv s_curve.csv
trajectory:
  generator: s_curve
  mode: robot
  speed_kmh: 28.8
  arcs:
    - {radius: 15, angle_deg: 90}
    - {radius: 15, angle_deg: -90}
