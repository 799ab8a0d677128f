"""Why the training workers poll before blocking: the cost of waking an idle vCPU.

Two worker processes each burn ``--work-ms`` of CPU per step (standing in for a block of
envs); the parent burns ``--parent-ms`` between steps (standing in for policy inference and
PPO bookkeeping). With ``spin 0`` the workers block on their pipe at once, as SB3's
SubprocVecEnv does; with ``spin 5`` they poll it for up to 5 ms, yielding the CPU, as
``WorkerPoolVecEnv`` does by default (``train.worker_spin_ms``). The overhead column is the
step time beyond the work itself. All cases run in one invocation, so compare them as ratios:

    python benchmarks/ipc_wakeup.py
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import time

import numpy as np


def _burn(seconds: float) -> None:
    deadline = time.perf_counter() + seconds
    while time.perf_counter() < deadline:
        pass


def _worker(conn, work_s: float, spin_s: float) -> None:
    while True:
        deadline = time.perf_counter() + spin_s
        while spin_s and not conn.poll() and time.perf_counter() < deadline:
            os.sched_yield()
        message = conn.recv()
        if message is None:
            return
        _burn(work_s)
        conn.send(np.zeros((8, 20), dtype=np.float32))  # a block of observations


def step_time(work_ms: float, parent_ms: float, spin_ms: float, steps: int) -> float:
    """Mean wall time (ms) of one parent step over two workers."""
    context = mp.get_context("fork")
    pipes, processes = [], []
    for _ in range(2):
        parent, child = context.Pipe()
        process = context.Process(target=_worker, args=(child, work_ms / 1e3, spin_ms / 1e3), daemon=True)
        process.start()
        pipes.append(parent)
        processes.append(process)
    actions = np.zeros((8, 15), dtype=np.float32)
    try:
        start = time.perf_counter()
        for _ in range(steps):
            for pipe in pipes:
                pipe.send(actions)
            for pipe in pipes:
                pipe.recv()
            _burn(parent_ms / 1e3)
        return (time.perf_counter() - start) / steps * 1e3
    finally:
        for pipe in pipes:
            pipe.send(None)
        for process in processes:
            process.join()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--work-ms", type=float, default=3.3, help="worker CPU per step (8 plain envs: ~3.3 ms)")
    parser.add_argument("--parent-ms", type=float, default=1.0, help="parent CPU per step (PPO: ~1 ms)")
    parser.add_argument("--steps", type=int, default=1000)
    args = parser.parse_args()
    print(f"{'parent ms':>9} {'spin ms':>7} {'step ms':>8} {'overhead ms':>11}")
    for parent_ms in (0.0, args.parent_ms):
        for spin_ms in (0.0, 5.0):
            mean = step_time(args.work_ms, parent_ms, spin_ms, args.steps)
            print(f"{parent_ms:9.1f} {spin_ms:7.1f} {mean:8.3f} {mean - args.work_ms - parent_ms:11.3f}")


if __name__ == "__main__":
    main()
