"""Plan the envs' own laps and ship them with the package (`irb140_env/planning/laps/`).

Every CircleTracking env plans its lap when it is built: toppra's import (~1 s, it
imports matplotlib) and the time-optimal planning (~0.5 s) in every new process, every
vector-env worker and every Ray trial. `planning.topp.topp_profile` takes a lap from
`SHIPPED_LAPS` instead when one was planned from exactly its arguments (`lap_key`), bit
for bit the profile it would plan. This script plans each env's lap afresh and writes
those files; `tests/test_shipped_laps.py` plans them again and fails when the planner or
the robot changes under a shipped lap, until this script is rerun.

Run: python scripts/ship_laps.py   (writes one `<lap_key>.npz` a lap, removes the rest)
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from typing import Any

import numpy as np

from irb140_env.files import write_bytes
from irb140_env.planning import PLAN_V1, PLAN_V2, Circle, JointPath
from irb140_env.planning.topp import DEFAULT_TORQUE_MARGIN, SHIPPED_LAPS, lap_key, topp_profile
from irb140_env.robot import RobotParams


def laps() -> Iterator[tuple[str, dict[str, Any]]]:
    """(which envs plan it, `topp_profile`'s arguments) for every lap the envs plan with
    their default arguments: v0 and v1 through `make_reference("topp")`, v2 (and the
    feasibility checks) through `PlanSpec.profile`."""
    nominal = RobotParams.nominal()
    joint_path = JointPath(Circle(), nominal)
    base = {"joint_path": joint_path, "constraints": "velocity+torque", "payload_kg": 0.0}
    yield (
        "v0, v1: make_reference('topp')",
        {
            **base,
            "params": None,
            "torque_margin": DEFAULT_TORQUE_MARGIN,
            "speed_margin": 0.0,
        },
    )
    for name, spec in (("PLAN_V1", PLAN_V1), ("v2: PLAN_V2", PLAN_V2)):
        yield (
            name,
            {
                **base,
                "params": spec.design_robot(nominal),
                "torque_margin": spec.torque_margin,
                "speed_margin": spec.speed_margin,
            },
        )


def main() -> int:
    SHIPPED_LAPS.mkdir(exist_ok=True)
    written = set()
    for name, arguments in laps():
        profile = topp_profile(**arguments, shipped=False)
        buffer = io.BytesIO()
        np.savez(buffer, speed=profile.speed_knots, grid_change=profile.grid_change)
        path = SHIPPED_LAPS / f"{lap_key(**arguments)}.npz"
        write_bytes(path, buffer.getvalue())
        written.add(path.name)
        print(f"{name}: period {profile.period_s:.6f} s, {len(profile.speed_knots) - 1} segments")
        print(f"  wrote {path.relative_to(SHIPPED_LAPS.parents[2])}")
    for stale in SHIPPED_LAPS.glob("*.npz"):
        if stale.name not in written:
            stale.unlink()
            print(f"removed {stale.name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
