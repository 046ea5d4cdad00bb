# Clothoid half circle at 50 km/h (thesis §4.4.5) with a full turn of the body on the curve
# (§4.4.5.2): β per user point so that the body yaw grows linearly in time by 360°. β runs from 0
# to −180°, so the wheels reach the ±135° steering stop and must flip by 180° (short-way rule):
# the feasibility report calls that step infeasible (exit 3); body_turn: three_quarter (β to
# −90°) stays feasible, see generator_clothoid_three_quarter_turn.yaml.
# Run: omnisteer trajectory scenarios/examples/generator_clothoid_full_turn.yaml --csv turn.csv
trajectory:
  generator: clothoid_half_circle
  speed_kmh: 50
  radius: 40
  clothoid_length: 20
  body_turn: full
