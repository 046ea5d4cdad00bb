# Design study 4 (thesis §3.2.4, Fig. 3.21–3.24): slalom at walking pace, the steering angle a
# sine of 25° amplitude and 6 s period at 1 km/h, front Ackermann, rear locked. At this speed
# the tyres hardly roll while they turn: the steering motors must twist the contact patches
# (bore torque). The steering servo is limited to 60 N m (Tab. B.3).
# Thesis: "quite high" steering torques, the input for choosing the steering motors.
name: slalom_1kmh
description: "Slalom at 1 km/h: 25 deg sine steering, 6 s period, front Ackermann (thesis 3.2.4)"
duration: 18
plant_step: 0.001
output_step: 0.005
initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 1}
inputs:
  drive:
    type: speed_servo
    speed_kmh: 1
  steer:
    layout: front_ackermann
    angle_deg: {type: sine, value: 0, amplitude: 25, period: 6, start_time: 0}
