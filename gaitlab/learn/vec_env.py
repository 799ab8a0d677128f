"""Vectorised envs for training: several envs per worker process (DESIGN §5).

SB3's SubprocVecEnv runs one env per process and pays an IPC round trip per env and
step; :class:`WorkerPoolVecEnv` runs a block of envs in each of ``n_workers`` processes,
so one round trip serves the whole block and physics uses every core.
"""

from __future__ import annotations

import os
import signal
import time
import traceback
from typing import Any, Callable, Optional, Sequence

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv
from stable_baselines3.common.vec_env.base_vec_env import CloudpickleWrapper, VecEnvIndices

from gaitlab.workers import WorkerError, worker_context

EnvFactory = Callable[[], gym.Env]
WORKER_FIX = "train.vec_env=dummy runs the envs in the training process"


def _step_block(envs: list[gym.Env], actions: np.ndarray, info_keys: Optional[tuple[str, ...]]) -> tuple:
    observations, rewards, dones, infos, reset_infos = [], [], [], [], []
    for env, action in zip(envs, actions):
        obs, reward, terminated, truncated, info = env.step(action)
        if info_keys is not None:  # ship only what the parent reads: pickling infos dominates IPC
            info = {key: info[key] for key in info_keys if key in info}
        done = terminated or truncated
        info["TimeLimit.truncated"] = truncated and not terminated
        reset_info: dict[str, Any] = {}
        if done:
            info["terminal_observation"] = obs
            obs, reset_info = env.reset()
        observations.append(obs)
        rewards.append(reward)
        dones.append(done)
        infos.append(info)
        reset_infos.append(reset_info)
    return np.stack(observations), np.array(rewards, dtype=np.float32), np.array(dones), infos, reset_infos


def _wait_for_command(remote: Any, spin_s: float) -> None:
    """Poll ``remote`` for up to ``spin_s``, yielding the CPU between polls, before a blocking read.

    On a VM a vCPU that goes idle is descheduled by the host and wakes up late: blocking at
    once cost 1-2 ms per step here whenever the parent computed for about 1 ms between
    steps (``benchmarks/ipc_wakeup.py``). Spinning keeps the vCPU awake through the
    parent's policy inference; ``sched_yield`` hands the core to any other runnable process.
    """
    deadline = time.perf_counter() + spin_s
    while not remote.poll() and time.perf_counter() < deadline:
        os.sched_yield()


def _answer(envs: list[gym.Env], cmd: str, data: Any, info_keys: Optional[tuple[str, ...]]) -> Any:
    """The reply to one parent command."""
    if cmd == "step":
        return _step_block(envs, data, info_keys)
    if cmd == "reset":
        seeds, options = data
        results = [env.reset(seed=seed, **({"options": opt} if opt else {})) for env, seed, opt in zip(envs, seeds, options)]
        return np.stack([r[0] for r in results]), [r[1] for r in results]
    if cmd == "get_spaces":
        return envs[0].observation_space, envs[0].action_space
    if cmd == "get_attr":
        name, indices = data
        return [envs[i].get_wrapper_attr(name) for i in indices]
    if cmd == "set_attr":
        name, value, indices = data
        for i in indices:
            setattr(envs[i], name, value)
        return None
    if cmd == "env_method":
        name, args, kwargs, indices = data
        return [envs[i].get_wrapper_attr(name)(*args, **kwargs) for i in indices]
    if cmd == "is_wrapped":
        wrapper, indices = data
        from stable_baselines3.common.env_util import is_wrapped

        return [is_wrapped(envs[i], wrapper) for i in indices]
    raise NotImplementedError(f"unknown worker command {cmd!r}")


