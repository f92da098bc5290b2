"""``nashgrid.parallel_env``: a scenario as a PettingZoo ``ParallelEnv``.

Every robot is an agent (``robot_1``, ``robot_2``, ...) that moves at the same time as the
others; the step is drawn from the compiled game's exact transition law by nashgrid's own
seeded generator (game/environment.h), so the same seed gives the same episode as the
command's simulations. This module imports gymnasium and pettingzoo (pip install pettingzoo);
the rest of the package does not.
"""

from __future__ import annotations

import secrets
from typing import Any, Dict, Optional

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from . import _api, _nashgrid


class NashgridParallelEnv(ParallelEnv):
    """A nashgrid scenario as a PettingZoo parallel environment.

    Observations: for each agent a dict with ``observation``, the cell index of every robot
    (robot 1 first; ``Game.cell_labels`` names them), and ``action_mask``, 1 for the actions
    (indices into ``action_names``) the agent may take now. Actions: ``Discrete(len(
    action_names))``. Rewards are the game's per-step rewards; every agent terminates when the
    game reaches a terminal state and is truncated after ``max_cycles`` steps.

    Options: ``set`` (``--set``-style overrides), ``max_cycles`` (default 1000),
    ``render_mode`` (None or "ansi"), ``invalid_action``: "raise" (default: a masked action is
    a ValueError) or "random" (replaced by a uniformly random legal action drawn from the
    environment's seeded generator).
    """

    metadata = {"name": "nashgrid_v0", "render_modes": ["ansi"], "is_parallelizable": True}

    def __init__(
        self,
        scenario: Any,
        *,
        set: Any = None,  # noqa: A002
        max_cycles: int = 1000,
        render_mode: Optional[str] = None,
        invalid_action: str = "raise",
    ) -> None:
        if render_mode not in (None, "ansi"):
            raise _nashgrid.InputError(f"render_mode: '{render_mode}' is not None or 'ansi'")
        if invalid_action not in ("raise", "random"):
            raise _nashgrid.InputError(f"invalid_action: '{invalid_action}' is not 'raise' or 'random'")
        if isinstance(scenario, _nashgrid.Game):
            self._scenario = None
            self.game = scenario
        else:
            if not isinstance(scenario, _nashgrid.Scenario) or set:
                scenario = (
                    _api.scenario(scenario, set)
                    if not isinstance(scenario, _nashgrid.Scenario)
                    else _api.scenario(scenario._argument, list(scenario._sets) + _api._set_list(set))
                )
            self._scenario = scenario
            self.game = scenario.compile()
        self.render_mode = render_mode
        self.max_cycles = int(max_cycles)
        self.invalid_action = invalid_action
        g = self.game
        n = g.num_players
        self.action_names = list(g.action_names)
        self.possible_agents = [f"robot_{i + 1}" for i in range(n)]
        self.agents = []
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        num_actions = len(self.action_names)
        cells = len(g.cell_labels)
        self._action_spaces = {a: spaces.Discrete(num_actions) for a in self.possible_agents}
        self._observation_spaces = {
            a: spaces.Dict(
                {
                    "observation": spaces.MultiDiscrete(np.full(n, cells, dtype=np.int64)),
                    "action_mask": spaces.Box(0, 1, shape=(num_actions,), dtype=np.int8),
                }
            )
            for a in self.possible_agents
        }
        self.state_space = spaces.MultiDiscrete(np.full(n, cells, dtype=np.int64))
        self._masks = g.action_mask()
        self._positions = g.positions().astype(np.int64)
        self._sim = _nashgrid.Simulation(g, 0)
        self._seeded = False
        self._state = g.start_state
        self._rewards = np.zeros(n)

    def observation_space(self, agent: str) -> spaces.Space:
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self._action_spaces[agent]

    def _observations(self) -> Dict[str, Dict[str, np.ndarray]]:
        s = self._state
        pos = self._positions[s].copy()
        return {
            a: {"observation": pos.copy(), "action_mask": self._masks[s, i].copy()}
            for i, a in enumerate(self.possible_agents)
            if a in self.agents
        }

    def _infos(self) -> Dict[str, Dict[str, Any]]:
        label = self.game.state_label(self._state)
        return {a: {"state": int(self._state), "state_label": label} for a in self.agents}

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        """Starts an episode at the scenario's start. With ``seed`` the generator is seeded
        anew; without, it continues (or, the first time, is seeded from the OS)."""
        if seed is not None:
            self._state = self._sim.reset(int(seed) % (1 << 64))
            self._seeded = True
        elif self._seeded:
            self._state = self._sim.restart()
        else:
            self._state = self._sim.reset(secrets.randbits(64))
            self._seeded = True
        self.agents = list(self.possible_agents)
        return self._observations(), self._infos()

    def step(self, actions: Dict[str, Any]):
        if not self.agents:
            raise _nashgrid.InputError("actions: the episode is over: call reset()")
        g = self.game
        s = self._state
        local = []
        for i, agent in enumerate(self.possible_agents):
            legal = g.legal_actions(s, i)
            if agent not in actions:
                if len(legal) == 1:
                    local.append(0)
                    continue
                raise _nashgrid.InputError(f"actions: no action for {agent}")
            a = int(actions[agent])
            if a in legal:
                local.append(legal.index(a))
            elif self.invalid_action == "random":
                local.append(legal.index(self._sim.uniform_legal(i)))
            else:
                name = self.action_names[a] if 0 <= a < len(self.action_names) else str(a)
                allowed = ", ".join(self.action_names[k] for k in legal)
                raise _nashgrid.InputError(
                    f"actions: {agent} may not take action {a} ({name}) in state "
                    f"({g.state_label(s)}); legal: {allowed} (see the action_mask)"
                )
        nxt, rewards, terminated, _, _ = self._sim.step(g.joint_index(s, local))
        self._state = nxt
        truncated = not terminated and self._sim.steps >= self.max_cycles
        agents = list(self.agents)
        obs = self._observations()
        infos = self._infos()
        rew = {a: float(rewards[self._index[a]]) for a in agents}
        terms = {a: bool(terminated) for a in agents}
        truncs = {a: bool(truncated) for a in agents}
        if terminated or truncated:
            self.agents = []
        return obs, rew, terms, truncs, infos

    def state(self) -> np.ndarray:
        """Every robot's cell index (the joint state)."""
        return self._positions[self._state].copy()

    def render(self) -> Optional[str]:
        """The map with every robot's current cell (S<k> marks robot k), as ANSI text."""
        if self.render_mode is None:
            from gymnasium import logger

            logger.warn("render() without render_mode: create the env with render_mode='ansi'")
            return None
        s = self._state
        head = f"step {self._sim.steps}: robots at ({self.game.state_label(s)})"
        if self.game.is_terminal(s):
            head += ", game over"
        if self._scenario is None:
            return head + "\n"
        return head + " (S<k> = robot k now, G<k> = its goals)\n" + self._scenario.draw_positions(
            [int(c) for c in self._positions[s]]
        )

    def close(self) -> None:
        pass
