"""PyBullet client lifecycle: a DIRECT client at the configured rate, gravity, solver."""

from __future__ import annotations

import pybullet as p
import pybullet_data

from gaitlab.config import SimConfig


def connect(cfg: SimConfig) -> int:
    """Open a headless (DIRECT) physics client set up for the Laikago; returns its id."""
    client = p.connect(p.DIRECT)
    if client < 0:
        raise RuntimeError("pybullet could not open a DIRECT physics client")
    p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=client)
    p.setTimeStep(1.0 / cfg.frequency_hz, physicsClientId=client)
    p.setGravity(0.0, 0.0, -cfg.gravity_mps2, physicsClientId=client)
    p.setPhysicsEngineParameter(
        numSolverIterations=cfg.solver_iterations,
        deterministicOverlappingPairs=1,
        physicsClientId=client,
    )
    return client


def disconnect(client: int) -> None:
    """Close a physics client; closing one that is already gone is a no-op."""
    if p.isConnected(physicsClientId=client):
        p.disconnect(physicsClientId=client)


def step(client: int) -> None:
    """Advance the simulation by one fixed time step."""
    p.stepSimulation(physicsClientId=client)
