# Case 11 of tests/soak/analyze_soak.py (seed 20261221): a random room where the default rule
# first:0 reached no fixed point (issue 9: the default analyze must still end with an answer).
name: soak-11
topology:
  type: square
  pogema: |
    C.b
    .Ac
    .Ba
parameters:
  g: 100
rules: {blocked_moves: unavailable, stay_action: false, collide_in_goals: true, swap: collide, end: all}
rewards: {goal: g, other_goal: g/2, collision: -1/3, step: 0}
discount: 0.95

