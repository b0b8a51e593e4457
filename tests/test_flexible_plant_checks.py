"""scripts/flexible_plant_checks.py end to end on its smallest setting (1.5 laps, gain_limits'
coarsest grid): the JSON it writes has every check, the settings, the wall time and the
provenance, and every figure is a finite number (slow: ~25 s on 2 busy cores)."""

import importlib.util
import json
import math
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _script(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def _finite(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


@pytest.mark.slow
def test_the_checks_write_every_figure_to_their_json(tmp_path, capsys):
    script = _script("flexible_plant_checks")
    out = tmp_path / "flexible_plant.json"
    argv = ["--laps", "1.5", "--gain-laps", "1.5", "--points-per-octave", "1", "--json", str(out)]
    assert script.main(argv) == 0
    data = json.loads(out.read_text())
    assert set(data) == {"command", "settings", "checks", "wall_time_s", "provenance"}
    assert data["command"] == "python scripts/flexible_plant_checks.py " + " ".join(argv)
    assert {"laps", "kp", "kd", "plant", "delay_steps", "encoder_bits", "robots"} <= set(
        data["settings"]
    )
    assert data["settings"]["laps"] == 1.5
    assert _finite(data["wall_time_s"]) and "commit" in data["provenance"]
    checks = data["checks"]
    assert set(checks) == {
        "stiff_gears",
        "link3_scenarios",
        "high_gain_probe",
        "paper_gains_nominal",
        "gain_limits",
    }
    stiff = checks["stiff_gears"]
    for key in (
        "path_error_max_diff_mm",
        "path_error_max_diff_no_clamp_mm",
        "path_error_max_diff_damping_unchanged_mm",
    ):
        assert _finite(stiff[key]) and stiff[key] >= 0
    assert stiff["path_error_max_diff_mm"] < 0.01  # the stiff plant is the rigid one
    cases = checks["link3_scenarios"]
    assert [(c["controller"], c["delay_steps"], c["encoder_bits"]) for c in cases] == [
        tuple(case) for case in script.CASES
    ]
    for case in cases:
        assert len(case["runs"]) == len(script.LINK3)
        for key in (
            "drive_speed_ratio_max",
            "link_speed_ratio_max",
            "speed_clamped_fraction_min",
            "speed_clamped_fraction_max",
            "torque_saturated_fraction_min",
            "torque_saturated_fraction_max",
        ):
            assert _finite(case[key]), (case["controller"], case["delay_steps"], key)
        assert case["drive_speed_ratio_max"] < 1.01  # the drives' clamp holds the limit
    probe = checks["high_gain_probe"]
    assert set(probe["runs"]) == set(script.PROBE_LOOPS)
    for run in probe["runs"].values():
        assert _finite(run["path_error_rms_mm"]) and _finite(run["torque_saturated_fraction"])
    assert _finite(probe["rms_ratio_flexible_delay_1_to_rigid"])
    nominal = checks["paper_gains_nominal"]
    for plant in ("flexible", "rigid"):
        assert _finite(nominal[plant]["path_error_rms_mm"])
        assert _finite(nominal[plant]["path_error_max_mm"])
    assert _finite(nominal["feedforward_flexible_path_error_max_mm"])
    limits = checks["gain_limits"]
    assert limits["runs"] == 3 * 3 * len(limits["settings"]["multipliers"])
    assert set(limits["summary"]) == {
        f"{r}/{j}" for r in limits["settings"]["robots"] for j in (1, 2, 3)
    }
    assert set(limits["per_joint"]) == {"1", "2", "3"}
    printed = capsys.readouterr().out
    assert printed.startswith("| check | result |") and f"wrote {out}" in printed
