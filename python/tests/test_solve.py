"""nashgrid.solve: hand-checked games, every method, n players, exactness, the command's
results and error messages."""

from __future__ import annotations

import itertools
import json
import random
from fractions import Fraction

import numpy as np
import pytest

import nashgrid
from conftest import cli_json, run_cli


def payoff(game, profile, player):
    """Player's payoff at a pure profile; game = list of n nested arrays."""
    return np.asarray(game[player], dtype=object)[tuple(profile)]


def expected(game, strategies, player):
    n = len(strategies)
    total = 0
    for profile in itertools.product(*(range(len(s)) for s in strategies)):
        prob = 1
        for p in range(n):
            prob *= strategies[p][profile[p]]
        total += prob * payoff(game, profile, player)
    return total


def regret(game, strategies):
    """Largest gain of a unilateral pure deviation (computed here, independently of the
    library)."""
    worst = 0
    for p in range(len(strategies)):
        base = expected(game, strategies, p)
        for a in range(len(strategies[p])):
            pure = [1 if k == a else 0 for k in range(len(strategies[p]))]
            dev = list(strategies)
            dev[p] = pure
            worst = max(worst, expected(game, dev, p) - base)
    return worst


PD = ([[3, 0], [5, 1]], [[3, 5], [0, 1]])


def test_prisoners_dilemma_all_exact():
    eqs = nashgrid.solve(*PD, method="all")
    assert len(eqs) == 1
    e = eqs[0]
    assert e.strategies == ((0, 1), (0, 1))
    assert e.payoffs == (1, 1)
    for x in [*e.strategies[0], *e.strategies[1], *e.payoffs]:
        assert isinstance(x, Fraction)
    assert "Equilibrium(strategies=[[0, 1], [0, 1]], payoffs=[1, 1])" == repr(e)


def test_battle_of_the_sexes_mixed_equilibrium_by_hand():
    # The column player is indifferent when the row player mixes 2/3 on its first action
    # (1 * p = 2 * (1 - p)); the row player when the column player mixes 1/3 (2q = 1 - q).
    A, B = [[2, 0], [0, 1]], [[1, 0], [0, 2]]
    eqs = nashgrid.solve(A, B, method="all")
    profiles = {(e.strategies, e.payoffs) for e in eqs}
    third = Fraction(1, 3)
    assert profiles == {
        (((1, 0), (1, 0)), (2, 1)),
        (((0, 1), (0, 1)), (1, 2)),
        (((2 * third, third), (third, 2 * third)), (2 * third, 2 * third)),
    }
    assert {e.strategies for e in nashgrid.solve(A, B, method="support")} == {e.strategies for e in eqs}
    assert {e.strategies for e in nashgrid.solve(A, B, method="pure")} == {((1, 0), (1, 0)), ((0, 1), (0, 1))}
    for label in range(4):
        (lh,) = nashgrid.solve(A, B, method="lh", label=label)
        assert (lh.strategies, lh.payoffs) in profiles


def test_inexact_results_are_the_nearest_floats():
    A, B = [[2, 0], [0, 1]], [[1, 0], [0, 2]]
    eqs = nashgrid.solve(A, B, method="all", exact=False)
    mixed = [e for e in eqs if 0 < e.strategies[0][0] < 1][0]
    assert mixed.strategies[0] == (2 / 3, 1 / 3)
    assert all(isinstance(x, float) for x in mixed.strategies[0])


def test_matching_pennies_minimax_ce_cce():
    A = [[1, -1], [-1, 1]]
    B = [[-1, 1], [1, -1]]
    (z,) = nashgrid.solve(A, B, method="minimax")
    assert z.value == pytest.approx(0, abs=1e-12)
    assert z.strategies[0] == pytest.approx((0.5, 0.5))
    assert z.strategies[1] == pytest.approx((0.5, 0.5))
    for method in ("ce", "cce"):
        for objective in ("utilitarian", "egalitarian", "republican", "libertarian"):
            (c,) = nashgrid.solve(A, B, method=method, objective=objective)
            assert c.distribution.shape == (2, 2)
            assert c.distribution.sum() == pytest.approx(1)
            # the only correlated equilibrium of matching pennies is uniform
            assert c.distribution == pytest.approx(np.full((2, 2), 0.25), abs=1e-9)
            assert c.payoffs == pytest.approx((0, 0), abs=1e-9)


