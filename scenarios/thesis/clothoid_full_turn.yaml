# Clothoid half circle with a special body rotation (thesis §4.4.5.2, Fig. 4.71-4.76): the path
# of clothoid.yaml, with β per user point so that the body makes a full turn about its own
# axis while it drives the curve (neither car nor robot mode).
name: clothoid_full_turn
description: "clothoid half circle, the body makes a full turn (thesis 4.4.5.2)"
duration: 60
plant_step: 0.001
output_step: 0.005
trajectory:
  generator: clothoid_half_circle
  speed_kmh: 30
  radius: 40
  clothoid_length: 20
  body_turn: full
controller:
  period_s: 0.005
  # the wheels flip at the ±135° stops: diagonal pairs one after the other (their yaw moments
  # cancel; docs/closed_loop.md); no slowing through the stops, which would slow the body's turn
  # with the path and let the body angle lag (0.37 rad instead of 0.24 rad)
  flips: {staggered: true, first_angle_deg: 100, last_angle_deg: 125, slow_margin_deg: 0}
goal_tolerance: 0.1
