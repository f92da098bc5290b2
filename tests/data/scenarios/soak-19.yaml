# Case 19 of tests/soak/analyze_soak.py (seed 20261221): a random room where the default rule
# first:0 reached no fixed point (issue 9: the default analyze must still end with an answer).
# Analyzed with --set g=0.125 --set discount=99/100, as the soak ran it.
name: soak-19
topology:
  type: square
  pogema: |
    .B#.
    ..a.
    .#.#
    ..Ab
parameters:
  g: 1
rules: {blocked_moves: stay, stay_action: false, collide_in_goals: true, swap: pass, end: first}
rewards: {goal: g, other_goal: g/2, collision: -1, step: -1/100}
discount: 1/3

