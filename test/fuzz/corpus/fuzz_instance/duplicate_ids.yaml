# expect: duplicate id
objects:
  - {id: 4, start: [1.0, 0.0], goal: [0.89, -0.605]}
  - {id: 4, start: [1.2, 0.3], goal: [0.89, -0.365]}
