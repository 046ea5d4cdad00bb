# A tight left turn that is too fast: R = 8 m at 8 m/s gives v²/R = 8 m/s² = 0.82 g, over the
# 0.5 g limit (§3.3). The feasibility report names the arc segment (waypoint 1 -> 2) and the
# command exits with code 3.
# Run: omnisteer trajectory scenarios/examples/infeasible_tight_turn.yaml
start: {x: 0, y: 0, heading_deg: 0, v: 8.0}
pieces:
  - {line: 30, v: 8.0}
  - {arc_deg: 90, radius: 8, v: 8.0}
  - {line: 30, v: 8.0}
