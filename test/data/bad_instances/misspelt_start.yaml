# expect: objects[0].start: missing key (present: id, strat, goal)
objects:
  - {id: 0, strat: [1.0, 0.0], goal: [0.89, -0.605]}
