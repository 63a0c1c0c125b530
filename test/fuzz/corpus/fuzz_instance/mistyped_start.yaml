# expect: objects[0].start
objects:
  - {id: 0, start: [1.0, "left"], goal: [0.89, -0.605]}
