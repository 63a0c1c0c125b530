# expect: objects[0].id
objects:
  - {id: 0.5, start: [1.0, 0.0], goal: [0.89, -0.605]}
