# expect: objects[0] (id 0).goal
objects:
  - {id: 0, start: [1.0, 0.0], goal: [0.92, -0.605]}
