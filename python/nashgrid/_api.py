"""Scenarios, games, analysis and training: the Python face of ``nashgrid show``,
``analyze`` and ``train`` (docs/python.md)."""

from __future__ import annotations

import os
import warnings
from fractions import Fraction
from typing import Any, Iterable, List, Mapping, Optional, Sequence, Union

from . import _nashgrid
from ._nashgrid import Analysis, Game, Scenario, TrainingResult

ScenarioLike = Union[str, "os.PathLike[str]", Scenario, Game]

ALGORITHMS = ("nashq", "iql", "friend", "foe", "ceq-u", "ceq-e", "ceq-r", "ceq-l", "wolf")


def scenarios() -> List[str]:
    """The built-in scenarios' names (``nashgrid scenarios --names``)."""
    return list(_nashgrid.builtin_scenario_names())


def _set_list(overrides: Union[None, Mapping[str, Any], Iterable[str]]) -> List[str]:
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        out = []
        for name, value in overrides.items():
            if isinstance(value, Fraction):
                value = f"{value.numerator}/{value.denominator}"
            elif isinstance(value, float):
                value = repr(value)
            out.append(f"{name}={value}")
        return out
    if isinstance(overrides, str):
        return [overrides]
    return [str(s) for s in overrides]


def scenario(
    name_or_path: Union[str, "os.PathLike[str]"],
    set: Union[None, Mapping[str, Any], Iterable[str]] = None,  # noqa: A002 (the command's name)
) -> Scenario:
    """A built-in scenario (see ``scenarios()``) or a YAML file, with ``--set``-style
    overrides: ``set={"p": Fraction(1, 3), "discount": "0.9"}`` or ``set=["p=1/3"]``. Values
    are exact (ints, Fractions, text like 1/3; floats by their shortest decimal). Bad files
    raise ``nashgrid.InputError`` with the command's file:line:column message."""
    arg = os.fspath(name_or_path)
    s = _nashgrid.load_scenario(arg, _set_list(set))
    s._argument = arg
    s._sets = _set_list(set)
    return s


def _scenario_and_game(what: ScenarioLike, overrides: Any = None):
    """(the name the command would be given, the compiled game)."""
    if isinstance(what, Game):
        if overrides:
            raise _nashgrid.InputError("set: a compiled Game takes no overrides (give the scenario)")
        return getattr(what, "_argument", "game"), what
    if not isinstance(what, Scenario):
        what = scenario(what, overrides)
    elif overrides:
        what = scenario(what._argument, list(what._sets) + _set_list(overrides))
    game = what.compile()
    game._argument = getattr(what, "_argument", what.name)
    return game._argument, game


def compile(what: ScenarioLike, set: Any = None) -> Game:  # noqa: A001, A002
    """The compiled stochastic game of a scenario (name, path or ``Scenario``)."""
    return _scenario_and_game(what, set)[1]


def analyze(
    what: ScenarioLike,
    *,
    set: Any = None,  # noqa: A002
    selection: Optional[str] = None,
    states: Optional[Sequence[str]] = None,
    all_states: bool = False,
    search: Optional[bool] = None,
    max_iterations: int = 0,
) -> Analysis:
    """Solves a scenario exactly, as ``nashgrid analyze`` does: Nash value iteration under the
    stage-equilibrium ``selection`` rule (first[:K], welfare, maxmin, own:P, random:SEED;
    default first:0, and when that reaches no fixed point the next rule that is certified, as
    the command does: ``selection`` then names the rule analyzed), the exact certificate,
    NashConv, and the equilibria found under the
    other rules (``search``: None runs it when no ``selection`` is given and the game has at
    most 20000 states, as the command does; True / False as --search / --no-search).
    ``max_iterations`` is the sweep budget of each rule (0: the command's default).

    ``states`` (labels like "8,5") and ``all_states`` choose the states the ``text()`` and
    ``json()`` renderings show; ``stage(state)`` gives any state's exact table. A rule that
    reaches no fixed point is listed in ``failed_rules`` and warned about (RuntimeWarning)."""
    name, game = _scenario_and_game(what, set)
    a = _nashgrid.analyze(
        game,
        name,
        "first:0" if selection is None else selection,
        selection is not None,
        list(states or []),
        bool(all_states),
        search,
        int(max_iterations),
    )
    if a.failed_rules:
        warnings.warn(
            "; ".join(a.failed_rules) + " (no fixed point; max_iterations raises the budget)", RuntimeWarning, 2
        )
    return a


