"""Benchmark: `mage dataset build` on a two-node Ray cluster on this machine against the local executor
on the same cores, and the executor's overhead per task.

    python bench/bench_ray_cluster.py                       # 300 appliances, 26 tasks each, 1 CPU a node
    python bench/bench_ray_cluster.py --count 100 --tasks 8

A Ray head and a Ray worker node are started on 127.0.0.1 as separate processes (`ray start`), with
`--cpus` CPUs each; the local run gets `--jobs` = the cluster's CPUs. Both builds write their own
folder; the script checks that every file is byte-identical, then stops the cluster. The per-task
overhead is measured twice: from the two build times ((ray - local) / Ray tasks, where a task is a
chunk of appliances), and directly, as the wall time of many no-op tasks on the same cluster. A small
build through Ray Client (`--ray-address ray://127.0.0.1:PORT`) is checked against a local one too. Prints
one figure per line and a JSON summary; nothing is asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def ray(*args: str, env: dict[str, str]) -> None:
    subprocess.run([shutil.which("ray") or "ray", *args], check=True, env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)


def build(out: Path, count: int, tasks: int, extra: list[str]) -> float:
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "mage_cli", "dataset", "build", "--out", str(out), "--count", str(count),
                    "--tasks", str(tasks), *extra], check=True, stderr=subprocess.DEVNULL)
    return time.perf_counter() - started


def tree(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def noop(x: int) -> int:
    return x


def task_overhead(address: str, n: int) -> float:
    """Seconds per no-op task on the cluster (one item per task), after the connection is open."""
    from mage_cli.executor import make_executor

    with make_executor("ray", address=address) as executor:
        list(executor.map(noop, range(20)))  # warm: workers started
        started = time.perf_counter()
        assert list(executor.map(noop, range(n))) == list(range(n))
        return (time.perf_counter() - started) / n


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--tasks", type=int, default=26)
    parser.add_argument("--cpus", type=int, default=1, help="CPUs of each of the two Ray nodes")
    args = parser.parse_args()
    jobs = 2 * args.cpus
    port, client_port = free_port(), free_port()
    address = f"127.0.0.1:{port}"
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "RAY_ENABLE_UV_RUN_RUNTIME_ENV": "0"}
        temp = Path(tmp)
        figures: dict[str, object] = {"count": args.count, "tasks_per_appliance": args.tasks, "cpus": jobs,
                                      "machine": f"{platform.machine()}, {os.cpu_count()} CPUs",
                                      "python": platform.python_version()}
        local = build(temp / "local", args.count, args.tasks, ["--jobs", str(jobs)])
        print(f"local executor, --jobs {jobs}: {local:.1f} s")
        started = time.perf_counter()
        ray("start", "--head", f"--port={port}", "--node-ip-address=127.0.0.1", f"--num-cpus={args.cpus}",
            "--include-dashboard=false", f"--ray-client-server-port={client_port}", env=env)
        ray("start", f"--address={address}", "--node-ip-address=127.0.0.1", f"--num-cpus={args.cpus}", env=env)
        print(f"two Ray nodes started in {time.perf_counter() - started:.1f} s")
        try:
            remote = build(temp / "ray", args.count, args.tasks,
                           ["--jobs", str(jobs), "--executor", "ray", "--ray-address", address])
            print(f"ray executor, two nodes x {args.cpus} CPU: {remote:.1f} s")
            per_task = task_overhead(address, 400)
            # the same cluster through Ray Client (ray://), as from a laptop outside it: a small build
            small = ["--jobs", str(jobs), "--count", "12", "--tasks", "3"]
            build(temp / "client-local", 12, 3, small[:2])
            build(temp / "client", 12, 3, [*small[:2], "--executor", "ray", "--ray-address",
                                          f"ray://127.0.0.1:{client_port}"])
            client_same = tree(temp / "client-local") == tree(temp / "client")
            print(f"ray:// client build of 12 appliances byte-identical to local: {client_same}")
        finally:
            ray("stop", "--force", env=env)
        same = tree(temp / "local") == tree(temp / "ray")
        chunks = -(-args.count // 4) + -(-args.count // 8)  # library chunks of 4, task chunks of 8 appliances
        figures.update({"local_s": round(local, 1), "ray_s": round(remote, 1), "ratio": round(remote / local, 3),
                        "ray_tasks": chunks, "overhead_per_task_from_builds_s": round((remote - local) / chunks, 3),
                        "noop_task_s": round(per_task, 4), "byte_identical": same,
                        "ray_client_byte_identical": client_same})
        print(f"ray / local: {remote / local:.2f}; byte-identical: {same}")
        print(f"overhead per Ray task: {(remote - local) / chunks:.3f} s from the builds ({chunks} tasks), "
              f"{per_task * 1000:.1f} ms for a no-op task")
        print(json.dumps(figures, indent=1))


if __name__ == "__main__":
    main()
