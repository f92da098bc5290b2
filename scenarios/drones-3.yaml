# Three drones in Scenario I's 2x2x2 block of voxels (Camuffo and Gorghetto): the paper's two
# drones, and a third that also crosses the block diagonally to the lower floor.
# Voxel labels are 1 + x + 2y + 4z (x: 0 Left, 1 Right; y: 0 Back, 1 Forth; z: 0 lower floor).
name: drones-3
description: "three drones on paper-1's 2x2x2 voxels, each to the voxel diagonally opposite on the lower floor"
topology:
  type: voxel
  floors:          # lowest floor first; each drawn from above, top row = Forth, left column = Left
    - |
      3 4
      1 2
    - |
      7 8
      5 6
robots:
  - name: robot 1
    start: 8
    goals: 1
  - name: robot 2
    start: 5
    goals: 4
  - name: robot 3
    start: 6
    goals: 3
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
