"""nashgrid.solve: equilibria of strategic-form games (the methods of ``nashgrid solve``)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _nashgrid

Number = Union[Fraction, float]

METHODS = ("lh", "all", "support", "pure", "minimax", "ce", "cce")


def _text(x: Any) -> str:
    return str(x)


def _show(values: Sequence[Any]) -> str:
    return "[" + ", ".join(_text(v) for v in values) + "]"


@dataclass(frozen=True)
class Equilibrium:
    """A mixed-strategy Nash equilibrium: ``strategies[p][a]`` is player p's probability of
    action a, ``payoffs[p]`` player p's expected payoff. Numbers are ``Fraction`` when the
    method solved exactly, else ``float``. ``value`` is the zero-sum value (method minimax)."""

    strategies: Tuple[Tuple[Number, ...], ...]
    payoffs: Tuple[Number, ...]
    value: Optional[Number] = None

    def __repr__(self) -> str:
        s = "[" + ", ".join(_show(x) for x in self.strategies) + "]"
        extra = "" if self.value is None else f", value={self.value}"
        return f"Equilibrium(strategies={s}, payoffs={_show(self.payoffs)}{extra})"


@dataclass(frozen=True, eq=False)
class CorrelatedEquilibrium:
    """A (coarse) correlated equilibrium: ``distribution`` is a float array of shape
    (actions of player 1, ..., actions of player n), the probability of each pure profile;
    ``payoffs[p]`` player p's expected payoff under it."""

    distribution: np.ndarray
    payoffs: Tuple[float, ...]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, CorrelatedEquilibrium):
            return NotImplemented
        return bool(np.array_equal(self.distribution, other.distribution)) and self.payoffs == other.payoffs

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        d = _show(self.distribution.reshape(-1).tolist())
        return f"CorrelatedEquilibrium(distribution={d}, payoffs={_show(self.payoffs)})"


def _arrays(payoffs: Sequence[Any]) -> Tuple[List[int], List[Any]]:
    """Payoff arrays -> (actions per player, payoffs laid out [profile * n + player])."""
    arrays = [np.asarray(p, dtype=object) for p in payoffs]
    if len(arrays) == 1:
        a = arrays[0]
        if a.ndim < 2 or a.shape[0] != a.ndim - 1:
            raise _nashgrid.InputError(
                "payoffs: one array must have shape (n, a_1, ..., a_n) for n players; "
                f"this one has shape {a.shape} (or give one array per player)"
            )
        arrays = [a[p] for p in range(a.shape[0])]
    n = len(arrays)
    shape = arrays[0].shape
    for p, a in enumerate(arrays):
        if a.shape != shape or a.ndim != n:
            raise _nashgrid.InputError(
                f"payoffs: player {p + 1}'s array has shape {a.shape}; a game of {n} players "
                f"needs {n} arrays of the same {n}-dimensional shape (player 1's is {shape})"
            )
    flat = np.stack(arrays, axis=-1).reshape(-1)
    return [int(k) for k in shape], list(flat)


def _result(raw: dict, shape: Optional[List[int]]) -> list:
    if raw["kind"] == "correlated":
        out = []
        for dist, pay in raw["equilibria"]:
            d = np.asarray(dist, dtype=float)
            if shape is not None:
                d = d.reshape(shape)
            out.append(CorrelatedEquilibrium(d, tuple(pay)))
        return out
    value = raw.get("value")
    return [
        Equilibrium(tuple(tuple(s) for s in st), tuple(pay), value) for st, pay in raw["equilibria"]
    ]


def solve(
    *payoffs: Any,
    method: str = "lh",
    label: int = 0,
    objective: str = "utilitarian",
    exact: Optional[bool] = None,
    max_memory: int = 0,
) -> list:
    """Equilibria of a strategic-form game, by the methods of ``nashgrid solve``.

    The game is one payoff array per player (``solve(A, B)`` for a bimatrix game, ``A[r][c]``
    the row player's payoff), one array of shape (n, a_1, ..., a_n), or the path of a Gambit
    ``.nfg`` file. Entries may be ints, ``Fraction``s, floats (read as their shortest decimal,
    0.1 = 1/10) or text ("1/3").

    method: ``lh`` (Lemke-Howson from ``label``: 0..m-1 row actions, m..m+n-1 column
    actions), ``all`` (every extreme equilibrium), ``support`` (support enumeration; for more
    than two players a floating-point search), ``pure``, ``minimax`` (zero-sum on player 1's
    payoffs), ``ce``, ``cce`` (joint distributions; ``objective`` utilitarian, egalitarian,
    republican or libertarian).

    exact: None (default) gives ``Fraction``s wherever the method is exact (lh, all, pure, and
    support for two players) and floats otherwise; False rounds exact results once to the
    nearest float, as the command does without --exact; True refuses the floating-point
    methods. ``max_memory`` (MiB, 0 = no limit) bounds method ``all``.

    Returns a list of ``Equilibrium`` (``CorrelatedEquilibrium`` for ce and cce). Bad input
    raises ``nashgrid.InputError`` with the command's message.
    """
    if len(payoffs) == 0:
        raise TypeError("solve() needs the payoff arrays or the path of an .nfg file")
    common = (method, int(label), objective, exact, int(max_memory))
    if len(payoffs) == 1 and isinstance(payoffs[0], (str, os.PathLike)):
        raw = _nashgrid.solve_nfg(os.fspath(payoffs[0]), *common)
    else:
        shape, flat = _arrays(payoffs)
        raw = _nashgrid.solve_arrays(shape, flat, *common)
    return _result(raw, list(raw["shape"]))
