# Bad input (issue 11): three robots, an override that names the cells of two.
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
  - positions: [a, d]
    actions: [Right, Right, Down]
    outcomes:
      - {prob: 1, next: [b, e, e]}
