start: {x: 0, y: 0, heading_deg: 0, v: 0.5, beta_deg: 0}
pieces:
  - {line: 20, v: 13.9}
  - {clothoid: 15, curvature_end: 0.0256, v: 13.9}
  - {arc_deg: 120, v: 13.9}
  - {arc: 5, v: 13.9}
  - {arc_deg: -30, radius: 20, v: 10}
  - {clothoid: 15, curvature_end: 0, v: 13.9}
  - {line: 20, v: 0.3, beta_deg: 0}
