# Case 4 of tests/soak/analyze_soak.py (seed 20261221): a random room where the default rule
# first:0 reached no fixed point (issue 9: the default analyze must still end with an answer).
name: soak-4
topology:
  type: square
  pogema: |
    a.cB
    .bCA
parameters:
  g: 214
rules: {blocked_moves: stay, stay_action: false, collide_in_goals: false, swap: collide, end: first}
rewards: {goal: g, other_goal: g/2, collision: -10, step: 0}
discount: 0.5

