# Issue 9's open room: two robots in an empty 4x4 square, starting in the two bottom
# corners (a, b), each going to the opposite top corner (A, B); goal 100, collision -1,
# discount 0.99, every other rule at its default. A POGEMA map string, inline.
name: room-4x4
description: "Two robots cross an open 4x4 room diagonally"
topology:
  type: square
  pogema: |
    B..A
    ....
    ....
    a..b
rewards: {goal: 100, collision: -1}
discount: 0.99
