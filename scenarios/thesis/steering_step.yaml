# Steering-angle step (thesis §4.4.1, Fig. 4.30-4.34), robot mode: the motion controller alone
# follows a commanded twist. The robot accelerates to 10 km/h along body x; at t = 5 s the
# direction of its velocity steps by 10 deg, so every wheel's steering target steps by 10 deg
# (robot mode: all four wheels at the same angle, Fig. 2.9). The step passes the PT1 of the
# steering targets (T_steering_angle = 0.05 s) and the super-twisting steering controller.
# Controller: Tab. B.3 except the steering gains of docs/closed_loop.md ("Tuning").
name: steering_step
description: "Steering-angle step of 10 deg at t = 5 s, all wheels, 10 km/h (thesis 4.4.1)"
duration: 8
plant_step: 0.001
output_step: 0.005
initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 0}
command:
  speed_kmh: {type: ramp, value: 0, final_value: 10, start_time: 0.5, duration: 2}
  direction_deg: {type: step, value: 0, final_value: 10, start_time: 5}
  yaw_rate_deg_s: 0
controller:
  period_s: 0.005