def train(
    what: ScenarioLike,
    *,
    set: Any = None,  # noqa: A002
    algo: str = "nashq",
    steps: Optional[Union[int, str]] = None,
    episodes: Optional[Union[int, str]] = None,
    seed: int = 0,
    alpha: str = "visits",
    selection: str = "first",
    q_init: float = 0.0,
    max_episode_steps: int = 10000,
    metrics_every: Optional[Union[int, str]] = None,
    exploit_prob: float = 0.5,
    wolf_delta_win: float = 0.01,
    wolf_delta_lose: float = 0.04,
    eq_tol: float = 1e-2,
) -> TrainingResult:
    """One learning run in self-play, as ``nashgrid train`` makes it (the same options under
    their Python names, the same seeds, the same numbers). ``algo`` is one of ``ALGORITHMS``;
    ``steps`` (default 100000) or ``episodes``; ``exploit_prob`` is the paper's epsilon, the
    probability of exploiting. Ctrl-C stops the run (KeyboardInterrupt)."""
    name, game = _scenario_and_game(what, set)
    options = dict(
        algo=algo,
        steps=steps,
        episodes=episodes,
        seed=seed,
        alpha=alpha,
        selection=selection,
        q_init=q_init,
        max_episode_steps=max_episode_steps,
        metrics_every=metrics_every,
        exploit_prob=exploit_prob,
        wolf_delta_win=wolf_delta_win,
        wolf_delta_lose=wolf_delta_lose,
        eq_tol=eq_tol,
    )
    return _nashgrid.train(game, name, options)


class Reproduction:
    """What ``reproduce()`` wrote: ``report`` (report.html), ``out`` (the folder),
    ``numbers`` (numbers.json, loaded: every computed number beside the published one),
    ``compared`` / ``differences`` (published numbers compared, and how many differ from
    ours, each with its reason in the report) and ``seconds``."""

    def __init__(self, out: str, summary: Mapping[str, Any]):
        import json
        import pathlib

        self.out = pathlib.Path(out)
        self.report = pathlib.Path(summary["report"])
        self.compared = int(summary["compared"])
        self.differences = int(summary["differences"])
        self.seconds = float(summary["seconds"])
        with open(self.out / "numbers.json", encoding="utf-8") as f:
            self.numbers = json.load(f)

    def __repr__(self) -> str:
        return (
            f"Reproduction(report={str(self.report)!r}, compared={self.compared}, "
            f"differences={self.differences}, seconds={self.seconds:.1f})"
        )


def reproduce(
    out: Union[str, "os.PathLike[str]"] = "reproduction",
    *,
    quick: bool = False,
    jobs: int = 1,
    seeds: Optional[int] = None,
    seed: int = 2026,
    progress: Optional[bool] = None,
) -> Reproduction:
    """Recomputes the paper on the built-in scenarios, as ``nashgrid reproduce`` does (the
    same options, the same files, the same numbers): out/report.html, out/numbers.json,
    out/data/*.csv, out/figures. ``quick``: a few seeds and fewer learning steps (about a
    minute); ``jobs`` worker threads (0: one per core; the results do not depend on it);
    ``seeds`` runs per setting (None: 3 with quick, else 20); ``progress`` bars on stderr
    (None: when stderr is a terminal). Ctrl-C stops it (KeyboardInterrupt); report.html is
    then not written."""
    import sys

    if progress is None:
        progress = bool(getattr(sys.stderr, "isatty", lambda: False)())
    out = os.fspath(out)
    summary = _nashgrid.reproduce(out, bool(quick), int(jobs), int(seeds or 0), int(seed), bool(progress))
    return Reproduction(out, summary)
