"""Test helpers for the stateful controllers: one BatchedLoop of N robots stepped beside N
single ClosedLoops of the same controller (batched-equals-single tests), and one
3-lap run of a controller on a plant (`lap_run`)."""

from __future__ import annotations

import numpy as np

from irb140_env.experiments import make_scenario, simulate
from irb140_env.sim import ClosedLoop, LoopConfig, make_loop_controller
from irb140_env.sim.batch import BatchedLoop


def batched_and_single_loops(controller_name, reference, plants, steps=60):
    """`steps` control periods of each plant (a list of RobotParams) in one BatchedLoop
    and in its own ClosedLoop, from the nominal scenario's start at the paper's gains.
    Returns (batch, singles, start) after the steps."""
    config = LoopConfig()
    path = reference.joint_path.path
    batch = BatchedLoop(
        make_loop_controller(controller_name, reference, config), path, len(plants), config
    )
    start = make_scenario("nominal", reference)
    singles = []
    for i, plant in enumerate(plants):
        batch.set_plant(i, plant, config.measurement, 0)
        batch.reset(i, start.q0, start.qd0, 0.0, start.qdd0)
        loop = ClosedLoop(
            make_loop_controller(controller_name, reference, config), path, plant, config
        )
        loop.reset(start.q0, start.qd0, 0.0, start.qdd0)
        singles.append(loop)
    kp, kd = np.full((len(plants), 3), 250.0), np.full((len(plants), 3), 50.0)
    for _ in range(steps):
        batch.step(kp, kd)
        for loop in singles:
            loop.step(250.0, 50.0)
    return batch, singles, start


def lap_run(reference, name, plant, options=None):
    """3 laps of controller `name` (with `options`) on `plant` from the nominal scenario's
    start at the paper's gains; the SimulationResult (asserted not stopped)."""
    config = LoopConfig()
    start = make_scenario("nominal", reference)
    controller = make_loop_controller(name, reference, config, options=options)
    loop = ClosedLoop(controller, reference.joint_path.path, plant, config)
    result = simulate(loop, reference, start.q0, start.qd0, 3, 250.0, 50.0, qdd0=start.qdd0)
    assert result.stopped_reason is None
    return result
