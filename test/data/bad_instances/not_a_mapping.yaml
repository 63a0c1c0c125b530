# expect: mapping
- {id: 0, start: [1.0, 0.0], goal: [0.89, -0.605]}
