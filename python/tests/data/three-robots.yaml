# Three robots on a 3x3 square grid, each crossing to the opposite side: a small 3-player
# game for the Python tests (PettingZoo's API test, analysis and training with n = 3).
name: three-robots
description: Three robots cross a 3x3 grid (test scenario)
topology:
  type: square
  map: |
    1 2 3
    4 5 6
    7 8 9
robots:
  - {name: robot 1, start: 1, goals: 9}
  - {name: robot 2, start: 3, goals: 7}
  - {name: robot 3, start: 8, goals: 2}
rules: {stay_action: true, end: all}
rewards: {goal: 10, collision: -1, step: -1}
discount: 0.9
