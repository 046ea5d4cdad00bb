# 90° corner at (15, 0) in car mode on the replacement trajectory of thesis §4.4.3.1: the corner
# cut by a quarter circle about (10, −5) with r = 5 m (replacement: chamfer gives two chords).
# Run: omnisteer trajectory scenarios/examples/generator_corner_car.yaml --csv corner.csv
trajectory:
  generator: corner
  mode: car
  replacement: quarter_circle
  radius: 5
  speed_kmh: 5.4
