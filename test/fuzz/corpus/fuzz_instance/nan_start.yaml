# expect: objects[0].start
objects:
  - {id: 0, start: [.nan, 0.0], goal: [0.89, -0.605]}
