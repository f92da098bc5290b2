name: three-corridors
description: "three robots cross a small square room"
topology:
  type: square
  map: |
    a b c
    d # f
    g h i
robots:
  - {name: alpha, start: a, goals: i}
  - {name: beta, start: c, goals: g}
  - {name: gamma, start: h, goals: b}
