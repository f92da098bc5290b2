"""nashgrid: exact Nash equilibria and multi-agent learning for robots on grids.

The C++ library of the ``nashgrid`` command, from Python (docs/python.md):

    import nashgrid
    nashgrid.solve([[3, 0], [5, 1]], [[3, 5], [0, 1]], method="all")

Exact numbers are ``fractions.Fraction``; tables are NumPy arrays. Errors are
``nashgrid.Error`` subclasses; bad input is ``nashgrid.InputError`` (also a ValueError) whose
message is the command's "file:line:column: field: reason".
"""

from __future__ import annotations

from ._nashgrid import (
    Error,
    InputError,
    IoError,
    ModelError,
    ResourceLimitError,
    SolverError,
)
from ._api import ALGORITHMS, Reproduction, analyze, compile, reproduce, scenario, scenarios, train
from ._nashgrid import Analysis, Game, Scenario, TrainingResult
from ._solve import METHODS, CorrelatedEquilibrium, Equilibrium, solve

__version__ = "0.1.0"

__all__ = [
    "Error",
    "InputError",
    "IoError",
    "ModelError",
    "ResourceLimitError",
    "SolverError",
    "METHODS",
    "Equilibrium",
    "CorrelatedEquilibrium",
    "solve",
    "ALGORITHMS",
    "Scenario",
    "Game",
    "Analysis",
    "TrainingResult",
    "scenarios",
    "scenario",
    "compile",
    "analyze",
    "train",
    "reproduce",
    "Reproduction",
    "parallel_env",
]


def parallel_env(scenario, **options):
    """A PettingZoo ParallelEnv of a scenario (name, path, ``Scenario`` or ``Game``); see
    ``nashgrid.env.NashgridParallelEnv`` for the options. Imports gymnasium and pettingzoo."""
    from .env import NashgridParallelEnv

    return NashgridParallelEnv(scenario, **options)
