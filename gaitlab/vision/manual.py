"""``task=collect collect.mode=gui``: the thesis's manual image acquisition (§3.3.2, Figure 3.10).

Opens a pybullet GUI (needs a display) over a slope path drawn by the slope env's generator,
with sliders for the virtual base pose (x, y, height above the surface, roll, pitch, yaw); a
red box marks the camera and the camera's view is rendered each frame. Keys: ``s`` saves the
current view (PNG + a row appended to ``index.csv``, same format as the automatic mode),
``n`` draws a new path, ``q`` quits. Not covered by the tests (no display in CI).
"""

from __future__ import annotations

import csv
import math
import time

import numpy as np
import pybullet as p
import pybullet_data

from gaitlab.config import Config
from gaitlab.sim import camera, terrain
from gaitlab.vision import dataset


def run_gui(cfg: Config) -> dict[str, object]:
    """Interactive collection; returns how many images were saved where."""
    out = dataset.resolve(cfg.collect.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    index = out / dataset.INDEX_NAME
    rows = dataset.read_index(out) if index.exists() else []
    saved = 0
    client = p.connect(p.GUI)
    if client < 0:
        raise RuntimeError("pybullet could not open a GUI (collect.mode=gui needs a display)")
    try:
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=client)
        sliders = {
            "x_m": p.addUserDebugParameter("x [m]", -1.0, float(cfg.env.terrain.path_length_m), 0.0, physicsClientId=client),
            "y_m": p.addUserDebugParameter("y [m]", -1.0, 1.0, 0.0, physicsClientId=client),
            "height_m": p.addUserDebugParameter("height [m]", 0.2, 0.8, 0.45, physicsClientId=client),
            "roll_deg": p.addUserDebugParameter("roll [deg]", -30, 30, 0, physicsClientId=client),
            "pitch_deg": p.addUserDebugParameter("pitch [deg]", -30, 30, 0, physicsClientId=client),
            "yaw_deg": p.addUserDebugParameter("yaw [deg]", -90, 90, 0, physicsClientId=client),
        }
        marker_shape = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.03] * 3, rgbaColor=[1, 0, 0, 1], physicsClientId=client)
        marker = p.createMultiBody(baseMass=0, baseVisualShapeIndex=marker_shape, physicsClientId=client)
        path = 0
        path_seed = dataset.path_seed_for(cfg.seed, path)
        segments = terrain.slope_path(np.random.default_rng(path_seed), cfg.env.terrain)
        bodies = terrain.build_slope(client, segments, cfg.env.terrain)
        while p.isConnected(client):
            v = {k: p.readUserDebugParameter(s, physicsClientId=client) for k, s in sliders.items()}
            base = (v["x_m"], v["y_m"], terrain.height_at(segments, v["x_m"]) + v["height_m"])
            rpy = tuple(math.radians(v[k]) for k in ("roll_deg", "pitch_deg", "yaw_deg"))
            pose = camera.mount_pose(base, rpy, cfg.env.camera)
            p.resetBasePositionAndOrientation(marker, pose.eye_m, p.getQuaternionFromEuler(rpy), physicsClientId=client)
            image = camera.render(client, pose, cfg.env.camera)
            keys = p.getKeyboardEvents(physicsClientId=client)
            pressed = {chr(k) for k, state in keys.items() if state & p.KEY_WAS_TRIGGERED and k < 256}
            if "s" in pressed:
                name = f"{len(rows):05d}.png"
                dataset.save_png(image, out / name)
                base_pose = dataset.BasePose(base, rpy)
                rows.append(dataset.index_row(name, cfg.seed, path, path_seed, base_pose, pose, segments,
                                              cfg.collect.lookahead_m))
                with index.open("w", newline="") as handle:
                    writer = csv.DictWriter(handle, fieldnames=dataset.INDEX_COLUMNS)
                    writer.writeheader()
                    writer.writerows(rows)
                saved += 1
                print(f"saved {out / name}")
            if "n" in pressed:
                path += 1
                path_seed = dataset.path_seed_for(cfg.seed, path)
                terrain.remove_bodies(client, bodies)
                segments = terrain.slope_path(np.random.default_rng(path_seed), cfg.env.terrain)
                bodies = terrain.build_slope(client, segments, cfg.env.terrain)
            if "q" in pressed:
                break
            time.sleep(1 / 30)
    finally:
        if p.isConnected(client):
            p.disconnect(client)
    dataset.write_recorded_setup(out, cfg)
    return {"out_dir": str(out), "saved": saved, "images": len(rows)}
