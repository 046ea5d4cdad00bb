# Clothoid half circle at 50 km/h (thesis §4.4.5) with a three-quarter turn of the body on the
# curve (§4.4.5.2): the body yaw grows linearly in time by 270°, β ends at −90° (crab sideways).
# Run: omnisteer trajectory scenarios/examples/generator_clothoid_three_quarter_turn.yaml
trajectory:
  generator: clothoid_half_circle
  speed_kmh: 50
  body_turn: three_quarter
