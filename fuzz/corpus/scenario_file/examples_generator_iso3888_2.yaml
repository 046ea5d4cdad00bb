# ISO 3888-2 double lane change (thesis §4.4.7) in robot mode at 30 km/h, from the generator.
# Lanes for the default width W = 1.105 m (wheel track 1.0 m + tyre 0.105 m): 1.1·W + 0.25,
# W + 1 and max(1.3·W + 0.25, 3) m; lane 2 lies 1 m to the left of lane 1.
# Run: omnisteer trajectory scenarios/examples/generator_iso3888_2.yaml --csv iso.csv --cones cones.csv
trajectory:
  generator: iso3888_2
  mode: robot
  speed_kmh: 30
  vehicle_width: 1.105
  transition_fraction: 0.2
