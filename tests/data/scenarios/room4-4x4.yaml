# Four robots in an open 4x4 room (no obstacles), each crossing from a corner to the opposite
# one, until all have arrived; a robot may wait (Stay). 16^4 = 65,536 placements, of which
# 49,000 are states (no two robots in one cell outside the goal corners), with up to
# 5^4 = 625 joint actions a state (10.1 million in all). Issue 11's target: Nash value
# iteration to convergence in < 60 s and < 4 GiB (docs/performance.md, "n-player stage games").
# With end: first and no Stay instead, first:0 cycles (period 4, exit code 3): see there.
name: room4-4x4
description: "Four robots cross an open 4x4 room, corner to opposite corner, until all arrive"
topology:
  type: square
  map: |
    m n o p
    i j k l
    e f g h
    a b c d
robots:
  - {name: robot 1, start: a, goals: p}
  - {name: robot 2, start: d, goals: m}
  - {name: robot 3, start: p, goals: a}
  - {name: robot 4, start: m, goals: d}
rules:
  blocked_moves: unavailable
  stay_action: true         # a robot may wait, as in MAPF
  collide_in_goals: false   # a corner holds any number of robots
  swap: pass
  end: all
rewards:
  goal: 100
  other_goal: 0
  collision: -1
  step: -1                  # every step a robot is still on its way costs 1
discount: 0.95
