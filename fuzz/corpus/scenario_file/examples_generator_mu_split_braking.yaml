# μ-split braking (thesis §4.4.4): accelerate to 29 km/h, hold it for 10 m, brake at 0.7 g.
# Run: omnisteer trajectory scenarios/examples/generator_mu_split_braking.yaml --csv mu_split.csv
trajectory:
  generator: mu_split_braking
  speed_kmh: 29
  acceleration_g: 0.15
  cruise_length: 10
  deceleration_g: 0.7
