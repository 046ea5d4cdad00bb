# S-curve in the polar form of the thesis (eq. 4.2, Fig. 4.5): a start point, then for each
# point its distance and direction from the previous one. With shape auto (§4.3.2) a segment is
# straight when its direction equals the previous one, else the arc through the last three points:
# straight, a left bend, a right bend back to 0°, straight. Car mode (β = 0) at 2 m/s, with
# curvature jumps at the user points (the thesis's S-curve manoeuvre, §4.4.6).
# Run: omnisteer trajectory scenarios/examples/polar_s_curve.yaml --csv s_curve.csv
polar:
  start: {x: 0, y: 0, v: 0.5, beta_deg: 0}
  points:
    - {distance: 10, direction_deg: 0,  v: 2.0}
    - {distance: 10, direction_deg: 0,  v: 2.0}
    - {distance: 8,  direction_deg: 30, v: 2.0}
    - {distance: 8,  direction_deg: 0,  v: 2.0}
    - {distance: 10, direction_deg: 0,  v: 2.0}
    - {distance: 5,  direction_deg: 0,  v: 0.0}
