# Clothoid half circle (thesis §4.4.5, Fig. 4.56-4.70): a straight, a clothoid into a 40 m arc, the
# half circle, a clothoid out and a straight, at 50 km/h (0.49 g on the arc), car mode (β = 0:
# the body's x-axis along the path). speed_change: brake (§4.4.5.1: a braking or an
# acceleration phase of 20 km/h inside the curve).
name: clothoid_brake
description: "clothoid half circle at 50 km/h, braking by 20 km/h in the curve (thesis 4.4.5.1)"
duration: 60
plant_step: 0.001
output_step: 0.005
trajectory:
  generator: clothoid_half_circle
  mode: car
  speed_kmh: 50
  radius: 40
  clothoid_length: 20
  speed_change: brake
controller:
  period_s: 0.005
goal_tolerance: 0.1
