# Clothoid half circle at 50 km/h (thesis §4.4.5, "Klothoide", Fig. 4.56–4.57), car mode (β = 0):
# straight → clothoid → arc → clothoid → straight, the curvature continuous everywhere.
# Accelerate from 0.5 m/s to 13.89 m/s (50 km/h) on 60 m, enter a 20 m clothoid to R = 40 m
# (κ = 0.025 1/m), hold the arc for 151.352° so that both clothoids (κL/2 = 14.324° each) and the
# arc turn 180°, leave through a 20 m clothoid, then brake to 0.2 m/s on 40 m (≈ −2.4 m/s²).
# Lateral acceleration on the arc: 13.89²/40 = 4.82 m/s² = 0.49 g, just below the 0.5 g limit.
# Run: omnisteer trajectory scenarios/examples/clothoid_half_circle.yaml --csv half_circle.csv
time_step: 0.005
lateral_acceleration_limit_g: 0.5
start: {x: 0, y: 0, heading_deg: 0, v: 0.5, beta_deg: 0}
pieces:
  - {line: 60, v: 13.89}
  - {clothoid: 20, curvature_end: 0.025, v: 13.89}
  - {arc_deg: 151.35211, v: 13.89}
  - {clothoid: 20, curvature_end: 0, v: 13.89}
  - {line: 20, v: 13.89}
  - {line: 40, v: 0.2}
