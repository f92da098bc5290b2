"""nashgrid.parallel_env: PettingZoo's own API and seed tests on every built-in and on a
3-robot scenario, and a random-policy loop checked against the game's law. Gymnasium and
PettingZoo come from pip or from the vendored copy on PYTHONPATH; under CI=true they must be
there (the test fails instead of skipping)."""

from __future__ import annotations

import os

import numpy as np
import pytest

import nashgrid

HERE = os.path.dirname(os.path.abspath(__file__))
THREE = os.path.join(HERE, "data", "three-robots.yaml")

try:
    import gymnasium  # noqa: F401
    import pettingzoo  # noqa: F401
    from pettingzoo.test import parallel_api_test, parallel_seed_test, seed_test
    from pettingzoo.utils.conversions import parallel_to_aec

    MISSING = None
except ImportError as e:  # pragma: no cover - depends on the machine
    MISSING = str(e)

if MISSING is not None:
    if os.environ.get("CI", "").lower() == "true":
        raise RuntimeError(f"CI=true but gymnasium/pettingzoo cannot be imported ({MISSING}); "
                           "put shared/vendor/python on PYTHONPATH")
    pytest.skip(f"gymnasium/pettingzoo not installed ({MISSING})", allow_module_level=True)

SCENARIOS = nashgrid.scenarios() + [THREE]


@pytest.mark.parametrize("name", SCENARIOS)
def test_pettingzoo_parallel_api(name):
    env = nashgrid.parallel_env(name)
    parallel_api_test(env, num_cycles=1000)
    assert env.possible_agents == [f"robot_{k + 1}" for k in range(env.game.num_players)]


@pytest.mark.parametrize("name", SCENARIOS)
def test_pettingzoo_seed_tests(name):
    seed_test(lambda: parallel_to_aec(nashgrid.parallel_env(name)), num_cycles=200)
    parallel_seed_test(lambda: nashgrid.parallel_env(name, invalid_action="random"), num_cycles=200)


def test_random_policy_loop_follows_the_law():
    env = nashgrid.parallel_env("hu-wellman-gg2", render_mode="ansi")
    g = env.game
    law = g.law()
    rng = np.random.default_rng(0)
    obs, infos = env.reset(seed=5)
    assert list(obs["robot_1"]["observation"]) == list(g.positions()[g.start_state])
    assert "S1" in env.render() and "step 0" in env.render()
    total = {a: 0.0 for a in env.possible_agents}
    steps = 0
    while env.agents:
        actions = {}
        for a in env.agents:
            mask = obs[a]["action_mask"]
            actions[a] = int(rng.choice(np.flatnonzero(mask)))
        s = infos["robot_1"]["state"]
        obs, rewards, terms, truncs, infos = env.step(actions)
        steps += 1
        nxt = env.state()
        # the step is one of the outcomes the law allows for this joint action
        local = [g.legal_actions(s, i).index(actions[a]) for i, a in enumerate(env.possible_agents)]
        j = g.joint_offset(s) + g.joint_index(s, local)
        lo, hi = law["transition_offset"][j], law["transition_offset"][j + 1]
        reached = [tuple(g.positions()[law["next"][k]]) for k in range(lo, hi)]
        assert tuple(nxt) in reached
        for a in rewards:
            total[a] += rewards[a]
        if any(terms.values()):
            assert g.is_terminal(infos["robot_1"]["state"])
    assert steps <= env.max_cycles
    assert "robots at" in env.render()


def test_masked_actions_and_options():
    env = nashgrid.parallel_env("paper-1", max_cycles=3)
    obs, _ = env.reset(seed=1)
    mask = obs["robot_1"]["action_mask"]
    illegal = int(np.flatnonzero(mask == 0)[0])
    legal = int(np.flatnonzero(mask)[0])
    with pytest.raises(nashgrid.InputError, match="may not take action"):
        env.step({"robot_1": illegal, "robot_2": int(np.flatnonzero(obs["robot_2"]["action_mask"])[0])})
    steps = 0
    while env.agents:
        obs, _, terms, truncs, _ = env.step({a: int(np.flatnonzero(obs[a]["action_mask"])[0]) for a in env.agents})
        steps += 1
    assert steps <= 3 and (all(truncs.values()) == (steps == 3 and not any(terms.values())))
    with pytest.raises(nashgrid.InputError, match="episode is over"):
        env.step({"robot_1": legal, "robot_2": legal})
    # the same seed, the same episode; random replacement of masked actions is seeded too
    runs = []
    for _ in range(2):
        e = nashgrid.parallel_env("hu-wellman-gg2", invalid_action="random")
        o, _ = e.reset(seed=11)
        trace = []
        while e.agents:
            o, r, *_ = e.step({a: 0 for a in e.agents})
            trace.append((tuple(e.state()), tuple(r.values())))
        runs.append(trace)
    assert runs[0] == runs[1]
    with pytest.raises(nashgrid.InputError):
        nashgrid.parallel_env("paper-1", render_mode="human")
    overridden = nashgrid.parallel_env("hu-wellman-gg2", set={"b": 0})
    assert overridden.game.num_states == nashgrid.compile("hu-wellman-gg2").num_states
