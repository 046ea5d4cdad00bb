# Design study 3 (thesis §3.2.3, Fig. 3.15–3.20): a constant steering angle of 2° at 50 km/h.
# Front Ackermann axle (the inner wheel steers more), rear wheels locked straight; the
# wheel-speed servo holds the wheels at 50 km/h as ADAMS's driver did. Kinematically
# R = L/tan 2° = 28.6 m and v²/R = 0.69 g — beyond the tyres' grip on the front axle, so the
# vehicle runs wide. Thesis: the lateral acceleration swings up; 0.5 g is the stable limit.
name: constant_steer_2deg
description: "Constant 2 deg steering angle at 50 km/h, front Ackermann, rear locked (thesis 3.2.3)"
duration: 20
plant_step: 0.001
output_step: 0.005
initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 50}
inputs:
  drive:
    type: speed_servo
    speed_kmh: 50
  steer:
    layout: front_ackermann
    angle_deg: 2
