"""The envs' laps ship with the package (`irb140_env/planning/laps/`, written by
`scripts/ship_laps.py`): each is, bit for bit, the lap the planner plans from the same
arguments, and a new process builds every env without planning (toppra is never
imported). A change to the planner or to the nominal robot fails here until the script
is rerun."""

import hashlib
import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from irb140_env.planning.topp import SHIPPED_LAPS, _digest, lap_key, topp_profile

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("ship_laps", ROOT / "scripts" / "ship_laps.py")
ship_laps = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(ship_laps)
LAPS = dict(ship_laps.laps())


@pytest.mark.parametrize("name", list(LAPS))
def test_a_shipped_lap_is_the_lap_the_planner_plans(name):
    arguments = LAPS[name]
    planned = topp_profile(**arguments, shipped=False)
    shipped = topp_profile(**arguments)
    with np.load(SHIPPED_LAPS / f"{lap_key(**arguments)}.npz") as lap:
        np.testing.assert_array_equal(lap["speed"], planned.speed_knots)
    np.testing.assert_array_equal(shipped.speed_knots, planned.speed_knots)
    np.testing.assert_array_equal(shipped.grid_theta, planned.grid_theta)
    assert shipped.period_s == planned.period_s and shipped.grid_change == planned.grid_change
    for attribute in ("constraints", "torque_margin", "payload_kg", "speed_margin", "name"):
        assert getattr(shipped, attribute) == getattr(planned, attribute), attribute


def test_a_laps_key_is_the_same_under_numpy_1s_scalar_repr():
    """NumPy 2 prints a scalar as np.float64(0.1), NumPy 1 as 0.1 (`legacy="1.25"` brings
    that back): the key digests a NumPy scalar by value, so a NumPy 1 install finds the
    same shipped laps; a float32 or a Python float of that value stays another input."""

    def digest_of(value):
        digest = hashlib.sha256()
        _digest(value, digest)
        return digest.hexdigest()

    values = (np.float64(0.1), np.float32(0.1), 0.1, {"mass": np.float64(0.1)})
    keys = [digest_of(value) for value in values]
    with np.printoptions(legacy="1.25"):
        assert repr(np.float64(0.1)) == "0.1"
        assert [digest_of(value) for value in values] == keys
    assert len(set(keys)) == 4


def test_only_the_envs_laps_are_shipped():
    expected = {f"{lap_key(**arguments)}.npz" for arguments in LAPS.values()}
    assert {path.name for path in SHIPPED_LAPS.glob("*.npz")} == expected


def test_a_new_process_builds_every_env_without_planning():
    code = (
        "import sys, gymnasium as gym, irb140_env\n"
        "for env_id in irb140_env.ENV_IDS:\n"
        "    gym.make(env_id).reset(seed=0)\n"
        "assert 'toppra' not in sys.modules, 'an env planned its lap'\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-2000:]
