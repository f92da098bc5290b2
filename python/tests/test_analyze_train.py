"""nashgrid.analyze and nashgrid.train: values equal the command's exactly (analyze --format
json --exact, train --out), the exact values solve the Bellman equations of the certified
profile (checked here with Fractions), and training results as arrays agree with the
command's result files."""

from __future__ import annotations

import csv
import io
import json
import os
from fractions import Fraction

import numpy as np
import pytest

import nashgrid
from conftest import cli_json, run_cli

HERE = os.path.dirname(os.path.abspath(__file__))
THREE = os.path.join(HERE, "data", "three-robots.yaml")


# room-4 (four robots, 28,016 states) takes about a minute per analysis: left out here.
SCENARIOS = [name for name in nashgrid.scenarios() if name != "room-4"]


@pytest.fixture(scope="module")
def analyses():
    return {name: nashgrid.analyze(name) for name in SCENARIOS}


def F(text):
    return Fraction(text)


@pytest.mark.parametrize("name", SCENARIOS)
def test_analyze_equals_the_command(analyses, name):
    a = analyses[name]
    cli = cli_json("analyze", name, "--format", "json", "--exact")
    assert a.json(exact=True) == run_cli("analyze", name, "--format", "json", "--exact").stdout
    assert a.text() == run_cli("analyze", name).stdout
    assert a.start_values == [F(x) for x in cli["start_values"]]
    assert all(isinstance(x, Fraction) for x in a.start_values)
    c = a.certificate
    assert c["status"] == cli["certificate"]["status"]
    assert c["summary"] == cli["certificate"]["summary"]
    assert c["max_gain"] == F(cli["certificate"]["max_gain"])
    assert c["epsilon"] == F(cli["certificate"]["epsilon"])
    assert a.nash_conv["total"] == cli["nash_conv"]
    assert (a.converged, a.iterations, a.residual) == (cli["converged"], cli["iterations"], cli["residual"])
    assert a.selection == cli["selection"]
    (st,) = cli["states"]
    stage = a.stage(a.game.start_state)
    assert stage["state"] == st["state"] == a.game.state_label(a.game.start_state)
    assert stage["values"] == [F(x) for x in st["values"]]
    if "row_actions" in st:
        assert stage["actions"] == [st["row_actions"], st["col_actions"]]
        C = len(st["col_actions"])
        for r, row in enumerate(st["q"]):
            for col, cell in enumerate(row):
                assert stage["q"][(r * C + col) * 2 : (r * C + col) * 2 + 2] == [F(x) for x in cell]
    else:  # n robots: q[joint][player] beside the named joint actions
        n = len(st["actions"])
        assert stage["actions"] == st["actions"]
        assert len(st["q"]) == len(st["joint_actions"])
        for j, cell in enumerate(st["q"]):
            assert stage["q"][j * n : (j + 1) * n] == [F(x) for x in cell]
    assert len(stage["equilibria"]) == len(st["equilibria"])
    for (strategies, payoffs, play), e in zip(stage["equilibria"], st["equilibria"]):
        assert strategies == [[F(x) for x in s] for s in e["strategies"]]
        assert payoffs == [F(x) for x in e["payoffs"]]
        assert play == e["play"]
    assert [e["chosen"] for e in st["equilibria"]].index(True) == stage["chosen"]
    assert stage["certified"] == st["certified"]
    assert [p["state"] for p in stage["path"]] == [p["state"] for p in st["path"]]
    found = a.equilibria_found
    assert len(found) == len(cli["equilibria_found"])
    for f, j in zip(found, cli["equilibria_found"]):
        assert f["rules"] == j["rules"]
        assert f["start_values"] == [F(x) for x in j["start_values"]]
        assert (f["certificate"], f["certified"], f["converged"], f["start_play"]) == (
            j["certificate"],
            j["certified"],
            j["converged"],
            j["start_play"],
        )


@pytest.mark.parametrize("name", SCENARIOS)
def test_exact_values_solve_the_bellman_equations(analyses, name):
    """v(s) = sum over joint actions of pi(joint) (r + beta * sum p(s') v(s')), exactly, at
    every non-terminal state, for the certified profile (when the certificate is exact)."""
    a = analyses[name]
    g = a.game
    if a.certificate["status"] != "exact":
        pytest.skip("values are irrational here (certificate approximate)")
    values = a.exact_values()
    beta = g.discount
    n = g.num_players
    for s in range(g.num_states):
        if g.is_terminal(s):
            assert values[s] == [0] * n
            continue
        strategies = a.exact_strategies(s)
        total = [Fraction(0)] * n
        for j in range(g.num_joint_actions(s)):
            local = g.local_actions(s, j)
            prob = Fraction(1)
            for p in range(n):
                prob *= strategies[p][local[p]]
            if prob == 0:
                continue
            for nxt, pr, rewards in g.transitions(s, j):
                for p in range(n):
                    total[p] += prob * pr * (rewards[p] + beta * values[nxt][p])
        assert total == values[s], g.state_label(s)
    # value iteration's floats are within its tolerance of the exact values
    exact = np.array([[float(x) for x in v] for v in values])
    assert np.allclose(a.values, exact, rtol=1e-9, atol=1e-9)
    policy = a.policy()
    assert policy.shape == (g.num_states, n, len(g.action_names))
    live = ~g.terminal()
    assert np.allclose(policy[live].sum(axis=2), 1.0)


