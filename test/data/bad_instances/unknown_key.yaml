# expect: objects[1].goal_cell: unknown key
objects:
  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}
  - {id: 1, start: [1.2, 0.3], goal: [0.89, -0.365], goal_cell: 4}
