motions:
  - {object: 2, from: -1, to: 5, segments: [{kind: transit, holding: false, waypoints: [[0.0, 0.0, 0.0, 0.0, -2.08, 0.0, 0.0, 0.0]]}, {kind: place, waypoints: [[0.01, 0.02, 0.03, 0.04, -2.03, 0.06, 0.07, 0.08]]}]}
