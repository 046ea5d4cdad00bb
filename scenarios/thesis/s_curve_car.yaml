# S-curve with curvature jumps (thesis §4.4.6, Fig. 4.77-4.84), car mode: two 90° arcs of 15 m
# radius, left then right, joined without clothoids, so the curvature jumps from 0 to 1/15 to
# -1/15 to 0; 28.8 km/h (0.43 g on the arcs).
name: s_curve_car
description: "S-curve with curvature jumps, car mode (thesis 4.4.6)"
duration: 40
plant_step: 0.001
output_step: 0.005
trajectory:
  generator: s_curve
  mode: car
  speed_kmh: 28.8
  arcs:
    - {radius: 15, angle_deg: 90}
    - {radius: 15, angle_deg: -90}
controller:
  period_s: 0.005
goal_tolerance: 0.1
