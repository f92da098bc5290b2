# Case 26 of tests/soak/analyze_soak.py --seed 7: three robots where first:0 (and first:1..11)
# neither converge nor cycle: the largest value change stays at 96 sweep after sweep (a stall).
name: soak-26
topology:
  type: square
  pogema: |
    ..a
    CbB
    cA.
parameters:
  g: 100
rules: {blocked_moves: stay, stay_action: false, collide_in_goals: false, swap: pass, end: first}
rewards: {goal: g, other_goal: g/2, collision: -1, step: 0}
discount: 0.99
