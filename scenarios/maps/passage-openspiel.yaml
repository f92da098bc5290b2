# An OpenSpiel `pathfinding` grid string given inline: '*' walls, lowercase starts, uppercase
# goals. The rules below are the closest to OpenSpiel's game (a Stay action, play until every
# robot has arrived); its rewards and tie-breaking of contested cells are nashgrid's own.
name: passage-openspiel
description: Two robots cross through a gap in a wall (OpenSpiel pathfinding grid)
topology:
  type: square
  openspiel: |
    a.*.B
    .....
    b.*.A
rules: {stay_action: true, end: all}
rewards: {goal: 10, collision: -1, step: -1}
