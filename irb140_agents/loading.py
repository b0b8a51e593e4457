"""`load_pretrained(name)`: a shipped agent and the env it was trained on, ready to run.

Example (one episode of `pretrained:gains-residual-v1` on an `industrial` robot)::

    from irb140_agents import load_pretrained

    model, env = load_pretrained("gains-residual-v1", randomization="industrial")
    obs, info = env.reset(seed=100_000)
    done, total = False, 0.0
    while not done:
        action, _ = model.predict(obs)  # normalised as in training, deterministic
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        done = terminated or truncated
    print(f"return {total:.1f}, last path error {info['path_error_mm']:.1f} mm")

Importing this module imports neither torch nor Stable-Baselines3; `load_pretrained`
does.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

import irb140_env

from .policies import PRETRAINED

__all__ = ["load_pretrained"]


def load_pretrained(name: str, **env_kwargs: Any) -> tuple[Any, gym.Env]:
    """A shipped agent as `(model, env)`.

    Args:
        name: one of `irb140_agents.policies.PRETRAINED` (`"gains-v1"`, `"residual-v1"`,
            `"gains-residual-v1"` on v1; `"gains"`, `"residual"` on v0), with or without
            the `"pretrained:"` prefix.
        **env_kwargs: env arguments over the agent's training ones, e.g.
            `randomization="industrial"` (a preset to evaluate on) or `laps=1`; arguments
            that change the action or observation size (`action_mode`, `history_steps`)
            are refused.

    Needs the `demo` extra (torch and Stable-Baselines3).

    Returns:
        model: a `TrainedPolicy`: `model.predict(obs) -> (action, None)` takes the raw
            observation (n_obs,) or a batch (N, n_obs), normalises it with the training's
            `VecNormalize` statistics (if it had them) and returns the deterministic
            action (n_act,) / (N, n_act) in [-1, 1]; `model.model` is the SB3 model,
            `model.env_kwargs` the training env's arguments.
        env: `irb140_env.make(<its env id>, **training env arguments, **env_kwargs)`, a
            Gymnasium env (TimeLimit at its own length: 639 steps = 3 laps by default)
            built exactly as the agent was trained (base controller, base gains, gain
            range, history, randomization mixture, reward scales).

    Raises:
        ValueError: an unknown name (listing the shipped ones), or `env_kwargs` that give
            the env another action or observation size than the agent's.
        RuntimeError: the `demo` extra is not installed (one line: the missing module and
            the install command).
    """
    from .resources import require_extra

    require_extra("demo")
    from .training.factory import load_trained  # torch and SB3

    bare = name.removeprefix("pretrained:")
    if bare not in PRETRAINED:
        raise ValueError(f"unknown pretrained agent {name!r}; choose from {list(PRETRAINED)}")
    model = load_trained(PRETRAINED[bare], name=f"pretrained:{bare}")
    env = irb140_env.make(model.config.env_id, **{**model.env_kwargs, **env_kwargs})
    for what, theirs, ours in (
        ("acts", model.model.action_space.shape, env.action_space.shape),
        ("observes", model.model.observation_space.shape, env.observation_space.shape),
    ):
        if theirs != ours:
            env.close()
            raise ValueError(
                f"pretrained:{bare} {what} with shape {theirs} but env_kwargs {env_kwargs} "
                f"give {ours}; leave action_mode and history_steps as trained"
            )
    return model, env
