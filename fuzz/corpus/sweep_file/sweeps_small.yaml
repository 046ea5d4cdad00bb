# 3 speeds x 4 masses of the short straight; the mass -5 is rejected by the vehicle checks, so
# its three runs are bad_variant rows with the reason.
name: small
base: short_straight.yaml
variations:
  - key: trajectory.speed_kmh
    values: [4, 6, 8]
  - key: vehicle.mass
    values: [250, 296.09, -5, 350]
