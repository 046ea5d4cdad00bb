# A short closed-loop straight (car mode, 5 m at up to 6 km/h): a few seconds simulated, so a sweep
# of it runs in well under a second per run. The base of the sweep tests.
name: short_straight
duration: 15
plant_step: 0.001
output_step: 0.01
trajectory:
  generator: straight
  length: 5
  speed_kmh: 6
  start_speed_kmh: 2
  accelerate_distance: 1
  brake_distance: 1.5
  mode: car
controller:
  look_ahead_points: 80
  epsilon: 0.1
  steering: {p: 20, U_s: 100}
  wheel: {P_motion: 10, I_motion: 25}
