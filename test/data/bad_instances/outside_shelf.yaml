# expect: objects[1] (id 7).start
objects:
  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}
  - {id: 7, start: [0.80, 0.2], goal: [0.89, -0.365]}
