# Clothoid half circle with a special body rotation (thesis §4.4.5.2, Fig. 4.71-4.76): the path
# of clothoid.yaml, with β per user point so that the body makes a three-quarter turn about its own
# axis while it drives the curve (neither car nor robot mode).
name: clothoid_three_quarter_turn
description: "clothoid half circle, the body makes a three quarter turn (thesis 4.4.5.2)"
duration: 60
plant_step: 0.001
output_step: 0.005
trajectory:
  generator: clothoid_half_circle
  speed_kmh: 30
  radius: 40
  clothoid_length: 20
  body_turn: three_quarter
controller:
  period_s: 0.005
goal_tolerance: 0.1
