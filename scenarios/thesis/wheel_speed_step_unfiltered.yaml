# Wheel-speed step without a filter (thesis §4.4.2.1, Fig. 4.38-4.41, "unverzögerter
# Drehzahlsprung"): the speed target steps from 0 to 30 km/h at t = 0.5 s. The PI drives every
# motor to its limit at once; the torque step pitches the body back on the tyre springs, the
# front wheels unload and lift, spin up while in the air and lose their drive torque.
# Compare wheel_speed_step_filtered.yaml.
name: wheel_speed_step_unfiltered
description: "Wheel-speed step 0 -> 30 km/h without a filter (thesis 4.4.2.1)"
duration: 8
plant_step: 0.001
output_step: 0.005
initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 0}
command:
  speed_kmh: {type: step, value: 0, final_value: 30, start_time: 0.5}
  speed_filter_s: 0
controller:
  period_s: 0.005
