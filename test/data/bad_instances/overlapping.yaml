# expect: overlaps object id 2
objects:
  - {id: 2, start: [1.0, 0.0], goal: [0.89, -0.605]}
  - {id: 5, start: [1.04, 0.02], goal: [0.89, -0.365]}
