# Wheel-speed step through a filter (thesis §4.4.2, Fig. 4.35-4.37, "verzögerter
# Drehzahlsprung"): the motion controller alone follows a commanded speed that steps from 0 to
# 30 km/h at t = 0.5 s through a PT1 of 2 s, straight ahead. All four wheels accelerate
# together; the drive torque stays below the motors' limit most of the time and the load
# transfer stays moderate (no wheel lifts). Compare wheel_speed_step_unfiltered.yaml.
name: wheel_speed_step_filtered
description: "Wheel-speed step 0 -> 30 km/h through a 2 s PT1 (thesis 4.4.2)"
duration: 8
plant_step: 0.001
output_step: 0.005
initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 0}
command:
  speed_kmh: {type: step, value: 0, final_value: 30, start_time: 0.5}
  speed_filter_s: 2.0
controller:
  period_s: 0.005
