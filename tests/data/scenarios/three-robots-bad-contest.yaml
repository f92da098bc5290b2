# Bad input (issue 11): a three-way contest whose winning probabilities and 'none' sum to 4/3.
topology:
  type: square
  map: |
    a b c
    d e f
robots:
  - {start: a, goals: e}
  - {start: d, goals: e}
  - {start: f, goals: e}
rules:
  collide_in_goals: true
contests:
  - {cell: e, from: [b, d, f], win: [1/3, 1/3, 1/3], none: 1/3}
