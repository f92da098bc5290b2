# Four robots cross a small square room with two pillars: each starts in a corner and has to
# reach the opposite one. The game goes on until every robot has arrived (end: all); a robot
# that has arrived waits in its corner, which the others may still pass through.
name: room-4
description: "four robots cross a 4x4 room with two pillars, corner to opposite corner, until all arrive"
topology:
  type: square
  map: |
    a b c d
    e # f g
    h i # j
    k l m n
robots:
  - name: robot 1
    start: a
    goals: n
  - name: robot 2
    start: d
    goals: k
  - name: robot 3
    start: n
    goals: a
  - name: robot 4
    start: k
    goals: d
rules:
  blocked_moves: unavailable
  stay_action: true        # a robot may wait (Stay), as in MAPF
  collide_in_goals: false   # a corner holds any number of robots
  swap: pass
  end: all
rewards:
  goal: 100
  other_goal: 0
  collision: -1
  step: -1                 # every step a robot is still on its way costs 1
discount: 0.95
