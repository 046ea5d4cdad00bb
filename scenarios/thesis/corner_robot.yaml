# 90° corner at (15, 0), robot mode (thesis §4.4.3.2, Fig. 4.48-4.49): the body keeps its yaw,
# the wheels re-steer by 90° at the kink; the trajectory is driven as it is, only the look-ahead
# is a little longer than in car mode so the robot starts to turn early (Fig. 4.49).
name: corner_robot
description: "90 deg corner at (15, 0), robot mode, driven as it is (thesis 4.4.3.2)"
duration: 40
plant_step: 0.001
output_step: 0.005
trajectory:
  generator: corner
  mode: robot
  replacement: none
  speed_kmh: 5.4
controller:
  period_s: 0.005
  look_ahead_points: 120     # thesis 250; longer than the car mode's 80 (Fig. 4.49)
goal_tolerance: 0.1
