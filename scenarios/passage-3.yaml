# Scenario II of Camuffo and Gorghetto with a third robot: three robots on the flower of seven
# flat-topped hexagons, the shared goal 7 at the top. The paper's two-robot contests at the
# goal (Section V-A) stay as they are, for any two of the three robots; when all three go for
# the goal together, the centre robot wins as against one lateral robot (q) and, if it does
# not, the two lateral robots contest as in the paper (p each).
name: passage-3
description: "paper-2's hexagonal passage with a third robot from the bottom: three-way contests for the goal"
parameters:
  p: 1/3             # two lateral robots (from 5 and 6) go for the goal: each gets it w.p. p
  q: 1/2             # the centre robot (from 4) and a lateral one: the centre robot gets it w.p. q
  centre3: q         # all three: the centre robot gets it w.p. centre3,
  lateral3: (1 - q) * p   # each lateral robot w.p. lateral3, nobody w.p. 1 - centre3 - 2 lateral3
topology:
  type: hex
  # Doubled coordinates: a hexagon where row + column is even, '.' elsewhere.
  map: |
    . 7 .
    5 . 6
    . 4 .
    2 . 3
    . 1 .
robots:
  - name: robot 1
    start: 2
    goals: 7
  - name: robot 2
    start: 3
    goals: 7
  - name: robot 3
    start: 1
    goals: 7
rules:
  blocked_moves: unavailable
  collide_in_goals: true   # no two robots reach the goal together
  swap: pass
  end: first
rewards:
  goal: 100
  other_goal: 50           # another robot reaching the goal pays 50
  collision: -1
  step: 0
discount: 0.99
# Robots entering the goal together from these cells (and no other robot): one of them gets
# it; the others stay where they are and nobody collides. Rewards follow the rules.
contests:
  - {cell: 7, from: [5, 6], win: [p, p], none: 1 - 2*p}
  - {cell: 7, from: [4, 5], win: [q, 0], none: 1 - q}
  - {cell: 7, from: [4, 6], win: [q, 0], none: 1 - q}
  - {cell: 7, from: [4, 5, 6], win: [centre3, lateral3, lateral3], none: 1 - centre3 - 2*lateral3}
