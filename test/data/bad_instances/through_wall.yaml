# expect: objects[0] (id 0).start
objects:
  - {id: 0, start: [1.0, -0.73], goal: [0.89, -0.605]}
