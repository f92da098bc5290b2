# Three robots in an open 3x3 room (no obstacles), each crossing to the opposite side:
# 579 states and up to 4 x 4 x 4 = 64 joint actions a state. The n-player stage solver's
# benchmark scenario (docs/performance.md, "n-player stage games").
name: room3-3x3
description: "Three robots cross an open 3x3 room"
topology:
  type: square
  map: |
    6 7 8
    3 4 5
    0 1 2
robots:
  - {name: robot 1, start: 0, goals: 8}
  - {name: robot 2, start: 2, goals: 6}
  - {name: robot 3, start: 7, goals: 1}
rules:
  blocked_moves: unavailable
  collide_in_goals: false
  swap: pass
  end: first
rewards:
  goal: 100
  other_goal: 0
  collision: -1
  step: 0
discount: 0.99
