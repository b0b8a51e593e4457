"""Ray for a sweep (`irb140_agents.sweeps.sweep`): `connect` starts an embedded Ray with this
machine's CPUs or joins a cluster, a start that fails stopping what it started (this
process's new Ray processes, by their ids), and `_check_resources` refuses a trial larger
than every node. Ray is imported only when these run."""

from __future__ import annotations

import contextlib
import logging
import os
import socket
from pathlib import Path
from typing import Any

from .config import SweepSpec

__all__ = ["connect"]


def _check_address(address: str) -> None:
    """Fail in one line, before Ray retries for a minute, when nothing listens there."""
    if address == "auto":
        return
    target = address.removeprefix("ray://")
    host, sep, port = target.rpartition(":")
    if not sep or not host or not (port.isascii() and port.isdigit()) or not 0 < int(port) <= 65535:
        raise ValueError(
            f"bad --address {address!r}: expected HOST:PORT (port 1..65535), "
            "ray://HOST:PORT or auto"
        )
    try:
        socket.create_connection((host, int(port)), timeout=5).close()
    except (OSError, UnicodeError) as error:
        reason = getattr(error, "strerror", None) or str(error) or type(error).__name__
        raise ValueError(
            f"cannot reach a Ray cluster at {address} ({reason}); start one "
            "with `ray start --head` there, or leave --address out to run locally"
        ) from None


def connect(address: str | None = None) -> bool:
    """Start an embedded Ray with this machine's CPUs (address None), or join the cluster
    at `address`; quiet, no dashboard, no usage stats. Returns whether this call started
    the connection (and so should `ray.shutdown()` it).

    The embedded Ray is always a new instance (`ray.init(address="local")`): a bare
    `ray.init()` would join the cluster that `ray start` last made on this machine, or
    the one `RAY_ADDRESS` names, and then die with it. To use such a cluster, pass its
    address (`auto` included).

    A start that fails (Ray's own "node timed out during startup" on an overloaded
    machine included) leaves no Ray process behind: what it started is stopped.

    Raises:
        ValueError: an unreachable or malformed address, or a Ray that did not start.
    """
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    if ray.is_initialized():
        return False
    if address is not None:
        _check_address(address)
    kwargs: dict[str, Any] = {
        "logging_level": logging.ERROR,
        "log_to_driver": False,
        "configure_logging": True,
    }
    before = _child_pids()
    try:
        if address is None:
            ray.init(address="local", include_dashboard=False, **kwargs)
        else:
            ray.init(address=address, **kwargs)
    except Exception as error:  # Ray raises a bare Exception on a startup timeout
        _stop_started_ray(before)
        text = str(error).strip()
        first = text.splitlines()[0] if text else type(error).__name__
        where = f"the Ray cluster at {address}" if address else "an embedded Ray"
        hint = (
            "retry when the machine is less busy, or start Ray yourself "
            "(`ray start --head`) and pass --address auto"
            if address is None
            else "check the cluster (`ray status` there), or leave --address out"
        )
        raise ValueError(f"cannot start {where}: {first} ({hint})") from None
    except BaseException:  # Ctrl-C during the start
        _stop_started_ray(before)
        raise
    return True


def _child_pids() -> set[int]:
    """The ids of this process's descendants (Ray's GCS, raylet and agents once started),
    from /proc; empty where there is none (not Linux)."""
    parents: dict[int, int] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        with contextlib.suppress(OSError, ValueError, IndexError):
            # pid (comm) state ppid ...: comm may hold spaces, so split after its ')'
            parents[int(stat.parent.name)] = int(stat.read_text().rpartition(")")[2].split()[1])
    found, frontier = set(), {os.getpid()}
    while frontier:
        frontier = {pid for pid, ppid in parents.items() if ppid in frontier} - found
        found |= frontier
    return found


def _is_ray_process(pid: int) -> bool:
    """Whether the command line of `pid` is one of Ray's (its binaries, `ray::` workers
    and agents, its Python helpers: all under the ray package or named ray)."""
    try:
        return b"ray" in Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False


def _stop_started_ray(before: set[int]) -> None:
    """After a failed `ray.init`: shut down whatever it connected, and end the processes
    it started (this process's descendants that were not there before and are Ray's), by
    their ids: SIGTERM, then SIGKILL for those alive 5 s later."""
    import signal
    import time

    import ray

    with contextlib.suppress(Exception):
        ray.shutdown()
    started = {pid for pid in _child_pids() - before if _is_ray_process(pid)}
    for sig, wait_s in ((signal.SIGTERM, 5.0), (signal.SIGKILL, 2.0)):
        for pid in started:
            with contextlib.suppress(OSError):
                os.kill(pid, sig)
        deadline = time.monotonic() + wait_s
        while started and time.monotonic() < deadline:
            time.sleep(0.1)
            for pid in started:  # reap our own children (no zombies left)
                with contextlib.suppress(OSError):
                    os.waitpid(pid, os.WNOHANG)
            started &= _child_pids()


def _check_resources(spec: SweepSpec) -> None:
    """A trial larger than every node would wait forever: say so instead."""
    import ray

    nodes = [node for node in ray.nodes() if node.get("Alive")]
    for key, name in (("cpu", "CPU"), ("gpu", "GPU")):
        need = spec.resources.get(key, 0.0)
        most = max((float(node["Resources"].get(name, 0.0)) for node in nodes), default=0.0)
        if need > most:
            raise ValueError(
                f"a trial needs {need:g} {name}s (resources.{key}) but the largest Ray node has "
                f"{most:g}; lower resources.{key} in the sweep YAML or add a bigger node"
            )
