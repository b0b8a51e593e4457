"""Hash single and batched env trajectories, to check that a refactor changes no bit.

    PYTHONPATH=. python tests/trajectory_fingerprint.py OUT.json [--against REF.json] [CASE ...]

(PYTHONPATH: the tree being checked, not whichever checkout is installed.)

Each case (version, constructor kwargs) runs 260 random actions through the single env
(resetting on termination) and through a batch of 3 (alternating autoreset modes) and
hashes every observation, reward, flag and info entry (SHA-256 of the raw bytes). Run
it on the tree before a change, then after with `--against` the first output: it prints
each case's verdict and exits 1 if any hash differs. The hashes are of this machine's
floating point (MuJoCo, BLAS): compare runs on one machine, never stored ones.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time

import numpy as np

from irb140_env.envs import CircleTrackingEnv, CircleTrackingEnvV1, CircleTrackingEnvV2
from irb140_env.envs.vector import (
    CircleTrackingVectorEnv,
    CircleTrackingVectorEnvV1,
    CircleTrackingVectorEnvV2,
)

CASES = [
    (0, {}),
    (0, {"base_controller": "pdplus", "action_mode": "residual", "init": "perturbed",
         "randomization": "wide"}),
    (0, {"action_mode": "gains+residual", "plant": "flexible", "delay_steps": 2}),
    (1, {}),
    (1, {"base_controller": "computed-torque", "action_mode": "gains+residual",
         "randomization": "industrial", "history_steps": 8, "path_error_scale_mm": 5.0}),
    (1, {"base_controller": "spong-adaptive", "action_mode": "residual",
         "randomization": "held-out", "kp": 3000.0, "kd": 30.0}),
    (1, {"base_controller": "pid", "randomization": "paper+wide+industrial",
         "speed_scale": 0.99, "history_steps": 2}),
    (2, {}),
    (2, {"plant": "flexible", "base_controller": "spong-adaptive",
         "action_mode": "gains+residual", "delay_steps": 1}),
    (2, {"plant": "rigid", "base_controller": "orbital-adaptive", "action_mode": "residual"}),
    (2, {"plant": "rigid", "base_controller": "orbital-computed-torque", "init": "perturbed"}),
    (1, {"plant": "flexible", "base_controller": "orbital-spong",
         "controller_options": {"ki": 5.0}}),
    (2, {"plant": "flexible", "base_controller": "deflection", "speed_limits": False}),
]  # fmt: skip
ENVS = {
    0: (CircleTrackingEnv, CircleTrackingVectorEnv),
    1: (CircleTrackingEnvV1, CircleTrackingVectorEnvV1),
    2: (CircleTrackingEnvV2, CircleTrackingVectorEnvV2),
}
STEPS = 260


def digest(h, value) -> None:
    """Feed `value` (nested dicts, lists, arrays, scalars) into the hash `h`."""
    if isinstance(value, dict):
        for key in sorted(value):
            if key in ("plant_params", "sensors"):  # objects: their repr
                h.update(repr(value[key]).encode())
                continue
            h.update(key.encode())
            digest(h, value[key])
    elif isinstance(value, list | tuple):
        for item in value:
            digest(h, item)
    elif isinstance(value, np.ndarray) and value.dtype == object:
        h.update(repr(value.tolist()).encode())
    elif isinstance(value, np.ndarray):
        h.update(str(value.dtype).encode())
        h.update(np.ascontiguousarray(value).tobytes())
    else:
        h.update(repr(type(value)).encode())
        h.update(repr(value).encode())


def fingerprint(k: int) -> tuple[str, str]:
    """(single env hash, batched env hash) of case k."""
    version, kwargs = CASES[k]
    single, batched = ENVS[version]
    rng = np.random.default_rng(k)
    env = single(**kwargs)
    h = hashlib.sha256()
    digest(h, env.reset(seed=7 + k))
    for _ in range(STEPS):
        result = env.step(rng.uniform(-1.2, 1.2, env.action_space.shape).astype(np.float32))
        digest(h, list(result))
        if result[2]:
            digest(h, list(env.reset()))
    vec = batched(num_envs=3, autoreset_mode="same_step" if k % 2 else "next_step", **kwargs)
    g = hashlib.sha256()
    digest(g, vec.reset(seed=7 + k))
    for _ in range(STEPS):
        digest(g, list(vec.step(rng.uniform(-1.2, 1.2, vec.action_space.shape).astype(np.float32))))
    return h.hexdigest(), g.hexdigest()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="JSON file the hashes are written to")
    parser.add_argument("cases", nargs="*", type=int, help="case indices (default: all)")
    parser.add_argument("--against", help="a reference JSON to compare with")
    args = parser.parse_args(argv)
    reference = json.load(open(args.against)) if args.against else {}
    out, differ = {}, False
    for k in args.cases or range(len(CASES)):
        start = time.perf_counter()
        out[f"single{k}"], out[f"vec{k}"] = fingerprint(k)
        verdict = ""
        if reference:
            same = [out[f"{d}{k}"] == reference.get(f"{d}{k}") for d in ("single", "vec")]
            differ |= not all(same)
            verdict = "identical" if all(same) else f"DIFFERENT (single, vec: {same})"
        took = time.perf_counter() - start
        print(k, out[f"single{k}"][:12], out[f"vec{k}"][:12], f"{took:.1f} s", verdict, flush=True)
    with open(args.out, "w") as f:
        json.dump(out, f, indent=1)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
