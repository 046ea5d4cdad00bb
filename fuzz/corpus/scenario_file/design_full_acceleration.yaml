# Design study 1 (thesis §3.2.1, Fig. 3.8–3.12): full acceleration from rest to top speed.
# The pre-study vehicle: Ackermann front axle held straight, rear wheels locked straight; every
# motor at its 20 N m peak (140 N m at the wheel through the 7:1 gear), the motor's torque–speed
# curve cuts the torque above its base speed and at the 50 km/h top speed.
# Thesis: ≈ 0.85 g peak acceleration, ≈ 10 % slip at the front wheels, less at the rear.
name: full_acceleration
description: "Full acceleration from rest to top speed on a flat road, mu = 1 (thesis 3.2.1)"
duration: 20
plant_step: 0.001
output_step: 0.005
initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 0}
inputs:
  drive:
    type: torque
    motor_torque_nm: 20
  steer:
    layout: front_ackermann
    angle_deg: 0
