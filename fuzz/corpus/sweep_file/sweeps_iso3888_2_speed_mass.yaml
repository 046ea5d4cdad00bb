# The default robot on the ISO 3888-2 double lane change (scenarios/thesis/iso3888_2_robot.yaml)
# at 20-45 km/h and 250-350 kg: 6 speeds x 3 masses = 18 runs, one row each in results.csv.
# The entry speed moves with the lane-change speed (one zip group), as in the base scenario.
# Run: omnisteer sweep scenarios/sweeps/iso3888_2_speed_mass.yaml -o out/iso3888_2_speed_mass
# Report (table and scatter plot): omnisteer report out/iso3888_2_speed_mass
name: iso3888_2_speed_mass
base: ../thesis/iso3888_2_robot.yaml
variations:
  - key: trajectory.speed_kmh
    grid: {start: 20, stop: 45, count: 6}
    group: speed
  - key: trajectory.start_speed_kmh
    grid: {start: 20, stop: 45, count: 6}
    group: speed
  - key: vehicle.mass
    values: [250, 296.09, 350]
