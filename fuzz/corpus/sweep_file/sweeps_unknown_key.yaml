name: unknown_key
base: short_straight.yaml
variations:
  - key: vehicle.mass
    values: [300]
  - key: trajectory.sped_kmh
    values: [5]