def _worker(
    remote: Any,
    parent_remote: Any,
    factories: CloudpickleWrapper,
    info_keys: Optional[tuple[str, ...]],
    spin_s: float = 0.0,
) -> None:
    """Worker loop: owns a block of envs and answers the parent's commands with ``("ok", reply)``,
    or ``("error", traceback)`` once (then exits) when building its envs or a command raised."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides how to stop
    parent_remote.close()
    envs: list[gym.Env] = []
    try:
        import torch

        torch.set_num_threads(1)
        envs = [factory() for factory in factories.var]
        while True:
            if spin_s > 0:
                _wait_for_command(remote, spin_s)
            try:
                cmd, data = remote.recv()
            except EOFError:
                break
            if cmd == "close":
                break
            remote.send(("ok", _answer(envs, cmd, data, info_keys)))
    except Exception:  # noqa: BLE001 - the parent raises it with this text
        try:
            remote.send(("error", traceback.format_exc()))
        except (BrokenPipeError, EOFError, OSError):
            pass
    finally:
        for env in envs:
            env.close()
        remote.close()


class WorkerPoolVecEnv(VecEnv):
    """``len(factories)`` envs split into contiguous blocks over ``n_workers`` processes.

    ``info_keys`` (None: all) limits the step infos sent back to those keys, plus SB3's
    ``terminal_observation`` and ``TimeLimit.truncated``. Workers poll for a command for
    ``spin_ms`` before blocking (see :func:`_wait_for_command`; 0 blocks at once).
    """

    def __init__(
        self,
        factories: Sequence[EnvFactory],
        n_workers: int,
        start_method: str = "fork",
        info_keys: Optional[Sequence[str]] = None,
        spin_ms: float = 0.0,
    ) -> None:
        if spin_ms < 0:
            raise ValueError(f"spin_ms must be >= 0, got {spin_ms}")
        if not 0 < n_workers <= len(factories):
            raise ValueError(f"n_workers must be in [1, {len(factories)}], got {n_workers}")
        bounds = np.linspace(0, len(factories), n_workers + 1).round().astype(int)
        self._blocks = [(int(lo), int(hi)) for lo, hi in zip(bounds[:-1], bounds[1:])]
        context = worker_context(start_method)
        keys = tuple(info_keys) if info_keys is not None else None
        self._remotes, self._processes = [], []
        for lo, hi in self._blocks:
            remote, work_remote = context.Pipe()
            process = context.Process(
                target=_worker,
                args=(work_remote, remote, CloudpickleWrapper(list(factories[lo:hi])), keys, spin_ms / 1000),
                daemon=True,
            )
            process.start()
            work_remote.close()
            self._remotes.append(remote)
            self._processes.append(process)
        self.closed = False
        try:
            self._send(0, ("get_spaces", None))
            observation_space, action_space = self._receive(0)
        except WorkerError:
            self.close()
            raise
        super().__init__(len(factories), observation_space, action_space)

    def _send(self, worker: int, message: tuple) -> None:
        try:
            self._remotes[worker].send(message)
        except (BrokenPipeError, ConnectionResetError, EOFError):
            self._receive(worker)  # the worker's last word, or its exit code
            raise self._died(worker) from None

    def _receive(self, worker: int) -> Any:
        """Worker ``worker``'s reply; a worker that raised or died fails training with its reason."""
        try:
            status, payload = self._remotes[worker].recv()
        except (EOFError, ConnectionResetError, BrokenPipeError, OSError):
            raise self._died(worker) from None
        if status == "error":
            raise WorkerError(f"training env worker {worker} failed; {WORKER_FIX}\n{payload}")
        return payload

    def _died(self, worker: int) -> WorkerError:
        process = self._processes[worker]
        process.join(timeout=1.0)
        return WorkerError(f"training env worker {worker} died (exit code {process.exitcode}); {WORKER_FIX}")

    def step_async(self, actions: np.ndarray) -> None:
        for worker, (lo, hi) in enumerate(self._blocks):
            self._send(worker, ("step", actions[lo:hi]))

    def step_wait(self):
        results = [self._receive(worker) for worker in range(len(self._remotes))]
        obs = np.concatenate([r[0] for r in results])
        rewards = np.concatenate([r[1] for r in results])
        dones = np.concatenate([r[2] for r in results])
        infos = [info for r in results for info in r[3]]
        self.reset_infos = [info for r in results for info in r[4]]
        return obs, rewards, dones, infos

    def reset(self):
        for worker, (lo, hi) in enumerate(self._blocks):
            self._send(worker, ("reset", (self._seeds[lo:hi], self._options[lo:hi])))
        results = [self._receive(worker) for worker in range(len(self._remotes))]
        self.reset_infos = [info for r in results for info in r[1]]
        self._reset_seeds()
        self._reset_options()
        return np.concatenate([r[0] for r in results])

    def close(self) -> None:
        if self.closed:
            return
        for remote in self._remotes:
            try:
                remote.send(("close", None))
            except (BrokenPipeError, EOFError):
                pass
        for process in self._processes:
            process.join(timeout=10)
            if process.is_alive():
                process.terminate()
        self.closed = True

    def _by_worker(self, indices: VecEnvIndices) -> list[tuple[int, list[int]]]:
        """(worker, local indices) pairs for global env indices, in order."""
        grouped: dict[int, list[int]] = {}
        for i in self._get_indices(indices):
            worker = next(w for w, (lo, hi) in enumerate(self._blocks) if lo <= i < hi)
            grouped.setdefault(worker, []).append(i - self._blocks[worker][0])
        return sorted(grouped.items())

    def _ask(self, cmd: str, make_data: Callable[[list[int]], Any], indices: VecEnvIndices) -> list[Any]:
        groups = self._by_worker(indices)
        for worker, local in groups:
            self._send(worker, (cmd, make_data(local)))
        answers: list[Any] = []
        for worker, _ in groups:
            answer = self._receive(worker)
            if answer is not None:
                answers.extend(answer)
        return answers

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        return self._ask("get_attr", lambda local: (attr_name, local), indices)

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        self._ask("set_attr", lambda local: (attr_name, value, local), indices)

    def env_method(self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs) -> list[Any]:
        return self._ask("env_method", lambda local: (method_name, method_args, method_kwargs, local), indices)

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        return self._ask("is_wrapped", lambda local: (wrapper_class, local), indices)


def make_vec_env(
    factories: Sequence[EnvFactory],
    kind: str,
    n_workers: int,
    start_method: Optional[str] = None,
    info_keys: Optional[Sequence[str]] = None,
    spin_ms: float = 0.0,
) -> VecEnv:
    """A DummyVecEnv (``dummy``) or a :class:`WorkerPoolVecEnv` (``subproc``, sending ``info_keys``)."""
    if kind == "dummy":
        return DummyVecEnv(list(factories))
    if kind == "subproc":
        return WorkerPoolVecEnv(
            factories,
            n_workers=min(n_workers, len(factories)),
            start_method=start_method or "fork",
            info_keys=info_keys,
            spin_ms=spin_ms,
        )
    raise ValueError(f"train.vec_env: unknown {kind!r}; choose dummy or subproc")
