# 90° corner at (15, 0), car mode (thesis §4.4.3.1, Fig. 4.42-4.47): the corner cannot be driven
# as it is in car mode (the body would only start to turn at the kink), so it is replaced by a
# quarter circle of 5 m radius round the corner (centre (10, -5), the thesis's second option; its
# first, two straight chords, has no curvature, so the body angle would have to jump at the
# chords' kinks). Low constant speed after the acceleration phase, as in Fig. 4.44.
name: corner_car
description: "90 deg corner at (15, 0), car mode on the quarter-circle replacement trajectory (thesis 4.4.3.1)"
duration: 40
plant_step: 0.001
output_step: 0.005
trajectory:
  generator: corner
  mode: car
  replacement: quarter_circle
  radius: 5
  speed_kmh: 5.4
controller:
  period_s: 0.005
goal_tolerance: 0.1
