# Case 14 of tests/soak/analyze_soak.py (seed 20261221): a random room where the default rule
# first:0 reached no fixed point (issue 9: the default analyze must still end with an answer).
name: soak-14
topology:
  type: square
  pogema: |
    baA
    B#.
parameters:
  g: 1
rules: {blocked_moves: stay, stay_action: true, collide_in_goals: false, swap: collide, end: first}
rewards: {goal: g, other_goal: 0, collision: -1, step: -1/100}
discount: 0.9

