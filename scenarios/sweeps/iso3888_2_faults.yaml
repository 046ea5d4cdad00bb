# Each injectable fault (docs/scenario_files.md, faults:) on the front-left wheel of the ISO 3888-2
# double lane change (scenarios/thesis/iso3888_2_robot.yaml), injected at six times: on the
# straight entry (2 s) and across the lane change (4-8 s; the wheels are first steered at about
# 3.6 s): 7 faults x 6 times = 42 runs. Per run results.csv has the outcome (status, reason: the
# monitor that stopped the robot) and fault_detection.max_latency_s, the time from at_s to the
# first fault monitor event (empty when no monitor caught it: status fault_undetected).
# The table of docs/closed_loop.md ("Fault injection") is this sweep's.
# Run: omnisteer sweep scenarios/sweeps/iso3888_2_faults.yaml -o out/iso3888_2_faults
name: iso3888_2_faults
base: ../thesis/iso3888_2_robot.yaml
variations:
  - key: faults                      # one fault per run; its at_s is set by the next variation
    values:
      - [{type: steering_motor_blocked, wheel: 0, at_s: 0}]
      - [{type: steering_motor_lost, wheel: 0, at_s: 0}]
      - [{type: drive_motor_lost, wheel: 0, at_s: 0}]
      - [{type: wheel_speed_sensor_frozen, wheel: 0, at_s: 0}]
      - [{type: steering_angle_sensor_frozen, wheel: 0, at_s: 0}]
      - [{type: pose_dropout, at_s: 0, duration_s: 1.0}]
      - [{type: mu_drop, at_s: 0, value: 0.1}]
  - key: faults[0].at_s
    values: [2, 4, 5, 6, 7, 8]