def test_chicken_correlated_equilibrium_beats_nash_welfare():
    # Chicken: the utilitarian CE puts weight on (Swerve, Swerve) and pays more in total than
    # the mixed Nash equilibrium; every recommendation must be obeyed (checked here).
    A = [[6, 2], [7, 0]]
    B = [[6, 7], [2, 0]]
    (c,) = nashgrid.solve(A, B, method="ce")
    d = c.distribution
    for p, M in ((0, np.array(A, float)), (1, np.array(B, float))):
        for rec in range(2):
            for dev in range(2):
                if p == 0:
                    gain = sum(d[rec, c2] * (M[dev, c2] - M[rec, c2]) for c2 in range(2))
                else:
                    gain = sum(d[r, rec] * (M[r, dev] - M[r, rec]) for r in range(2))
                assert gain <= 1e-9
    mixed = [e for e in nashgrid.solve(A, B, method="all") if 0 < e.strategies[0][0] < 1][0]
    assert sum(c.payoffs) > float(sum(mixed.payoffs)) + 1e-9


def three_player_game(seed):
    rng = random.Random(seed)
    shape = (2, 2, 2)
    return [np.array([rng.randint(-9, 9) for _ in range(8)], dtype=object).reshape(shape) for _ in range(3)]


@pytest.mark.parametrize("seed", range(6))
def test_n_player_support_and_pure_are_equilibria(seed):
    game = three_player_game(seed)
    stacked = np.stack(game)
    pure = nashgrid.solve(*game, method="pure")
    assert pure == nashgrid.solve(stacked, method="pure")
    for e in pure:
        assert all(isinstance(x, Fraction) for s in e.strategies for x in s)
        assert regret(game, e.strategies) == 0
        assert list(e.payoffs) == [expected(game, e.strategies, p) for p in range(3)]
    found = nashgrid.solve(*game, method="support")
    assert found, "every finite game has an equilibrium"
    for e in found:
        assert all(isinstance(x, float) for s in e.strategies for x in s)
        assert float(regret(game, [[Fraction(x) for x in s] for s in e.strategies])) <= 1e-6
    # every pure equilibrium is found by the support search too
    pure_set = {tuple(tuple(float(x) for x in s) for s in e.strategies) for e in pure}
    support_set = {tuple(tuple(round(x, 9) for x in s) for s in e.strategies) for e in found}
    assert pure_set <= support_set
    with pytest.raises(nashgrid.InputError, match="floating point only"):
        nashgrid.solve(*game, method="support", exact=True)
    (c,) = nashgrid.solve(*game, method="cce")
    assert c.distribution.shape == (2, 2, 2)
    assert c.distribution.sum() == pytest.approx(1)


def random_bimatrix(rng, m, n):
    A = [[rng.randint(-50, 50) for _ in range(n)] for _ in range(m)]
    B = [[rng.randint(-50, 50) for _ in range(n)] for _ in range(m)]
    return A, B


@pytest.mark.parametrize("seed", range(20))
def test_random_bimatrix_all_lh_support_agree_and_are_exact_equilibria(seed):
    rng = random.Random(1000 + seed)
    m, n = rng.randint(1, 4), rng.randint(1, 4)
    A, B = random_bimatrix(rng, m, n)
    every = nashgrid.solve(A, B, method="all")
    assert every
    for e in every:
        assert regret((A, B), e.strategies) == 0
        assert sum(e.strategies[0]) == 1 and sum(e.strategies[1]) == 1
        assert list(e.payoffs) == [expected((A, B), e.strategies, p) for p in range(2)]
    keys = {e.strategies for e in every}
    for label in range(m + n):
        (lh,) = nashgrid.solve(A, B, method="lh", label=label)
        assert lh.strategies in keys
    # random integer games in a range this wide are nondegenerate almost surely: support
    # enumeration finds the same (finite) set
    assert {e.strategies for e in nashgrid.solve(A, B, method="support")} == keys


def test_exact_inputs_fractions_floats_text():
    A = [[Fraction(1, 3), 0.1], ["2/7", 1]]
    B = [[0, 1], [1, 0]]
    g = nashgrid.solve(A, B, method="all")
    assert g == nashgrid.solve([[Fraction(1, 3), Fraction(1, 10)], [Fraction(2, 7), 1]], B, method="all")
    assert nashgrid.solve(np.array([[1, 2], [3, 4]]), np.array([[4, 3], [2, 1]]), method="pure") == nashgrid.solve(
        [[1, 2], [3, 4]], [[4, 3], [2, 1]], method="pure"
    )


