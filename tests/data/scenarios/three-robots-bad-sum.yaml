# Bad input (issue 11): three robots, override outcome probabilities that sum to 5/6.
topology:
  type: square
  map: |
    a b c
    d e f
robots:
  - {start: a, goals: c}
  - {start: d, goals: f}
  - {start: b, goals: e}
overrides:
  - positions: [a, d, b]
    actions: [Right, Right, Down]
    outcomes:
      - {prob: 1/2, next: [b, e, e]}
      - {prob: 1/3, next: [a, d, b]}