def test_analyze_states_and_overrides():
    a = nashgrid.analyze("hu-wellman-gg2", set={"b": Fraction(1, 4)}, all_states=True, selection="welfare")
    cli = run_cli("analyze", "hu-wellman-gg2", "--set", "b=1/4", "--all-states", "--selection", "welfare",
                  "--format", "json", "--exact")
    assert a.json(exact=True) == cli.stdout
    assert len(a.states) == sum(1 for s in range(a.game.num_states) if not a.game.is_terminal(s))
    assert "--selection welfare alone" in a.search_note and a.equilibria_found == []
    for kwargs, args in (
        (dict(selection="welfare", search=True), ["--selection", "welfare", "--search"]),
        (dict(search=False), ["--no-search"]),
        (dict(max_iterations=5000), ["--max-iterations", "5000"]),
    ):
        b = nashgrid.analyze("hu-wellman-gg2", **kwargs)
        assert b.json(exact=True) == run_cli("analyze", "hu-wellman-gg2", *args, "--format", "json", "--exact").stdout
    # a budget too small: the rule is reported as the command reports it (there: exit code 3)
    with pytest.warns(RuntimeWarning, match="no fixed point"):
        c = nashgrid.analyze("hu-wellman-gg2", max_iterations=3, search=False)
    cli = run_cli("analyze", "hu-wellman-gg2", "--max-iterations", "3", "--no-search", "--format", "json",
                  "--exact", check=False)
    assert cli.returncode == 3 and c.json(exact=True) == cli.stdout
    assert [f"nashgrid: analyze: {line}" for line in c.failed_rules] == cli.stderr.splitlines()[: len(c.failed_rules)]
    with pytest.raises(nashgrid.InputError) as info:
        nashgrid.analyze("hu-wellman-gg2", states=["0,99"])
    cli = run_cli("analyze", "hu-wellman-gg2", "--state", "0,99", check=False)
    assert cli.returncode == 2 and cli.stderr.strip() == f"nashgrid: error: {info.value}"
    with pytest.raises(nashgrid.InputError):
        nashgrid.analyze("hu-wellman-gg2", selection="nonsense")


def test_analyze_three_robots():
    a = nashgrid.analyze(THREE)
    assert a.game.num_players == 3
    assert a.json(exact=True) == run_cli("analyze", THREE, "--format", "json", "--exact").stdout
    assert len(a.start_values) == 3


def read_csv(text):
    return list(csv.DictReader(io.StringIO(text)))


@pytest.mark.parametrize("algo", nashgrid.ALGORITHMS)
def test_train_equals_the_command(tmp_path, algo):
    steps, seed = 3000, 7
    out = tmp_path / algo
    cli = run_cli("train", "hu-wellman-gg1", "--algo", algo, "--steps", str(steps), "--seed", str(seed),
                  "--quiet", "--out", str(out))
    r = nashgrid.train("hu-wellman-gg1", algo=algo, steps=steps, seed=seed)
    assert r.summary_line() == cli.stdout
    for name, text in (
        ("summary.json", r.summary_json()),
        ("episodes.csv", r.episodes_csv()),
        ("checkpoints.csv", r.checkpoints_csv()),
        ("q.json", r.q_json()),
    ):
        assert (out / name).read_text() == text, name
    assert r.steps == steps
    episodes = read_csv(r.episodes_csv())
    assert len(episodes) == len(r.episode_lengths) == r.returns.shape[0]
    assert r.returns.shape[1] == 2
    ck = r.checkpoints
    assert len(ck["step"]) == len(read_csv(r.checkpoints_csv()))
    assert ck["step"][-1] == steps
    g = r.game
    assert r.q.shape == (g.total_joint_actions, 2)
    assert r.visits.shape == (g.total_joint_actions,)
    assert r.start_q.shape == (g.num_joint_actions(g.start_state), 2)
    if algo not in ("iql", "wolf"):  # joint-action learners: a step updates one entry
        assert int(r.visits.sum()) == steps
    assert r.nash_conv is not None and r.nash_conv["total"] >= 0


def test_train_same_seed_same_result_and_errors():
    a = nashgrid.train("hu-wellman-gg2", algo="iql", episodes=50, seed=3)
    b = nashgrid.train("hu-wellman-gg2", algo="iql", episodes=50, seed=3)
    assert a.q_json() == b.q_json()
    assert np.array_equal(a.returns, b.returns)
    assert len(a.episode_lengths) == 50
    with pytest.raises(nashgrid.InputError) as info:
        nashgrid.train("hu-wellman-gg2", algo="nope", steps=10)
    cli = run_cli("train", "hu-wellman-gg2", "--algo", "nope", "--steps", "10", check=False)
    assert cli.returncode == 2 and cli.stderr.strip() == f"nashgrid: error: {info.value}"
    with pytest.raises(nashgrid.InputError):
        nashgrid.train("hu-wellman-gg2", steps=10, episodes=10)


def test_train_three_robots():
    r = nashgrid.train(THREE, algo="iql", steps=2000, seed=1)
    assert r.returns.shape[1] == 3
    assert r.q.shape == (r.game.total_joint_actions, 3)
    assert r.steps == 2000


def test_analyze_falls_back_like_the_command():
    # Issue 9's open 5x5 room: the default rule first:0 reaches no fixed point; without a
    # selection both the command and nashgrid.analyze analyze the next certified rule.
    room = os.path.join(HERE, "..", "..", "tests", "data", "scenarios", "room-5x5.yaml")
    with pytest.warns(RuntimeWarning, match="first:0"):
        a = nashgrid.analyze(room)
    assert a.selection != "first:0" and a.converged
    assert a.json(exact=True) == run_cli("analyze", room, "--format", "json", "--exact").stdout
    assert json.loads(a.json())["selection_fallback"]["rule"] == "first:0"
