"""rl-zoo3 with the IRB 140 envs: a launcher, the shipped hyperparameters, and rl-zoo3 run
folders read back as policies.

Launcher, `python -m irb140_agents.training.zoo COMMAND [rl-zoo3 arguments]`, COMMAND one of
`train`, `enjoy`, `record_video`: runs `python -m rl_zoo3.COMMAND` after importing
`irb140_env` (so `record_video`, which has no `--gym-packages`, finds the ids) and after
adding `irb140_env` to the forkserver's preloaded modules (so that `--vec-env subproc`
workers find them too). `train` gives rl-zoo3's evaluation env the conf file's
`env_kwargs` (which rl-zoo3 2.9.2 passes to the training env only). `train` without
`--conf-file` gets the shipped hyperparameters of
`--algo`, `irb140_agents/configs/zoo_<algo>.yml` (`ZOO_FILES`): files in rl-zoo3's own format
(env id -> hyperparameters, with `env_kwargs` for the v1 agents' env) that
`python -m rl_zoo3.train --conf-file` reads as they are. A fourth command,
`hyperparams --algo ALGO`, prints one.

An rl-zoo3 run folder (`logs/<algo>/<env>_<n>/`, holding `<env>.zip` and `<env>/` with
`args.yml`, `config.yml`, `vecnormalize.pkl`) is read by `zoo_run_members`, which
`irb140_agents.training.factory.load_trained` uses, so
`irb140 evaluate --policy logs/ppo/IRB140-...-v0_1` evaluates it like any trained agent.

This module imports neither torch nor Stable-Baselines3 (rl-zoo3 does, when it runs).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from ..resources import CONFIGS, shipped_file

__all__ = [
    "COMMANDS",
    "ZOO_ALGOS",
    "ZOO_FILES",
    "hyperparams",
    "is_zoo_run",
    "zoo_file",
    "zoo_run_members",
    "main",
]

COMMANDS = ("train", "enjoy", "record_video")
ZOO_ALGOS = ("ppo", "sac", "td3")
ZOO_FILES = {algo: shipped_file(CONFIGS, f"zoo_{algo}.yml") for algo in ZOO_ALGOS}
"""algo -> its shipped rl-zoo3 hyperparameter file (a `--conf-file` for rl_zoo3.train)."""


def zoo_file(algo: str) -> Path:
    """The shipped rl-zoo3 hyperparameter file of `algo` (ppo, sac, td3).

    Raises:
        ValueError: an algorithm without a file (lists those shipped).
    """
    if algo.lower() not in ZOO_FILES:
        raise ValueError(f"no rl-zoo3 hyperparameters for {algo!r}; shipped: {list(ZOO_FILES)}")
    return ZOO_FILES[algo.lower()]


def hyperparams(algo: str) -> dict[str, dict[str, Any]]:
    """The shipped rl-zoo3 hyperparameters of `algo` (ppo, sac, td3): env id -> settings
    (rl-zoo3's keys, `policy_kwargs` and `normalize` as the strings it evaluates).

    Raises:
        ValueError: an algorithm without a file (lists those shipped).
    """
    import yaml

    return yaml.safe_load(zoo_file(algo).read_text())


# ------------------------------------------------------------------------ run folders
def _zoo_params_folder(path: Path) -> Path | None:
    """`<run>/<env>/` (where rl-zoo3 keeps args.yml) if `path` is an rl-zoo3 run."""
    if not path.is_dir():
        return None
    for child in sorted(path.iterdir()):
        if child.is_dir() and (child / "args.yml").is_file() and (child / "config.yml").is_file():
            return child
    return None


def is_zoo_run(path: str | Path) -> bool:
    """Whether `path` is an rl-zoo3 run folder (`<env>/args.yml` and `config.yml` inside)."""
    return _zoo_params_folder(Path(path)) is not None


def _normalize_settings(value: Any) -> dict[str, Any] | bool:
    """rl-zoo3's `normalize` hyperparameter (bool, dict or its repr string) as a dict or
    False."""
    import ast

    if isinstance(value, str):
        try:
            value = ast.literal_eval(value)
        except (ValueError, SyntaxError):
            raise ValueError(f"cannot read rl-zoo3 normalize setting {value!r}") from None
    if value is True:
        return {"norm_obs": True, "norm_reward": False}
    return dict(value) if isinstance(value, dict) else False


def zoo_run_members(path: str | Path) -> dict[str, bytes]:
    """The model, normalisation and a `config.yaml` (the `TrainConfig` of the run) of an
    rl-zoo3 run folder, in the member format of `irb140_agents.training.factory.load_trained`.

    The model is `<run>/<env>.zip` (the final one), else `best_model.zip`. The config's
    env kwargs are the registered id's (its action mode) updated by the hyperparameter
    file's `env_kwargs`, then by the run's `--env-kwargs` (as rl-zoo3 builds its env).

    Raises:
        ValueError: not a run folder, no model in it, or an env id of another package.
    """
    import yaml

    import irb140_env

    path = Path(path)
    params = _zoo_params_folder(path)
    if params is None:
        raise ValueError(f"{path}: not an rl-zoo3 run folder (no <env>/args.yml in it)")
    args = yaml.load((params / "args.yml").read_text(), Loader=yaml.UnsafeLoader)
    config = yaml.load((params / "config.yml").read_text(), Loader=yaml.UnsafeLoader)
    config = dict(config) if not isinstance(config, dict) else config
    env_id = str(args["env"]).removeprefix(irb140_env.PACKAGE_PREFIX)
    if env_id not in irb140_env.ENV_IDS:
        raise ValueError(f"{path}: trained on {env_id!r}, not one of {list(irb140_env.ENV_IDS)}")
    models = [path / f"{params.name}.zip", path / "best_model.zip"]
    model = next((m for m in models if m.is_file()), None)
    if model is None:
        raise ValueError(f"{path}: no model ({models[0].name} or best_model.zip) in this folder")
    env_kwargs = {
        **irb140_env.ENV_IDS[env_id],
        **(config.get("env_kwargs") or {}),
        **(args.get("env_kwargs") or {}),
    }
    train_config = {
        "algorithm": str(args["algo"]).upper(),
        "description": f"rl-zoo3 run {path}",
        "env_id": env_id,
        "env_kwargs": env_kwargs,
        "normalize": _normalize_settings(config.get("normalize", False)),
        "seed": int(args.get("seed") or 0),
    }
    members = {
        "model.zip": model.read_bytes(),
        "config.yaml": yaml.safe_dump(train_config).encode(),
    }
    if (params / "vecnormalize.pkl").is_file():
        members["vecnormalize.pkl"] = (params / "vecnormalize.pkl").read_bytes()
    return members


# --------------------------------------------------------------------------- launcher
def _forkserver_preload_irb140_env() -> None:
    """SubprocVecEnv workers start from the forkserver, which imports only `__main__`
    (here rl_zoo3's script, whose `--gym-packages` import runs under `if __name__ ==
    "__main__"`): preloading `irb140_env` there registers the ids in every worker."""
    import multiprocessing

    multiprocessing.set_forkserver_preload(["__main__", "irb140_env"])


def _argument(argv: list[str], flag: str) -> str | None:
    for i, arg in enumerate(argv):
        if arg == flag and i + 1 < len(argv):
            return argv[i + 1]
        if arg.startswith(flag + "="):
            return arg.split("=", 1)[1]
    return None


def _shipped_conf_file(argv: list[str]) -> list[str]:
    """`--conf-file <the shipped zoo_<algo>.yml>`."""
    return ["--conf-file", str(zoo_file(_argument(argv, "--algo") or "ppo"))]


def _eval_env_kwargs(argv: list[str]) -> list[str]:
    """`--eval-env-kwargs` with the conf file's `env_kwargs` of `--env`, unless the command
    line gives env kwargs itself: rl-zoo3 2.9.2 builds its evaluation env without the
    file's `env_kwargs` (the shipped v1 entries: 25 observations instead of the agent's
    97, a crash at the first evaluation)."""
    import yaml

    if _argument(argv, "--env-kwargs") or _argument(argv, "--eval-env-kwargs"):
        return []
    conf = _argument(argv, "--conf-file") or _argument(argv, "-conf")
    env_id = _argument(argv, "--env")
    if conf is None or env_id is None or Path(conf).suffix not in (".yml", ".yaml"):
        return []
    try:
        settings = yaml.safe_load(Path(conf).read_text()).get(env_id) or {}
    except (OSError, AttributeError, yaml.YAMLError):
        return []  # rl-zoo3 reports a missing or bad file itself
    env_kwargs = settings.get("env_kwargs") or {}
    if not env_kwargs:
        return []
    return ["--eval-env-kwargs", *(f"{key}:{value!r}" for key, value in env_kwargs.items())]


def main(argv: list[str] | None = None) -> int:
    import runpy

    argv = list(sys.argv[1:] if argv is None else argv)
    usage = (
        f"usage: python -m irb140_agents.training.zoo {{{','.join(COMMANDS)},hyperparams}} "
        "[arguments]"
    )
    if not argv or argv[0] not in (*COMMANDS, "hyperparams"):
        print(usage, file=sys.stderr)
        return 2
    command, rest = argv[0], argv[1:]
    try:
        if command == "hyperparams":
            print(zoo_file(_argument(rest, "--algo") or "ppo").read_text(), end="")
            return 0
        if command == "train" and _argument(rest, "--conf-file") is None:
            rest += _shipped_conf_file(rest)
        if command == "train":
            rest += _eval_env_kwargs(rest)
    except ValueError as error:
        print(f"python -m irb140_agents.training.zoo {command}: error: {error}", file=sys.stderr)
        return 2
    from ..resources import require_extra

    try:
        require_extra("zoo")
    except RuntimeError as error:
        print(f"python -m irb140_agents.training.zoo {command}: error: {error}", file=sys.stderr)
        return 2
    import irb140_env  # noqa: F401  (registers the ids in this process)

    _forkserver_preload_irb140_env()
    sys.argv = [f"rl_zoo3.{command}", *rest]
    runpy.run_module(f"rl_zoo3.{command}", run_name="__main__", alter_sys=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
