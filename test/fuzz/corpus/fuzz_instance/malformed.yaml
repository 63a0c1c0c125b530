# expect: malformed YAML
objects:
  - {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]
  - {id: 1, start: [1.1, 0.3], goal: [0.89, -0.365]}
