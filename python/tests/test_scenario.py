"""Scenarios and compiled games from Python: built-ins and files, --set overrides, show, the
game's sizes and transition law as arrays, checked against the command and against the
law's own properties."""

from __future__ import annotations

import glob
import os
from fractions import Fraction

import numpy as np
import pytest

import nashgrid
from conftest import run_cli, source_dir

HERE = os.path.dirname(os.path.abspath(__file__))
THREE = os.path.join(HERE, "data", "three-robots.yaml")


def test_builtins_are_the_commands():
    assert nashgrid.scenarios() == run_cli("scenarios", "--names").stdout.split()


MAPS = sorted(glob.glob(os.path.join(source_dir(), "scenarios", "maps", "*.yaml")))


@pytest.mark.parametrize("name", nashgrid.scenarios() + [THREE] + MAPS)
def test_show_is_the_commands(name):
    s = nashgrid.scenario(name)
    assert s.show() == run_cli("show", name).stdout


def test_overrides_like_set():
    base = nashgrid.scenario("hu-wellman-gg2")
    assert base.parameters == {"b": Fraction(1, 2)}
    for overrides, args in (
        ({"b": Fraction(1, 4), "discount": "0.9"}, ["--set", "b=1/4", "--set", "discount=0.9"]),
        (["b=0.25"], ["--set", "b=0.25"]),
        ({"b": 0.25}, ["--set", "b=1/4"]),
    ):
        s = nashgrid.scenario("hu-wellman-gg2", set=overrides)
        assert s.parameters["b"] == Fraction(1, 4)
        assert s.show() == run_cli("show", "hu-wellman-gg2", *args).stdout
    assert nashgrid.scenario("hu-wellman-gg2", set={"discount": "0.9"}).discount == Fraction(9, 10)


def test_bad_override_and_bad_file_carry_the_commands_message(tmp_path):
    cli = run_cli("show", "hu-wellman-gg2", "--set", "nope=1", check=False)
    assert cli.returncode == 2
    with pytest.raises(nashgrid.InputError) as info:
        nashgrid.scenario("hu-wellman-gg2", set={"nope": 1})
    assert cli.stderr.strip() == f"nashgrid: error: {info.value}"
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(THREE).read().replace("goals: 9}", "goals: 9, speed: 2}"))
    cli = run_cli("show", str(bad), check=False)
    assert cli.returncode == 2
    with pytest.raises(nashgrid.InputError) as info:
        nashgrid.scenario(bad)
    assert cli.stderr.strip() == f"nashgrid: error: {info.value}"
    assert info.value.file == str(bad)
    assert info.value.line > 0 and info.value.column > 0
    assert "speed" in info.value.field or "speed" in info.value.reason
    with pytest.raises(nashgrid.InputError):
        nashgrid.scenario("no-such-scenario")


def test_scenario_fields():
    s = nashgrid.scenario("paper-1")
    assert s.num_robots == 2
    assert s.starts == ["8", "5"]
    assert s.goals == [["1"], ["4"]]
    assert s.topology == "voxel"
    assert s.discount == Fraction(99, 100)
    assert s.action_names == ["Up", "Down", "Left", "Right", "Forth", "Back"]
    t = nashgrid.scenario(THREE)
    assert t.num_robots == 3 and t.action_names[-1] == "Stay"


@pytest.mark.parametrize("name", nashgrid.scenarios() + [THREE])
def test_game_law_is_a_distribution_and_matches_show(name):
    s = nashgrid.scenario(name)
    g = s.compile()
    size = s.game_size()
    assert (g.num_states, g.num_terminal_states, g.total_joint_actions) == (
        size["states"],
        size["terminal_states"],
        size["joint_actions"],
    )
    assert f"Game: {g.num_states} states ({g.num_terminal_states} terminal" in s.show()
    law = g.law()
    S, n = g.num_states, g.num_players
    jo, to = law["joint_offset"], law["transition_offset"]
    assert jo.shape == (S + 1,) and jo[-1] == g.total_joint_actions
    assert to[-1] == g.num_transitions == law["next"].shape[0]
    assert law["reward"].shape == (g.num_transitions, n)
    # every joint action's outcomes sum to one
    sums = np.add.reduceat(law["probability"], to[:-1]) if g.num_transitions else np.array([])
    assert np.allclose(sums, 1.0, atol=1e-12)
    terminal = g.terminal()
    mask = g.action_mask()
    positions = g.positions()
    assert positions.shape == (S, n)
    for st in range(S):
        assert terminal[st] == g.is_terminal(st)
        assert g.find_state(g.state_label(st)) == st
        count = 1
        for p in range(n):
            legal = g.legal_actions(st, p)
            assert list(np.flatnonzero(mask[st, p])) == legal
            count *= len(legal)
        assert g.num_joint_actions(st) == (0 if terminal[st] else count)
        assert jo[st] == g.joint_offset(st)
    # the exact law agrees with the float arrays, and sums to exactly 1
    for st in range(min(S, 40)):
        for j in range(g.num_joint_actions(st)):
            exact = g.transitions(st, j)
            assert sum(p for _, p, _ in exact) == 1
            k0 = to[jo[st] + j]
            for k, (nxt, p, r) in enumerate(exact):
                assert law["next"][k0 + k] == nxt
                assert law["probability"][k0 + k] == float(p)
                assert list(law["reward"][k0 + k]) == [float(x) for x in r]
            assert g.joint_index(st, g.local_actions(st, j)) == j


def test_simulation_is_seeded():
    g = nashgrid.compile("hu-wellman-gg2")

    def episode(seed):
        sim = nashgrid._nashgrid.Simulation(g)
        s = sim.reset(seed)
        trace = [s]
        for _ in range(50):
            if g.is_terminal(s):
                break
            s, rewards, terminated, truncated, outcome = sim.step(0)
            trace.append((s, tuple(rewards), terminated, outcome))
        return trace

    assert episode(3) == episode(3)
    assert any(episode(k) != episode(3) for k in range(4, 12))
