# Acceleration and braking on a straight (thesis §4.4.8, Fig. 4.90-4.95): the reference asks for
# 1 g of acceleration up to 30 km/h and 1 g of braking to a stop, more than the motors give (140 N
# m at each wheel, about 0.9 g for the robot, 0.74 g measured): the drive torques saturate
# (warnings, §4.3.5.3), the speed target follows the braking curve the motors can give, and the
# robot comes to rest at the goal. The body pitches on the tyres and the front wheels unload while
# accelerating, the rear wheels while braking.
name: acceleration_braking
description: "full acceleration to 30 km/h then braking on a straight, 1 g asked (thesis 4.4.8)"
duration: 30
plant_step: 0.001
output_step: 0.005
trajectory:
  generator: acceleration_braking
  mode: car
  speed_kmh: 30
  acceleration_g: 1.0
  deceleration_g: 1.0
  cruise_length: 20
controller:
  period_s: 0.005
goal_tolerance: 0.1
