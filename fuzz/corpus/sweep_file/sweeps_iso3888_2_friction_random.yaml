# Monte Carlo on the ISO 3888-2 lane change at 30 km/h: 24 seeded random friction coefficients
# (uniform in [0.3, 1.0]) and, zipped with them, 24 look-ahead lengths (integers in [40, 120]).
# The same file and seed give the same samples on any machine and rank count.
# Run: omnisteer sweep scenarios/sweeps/iso3888_2_friction_random.yaml -o out/iso3888_2_mu
# Report (table and scatter plot): omnisteer report out/iso3888_2_mu
name: iso3888_2_friction_random
base: ../thesis/iso3888_2_robot.yaml
seed: 2024
variations:
  - key: road.friction.mu
    random: {distribution: uniform, min: 0.3, max: 1.0, count: 24}
    group: sample
  - key: controller.look_ahead_points
    random: {distribution: uniform, min: 40, max: 120, count: 24, integer: true}
    group: sample
