"""A two-node Ray cluster simulated on this machine runs the smoke sweep through
`irb140 sweep --address`, as a sweep on real machines would run.

The head and the worker node are separate raylets with their own ports and one CPU
each (Ray's `ray.cluster_utils.Cluster`, the processes `ray start --head` and
`ray start --address` would start); the sweep's driver is a separate `irb140 sweep`
process that joins the cluster by its address. With one CPU per node and one per trial,
two trials run at a time, one on each node. The script prints the cluster's nodes, the
trials each node ran and the results table, and exits 1 unless all 4 trials finished and
both nodes ran some. It shuts its cluster down on exit.

    python scripts/sweep_cluster.py [--out DIR] [--config configs/sweep_smoke.yaml]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(ROOT / "configs" / "sweep_smoke.yaml"))
    parser.add_argument("--out", default=None, help="sweep folder (default: a temporary one)")
    args = parser.parse_args()
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    from ray.cluster_utils import Cluster

    out = Path(args.out or tempfile.mkdtemp(prefix="sweep_cluster_")) / "sweep"
    start = time.perf_counter()
    cluster = Cluster(
        initialize_head=True, head_node_args={"num_cpus": 1, "include_dashboard": False}
    )
    try:
        worker = cluster.add_node(num_cpus=1)
        cluster.wait_for_nodes()
        head = cluster.head_node
        nodes = {head.node_id: "head", worker.node_id: "worker"}
        print(f"cluster at {cluster.address}, started in {time.perf_counter() - start:.1f} s")
        for node in (head, worker):
            ports = f"raylet port {node.node_manager_port}, GCS {cluster.address}"
            print(f"  {nodes[node.node_id]:<6} node {node.node_id[:12]}  {ports}")
        command = [
            sys.executable,
            "-m",
            "irb140_launcher",
            "sweep",
            "--config",
            args.config,
            "--address",
            cluster.address,
            "--out",
            str(out),
            "--json",
            str(out.parent / "results.json"),
            "--quiet",
        ]
        print("$", " ".join(command[2:]).replace("irb140_launcher", "irb140"))
        started = time.perf_counter()
        result = subprocess.run(command, capture_output=True, text=True)
        wall = time.perf_counter() - started
        print(result.stdout.split("╯")[-1].strip() if result.stdout else "")
        if result.returncode != 0:
            print(result.stderr[-3000:], file=sys.stderr)
            print(f"irb140 sweep exited {result.returncode}", file=sys.stderr)
            return 1
        report = json.loads((out.parent / "results.json").read_text())
        per_node = Counter(
            nodes.get(t["node_id"], t["node_id"]) for t in report["trial_records"] if t["node_id"]
        )
        print(f"sweep through --address: {wall:.1f} s; trials per node: {dict(per_node)}")
        ok = report["trials"]["terminated"] == 4 and set(per_node) == {"head", "worker"}
        print("OK: 4 trials, both nodes" if ok else "FAILED: not all trials or not both nodes")
        return 0 if ok else 1
    finally:
        cluster.shutdown()


if __name__ == "__main__":
    sys.exit(main())