def write_nfg(tmp_path, name, *arrays):
    shape, flat = nashgrid._solve._arrays(arrays)
    path = tmp_path / name
    path.write_text(nashgrid._nashgrid.nfg_text(shape, flat))
    return path


def as_json_number(x):
    return str(x) if isinstance(x, Fraction) else x


@pytest.mark.parametrize("seed", range(4))
def test_every_method_equals_the_command(tmp_path, seed):
    rng = random.Random(seed)
    A, B = random_bimatrix(rng, 3, 3)
    path = write_nfg(tmp_path, "g.nfg", A, B)
    for method in nashgrid.METHODS:
        for exact in (False, True):
            if exact and method in ("minimax", "ce", "cce"):
                continue
            args = ["solve", str(path), "--method", method, "--format", "json"] + (["--exact"] if exact else [])
            cli = cli_json(*args)
            ours = nashgrid.solve(str(path), method=method, exact=exact)
            assert ours == nashgrid.solve(A, B, method=method, exact=exact)
            if method in ("ce", "cce"):
                (c,) = ours
                (d,) = cli["distributions"]
                assert c.distribution.reshape(-1).tolist() == d["distribution"]
                assert list(c.payoffs) == d["payoffs"]
                continue
            assert len(ours) == len(cli["equilibria"])
            for e, j in zip(ours, cli["equilibria"]):
                assert [[as_json_number(x) for x in s] for s in e.strategies] == j["strategies"]
                assert [as_json_number(x) for x in e.payoffs] == j["payoffs"]
            if method == "minimax":
                assert ours[0].value == cli["value"]


def test_three_players_equal_the_command(tmp_path):
    game = three_player_game(3)
    path = write_nfg(tmp_path, "g3.nfg", *game)
    for method, exact in (("pure", True), ("support", False), ("ce", False)):
        args = ["solve", str(path), "--method", method, "--format", "json"] + (["--exact"] if exact else [])
        cli = cli_json(*args)
        ours = nashgrid.solve(str(path), method=method)
        if method == "ce":
            assert ours[0].distribution.reshape(-1).tolist() == cli["distributions"][0]["distribution"]
        else:
            assert [[[as_json_number(x) for x in s] for s in e.strategies] for e in ours] == [
                j["strategies"] for j in cli["equilibria"]
            ]


def test_bad_nfg_file_raises_the_commands_message(tmp_path):
    path = tmp_path / "bad.nfg"
    path.write_text('NFG 1 R "t" { "P1" "P2" } { 2 2 }\n\n1 2 3 x 5 6 7 8\n')
    cli = run_cli("solve", str(path), check=False)
    assert cli.returncode == 2
    with pytest.raises(nashgrid.InputError) as info:
        nashgrid.solve(str(path))
    message = str(info.value)
    assert f"nashgrid: error: {message}" in cli.stderr.splitlines()
    assert info.value.file == str(path)
    assert info.value.line == 3
    assert message.startswith(f"{path}:3:")
    assert isinstance(info.value, ValueError)


def test_bad_arguments():
    with pytest.raises(nashgrid.InputError, match="label 9 is outside 0..3"):
        nashgrid.solve(*PD, method="lh", label=9)
    with pytest.raises(nashgrid.InputError) as info:
        nashgrid.solve(*PD, method="ce", exact=True)
    assert info.value.field == "exact"
    with pytest.raises(nashgrid.InputError, match="not one of"):
        nashgrid.solve(*PD, method="magic")
    with pytest.raises(nashgrid.InputError, match="needs a two-player game"):
        nashgrid.solve(*three_player_game(0), method="all")
    with pytest.raises(nashgrid.InputError, match="shape"):
        nashgrid.solve([[1, 2]], [[1, 2, 3]])
    with pytest.raises(nashgrid.InputError) as info:
        nashgrid.solve([[1, "x"], [0, 0]], [[0, 0], [0, 0]])
    assert info.value.field == "payoffs[player 1][0,1]"
    with pytest.raises(nashgrid.InputError, match="not finite"):
        nashgrid.solve([[1, float("nan")], [0, 0]], [[0, 0], [0, 0]])
