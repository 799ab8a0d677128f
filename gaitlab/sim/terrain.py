"""Ground geometry: the plain floor and the seeded slope path (thesis §3.3.3, DESIGN §4.11).

Two halves:

* a pure description -- :class:`Segment` tuples drawn by :func:`slope_path` (or the empty
  tuple of :func:`plain_floor`) and queried with :func:`kind_at` / :func:`height_at` and their
  vectorised forms; no pybullet involved, so envs, traces and figures can ask "what is under
  x?" for either env;
* a pybullet builder -- :func:`build_plain`, :func:`build_slope` and :func:`remove_bodies`,
  which pass ``physicsClientId`` on every call (several DIRECT clients share one process).

Slope construction (world +x forward, +z up, robot at x = y = 0): every segment is a static
box ``path_width_m`` wide centred on y = 0 whose TOP face is the walking surface. Boxes are
deliberately taller than needed and reach below z = 0 (into the ground plane, hidden), so
their heights can be rounded up to a few buckets and their shapes reused from a per-client
cache. A ramp is a ``thickness_m`` slab rotated by ``-pitch`` about +y (pybullet's positive
rotation about +y tips +x *down*), its top face ending exactly at the ramp's upper corner;
its lower end may run a few centimetres further down-slope, buried inside the preceding flat
box, so its length also falls into a few buckets. A box under the slab fills the space up to
the ramp's lower-end height. The top surface is therefore exactly the described path, with
no steps or gaps at the seams.

Shape reuse matters for memory more than time: in pybullet 3.2.7 a collision or visual
shape is never freed (``removeCollisionShape`` refuses shapes a removed body once used), so
fresh shapes at every reset leak ~5 kB per box; reused shapes leave only pybullet's own
~1 kB per created body. Cached ids are re-validated against each new body (a client may have
been reset or replaced under the same id) and rebuilt if stale.
"""

from __future__ import annotations

import bisect
import math
import os
from dataclasses import dataclass
from typing import Any, Iterable, Sequence

import numpy as np
import pybullet as p
import pybullet_data

FLAT = "flat"
RAMP = "ramp"
KINDS = (FLAT, RAMP)

FLAT_RGBA = (0.80, 0.80, 0.80, 1.0)
"""Light grey: start pad and platforms."""
RAMP_RGBA = (0.33, 0.41, 0.55, 1.0)
"""Blue-grey: ramp slabs and the boxes under them."""
UNIFORM_RGBA = (0.5, 0.5, 0.5, 1.0)
"""``coloring: uniform``: every path piece one grey, as the thesis code's ramp URDFs (utils/urdf)."""
COLORINGS = ("by_kind", "uniform")

_HEIGHT_BUCKET_M = 0.25
"""Box heights are rounded up to multiples of this so their shapes can be reused."""
_SLAB_BUCKET_M = 0.05
"""Ramp slab lengths (along the slope) are rounded up to multiples of this."""
_GROUND_VISUAL_LIFT_M = 5e-4
"""Visual-only lift of boxes whose top lies on the ground plane (avoids z-fighting)."""
_EPS = 1e-9


# ---------------------------------------------------------------------------------------------
# Description


@dataclass(frozen=True)
class Segment:
    """One straight piece of walking surface; lengths are horizontal (along x)."""

    kind: str
    start_x_m: float
    length_m: float
    pitch_deg: float
    start_z_m: float

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"Segment.kind must be one of {KINDS}, got {self.kind!r}")
        if not (math.isfinite(self.length_m) and self.length_m > 0):
            raise ValueError(f"Segment.length_m must be positive and finite, got {self.length_m}")
        if not (math.isfinite(self.start_x_m) and math.isfinite(self.start_z_m)):
            raise ValueError("Segment.start_x_m and start_z_m must be finite")
        if self.kind == FLAT and self.pitch_deg != 0.0:
            raise ValueError(f"a flat Segment must have pitch_deg 0, got {self.pitch_deg}")
        if not -90.0 < self.pitch_deg < 90.0:
            raise ValueError(f"Segment.pitch_deg must lie in (-90, 90), got {self.pitch_deg}")

    @property
    def end_x_m(self) -> float:
        return self.start_x_m + self.length_m

    @property
    def end_z_m(self) -> float:
        return self.start_z_m + self.length_m * math.tan(math.radians(self.pitch_deg))

    def height_at(self, x_m: float) -> float:
        """Surface height at ``x_m`` on this segment's (extended) line."""
        return self.start_z_m + (x_m - self.start_x_m) * math.tan(math.radians(self.pitch_deg))


def ramp_pitch_summary(segments: Sequence[Segment]) -> dict[str, float]:
    """The pitches of a path's ramps [deg]: ``ramp_pitch_deg_min``, ``_mean``, ``_max`` (empty without ramps)."""
    pitches = [abs(seg.pitch_deg) for seg in segments if seg.kind == RAMP]
    if not pitches:
        return {}
    return {"ramp_pitch_deg_min": min(pitches), "ramp_pitch_deg_mean": sum(pitches) / len(pitches),
            "ramp_pitch_deg_max": max(pitches)}


def slope_path(rng: np.random.Generator, cfg: Any) -> tuple[Segment, ...]:
    """Draw a slope path: start pad, then ramp, platform, ramp, ... until ``path_length_m``.

    The pad spans ``[-start_pad_m/2, +start_pad_m/2]`` at height 0; each later segment's
    length is a discrete choice from ``cfg.segment_lengths_m`` and each ramp's pitch is
    uniform in ``cfg.ramp_pitch_deg`` (uphill). Consumes ``rng`` in a fixed order (per
    segment: length, then pitch for ramps), so a given generator state gives one path.
    """
    pad_m = float(cfg.start_pad_m)
    path_length_m = float(cfg.path_length_m)
    lengths = [float(v) for v in cfg.segment_lengths_m]
    pitch_range = [float(v) for v in cfg.ramp_pitch_deg]
    if not pad_m > 0:
        raise ValueError(f"start_pad_m must be positive, got {pad_m}")
    if not path_length_m > pad_m / 2:
        raise ValueError(
            f"path_length_m ({path_length_m}) must exceed start_pad_m/2 ({pad_m / 2}): "
            "the path has to reach past the start pad"
        )
    if not lengths or min(lengths) <= 0 or not all(math.isfinite(v) for v in lengths):
        raise ValueError(f"segment_lengths_m needs positive finite lengths, got {lengths}")
    if len(pitch_range) != 2 or not 0.0 <= pitch_range[0] <= pitch_range[1] < 90.0:
        raise ValueError(f"ramp_pitch_deg must be [low, high] with 0 <= low <= high < 90, got {pitch_range}")

    segments = [Segment(FLAT, -pad_m / 2, pad_m, 0.0, 0.0)]
    kind = RAMP
    while segments[-1].end_x_m < path_length_m:
        last = segments[-1]
        length_m = float(rng.choice(lengths))
        pitch_deg = float(rng.uniform(pitch_range[0], pitch_range[1])) if kind == RAMP else 0.0
        segments.append(Segment(kind, last.end_x_m, length_m, pitch_deg, last.end_z_m))
        kind = FLAT if kind == RAMP else RAMP
    return tuple(segments)


def plain_floor() -> tuple[Segment, ...]:
    """The plain env's description: no segments, i.e. flat ground at z = 0 everywhere."""
    return ()


def _index(segments: Sequence[Segment], x_m: float) -> int:
    """Index of the segment under ``x_m`` (half-open ``[start, end)``), or -1 if none."""
    if not segments:
        return -1
    i = bisect.bisect_right([s.start_x_m for s in segments], x_m) - 1
    if i < 0 or not x_m < segments[i].end_x_m:
        return -1
    return i


def kind_at(segments: Sequence[Segment], x_m: float) -> str:
    """``"flat"`` or ``"ramp"`` under ``x_m``; off either end of the path it is flat."""
    i = _index(segments, float(x_m))
    return FLAT if i < 0 else segments[i].kind


def height_at(segments: Sequence[Segment], x_m: float) -> float:
    """Surface height under ``x_m``: 0 before the path, the end height after it."""
    x_m = float(x_m)
    if not segments or x_m < segments[0].start_x_m:
        return 0.0
    i = _index(segments, x_m)
    if i < 0:  # at or past the end (or in a gap of a non-contiguous hand-built tuple)
        i = bisect.bisect_right([s.start_x_m for s in segments], x_m) - 1
        return segments[i].end_z_m
    return segments[i].height_at(x_m)


def _vector_index(segments: Sequence[Segment], xs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    starts = np.array([s.start_x_m for s in segments])
    ends = np.array([s.end_x_m for s in segments])
    idx = np.searchsorted(starts, xs, side="right") - 1
    clipped = np.clip(idx, 0, len(segments) - 1)
    inside = (idx >= 0) & (xs < ends[clipped])
    return clipped, inside


def kinds_at(segments: Sequence[Segment], xs: Iterable[float] | np.ndarray) -> np.ndarray:
    """Vectorised :func:`kind_at`: an array of ``"flat"``/``"ramp"`` with the shape of ``xs``."""
    xs = np.asarray(xs, dtype=float)
    if not segments:
        return np.full(xs.shape, FLAT, dtype="<U4")
    clipped, inside = _vector_index(segments, xs)
    kinds = np.array([s.kind for s in segments], dtype="<U4")
    return np.where(inside, kinds[clipped], FLAT)


def heights_at(segments: Sequence[Segment], xs: Iterable[float] | np.ndarray) -> np.ndarray:
    """Vectorised :func:`height_at` (float array with the shape of ``xs``)."""
    xs = np.asarray(xs, dtype=float)
    if not segments:
        return np.zeros(xs.shape)
    clipped, inside = _vector_index(segments, xs)
    start_x = np.array([s.start_x_m for s in segments])
    start_z = np.array([s.start_z_m for s in segments])
    slope = np.tan(np.radians([s.pitch_deg for s in segments]))
    end_z = np.array([s.end_z_m for s in segments])
    on = start_z[clipped] + (xs - start_x[clipped]) * slope[clipped]
    before = xs < segments[0].start_x_m
    return np.where(inside, on, np.where(before, 0.0, end_z[clipped]))


# ---------------------------------------------------------------------------------------------
# pybullet builder

_shape_cache: dict[int, dict[tuple, int]] = {}


def clear_shape_cache(client_id: int | None = None) -> None:
    """Forget cached shape ids for one client (or all). Optional: stale ids are detected."""
    if client_id is None:
        _shape_cache.clear()
    else:
        _shape_cache.pop(client_id, None)


def _round_up(value: float, step: float) -> float:
    return round(math.ceil(value / step - 1e-9) * step, 9)


def _box_shapes(client_id: int, half: tuple[float, float, float], rgba: tuple, lift_m: float) -> tuple[int, int]:
    """(collision, visual) ids of a box with these half extents, created once per client."""
    cache = _shape_cache.setdefault(client_id, {})
    half = tuple(round(float(h), 9) for h in half)
    col_key = ("col", half)
    if col_key not in cache:
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client_id)
        if col < 0:
            raise RuntimeError(f"pybullet could not create a box collision shape {half}")
        cache[col_key] = col
    vis_key = ("vis", half, tuple(rgba), lift_m)
    if vis_key not in cache:
        vis = p.createVisualShape(
            p.GEOM_BOX,
            halfExtents=half,
            rgbaColor=list(rgba),
            visualFramePosition=[0.0, 0.0, lift_m],
            physicsClientId=client_id,
        )
        if vis < 0:
            raise RuntimeError(f"pybullet could not create a box visual shape {half}")
        cache[vis_key] = vis
    return cache[col_key], cache[vis_key]


def _body_matches(client_id: int, body: int, half: Sequence[float], rgba: Sequence[float], lift_m: float) -> bool:
    """True if ``body`` really got a box of these extents and colour (cached ids not stale)."""
    full = [2.0 * h for h in half]
    col = p.getCollisionShapeData(body, -1, physicsClientId=client_id)
    if len(col) != 1 or col[0][2] != p.GEOM_BOX or not np.allclose(col[0][3], full, atol=1e-6):
        return False
    vis = p.getVisualShapeData(body, physicsClientId=client_id)
    if len(vis) != 1 or vis[0][2] != p.GEOM_BOX or not np.allclose(vis[0][3], full, atol=1e-6):
        return False
    return np.allclose(vis[0][7], rgba, atol=1e-6) and abs(vis[0][5][2] - lift_m) < 1e-9


def _static_box(
    client_id: int,
    half: tuple[float, float, float],
    centre: Sequence[float],
    orientation: Sequence[float],
    rgba: tuple,
    out: list[int],
    lift_m: float = 0.0,
) -> None:
    """Create one static box body and append its id to ``out``."""
    half = tuple(round(float(h), 9) for h in half)
    col, vis = _box_shapes(client_id, half, rgba, lift_m)
    body = p.createMultiBody(
        baseMass=0.0,
        baseCollisionShapeIndex=col,
        baseVisualShapeIndex=vis,
        basePosition=list(centre),
        baseOrientation=list(orientation),
        physicsClientId=client_id,
    )
    if body < 0:
        raise RuntimeError("pybullet could not create a terrain body")
    if not _body_matches(client_id, body, half, rgba, lift_m):
        p.removeBody(body, physicsClientId=client_id)
        raise _StaleCache
    out.append(body)


class _StaleCache(Exception):
    """Cached shape ids no longer name the shapes they were made for."""


def _set_friction(client_id: int, body: int, cfg: Any) -> None:
    friction = getattr(cfg, "lateral_friction", None)
    if friction is not None:
        p.changeDynamics(body, -1, lateralFriction=float(friction), physicsClientId=client_id)


def _load_ground(client_id: int, cfg: Any) -> int:
    body = p.loadURDF(
        os.path.join(pybullet_data.getDataPath(), "plane.urdf"),
        basePosition=[0.0, 0.0, 0.0],
        useFixedBase=True,
        flags=p.URDF_ENABLE_CACHED_GRAPHICS_SHAPES,  # reuse the plane mesh across rebuilds
        physicsClientId=client_id,
    )
    if body < 0:
        raise RuntimeError("pybullet could not load plane.urdf from pybullet_data")
    _set_friction(client_id, body, cfg)
    return body


def build_plain(client_id: int, cfg: Any) -> list[int]:
    """Load the plain floor (``plane.urdf``, top at z = 0); returns its body ids."""
    return [_load_ground(client_id, cfg)]


def path_colors(coloring: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(flat, ramp) RGBA of the path pieces: ``by_kind`` tells ramps from platforms, ``uniform`` does not."""
    if coloring == "by_kind":
        return FLAT_RGBA, RAMP_RGBA
    if coloring == "uniform":
        return UNIFORM_RGBA, UNIFORM_RGBA
    raise ValueError(f"unknown terrain coloring {coloring!r}; choose one of {COLORINGS}")


def _flat_box(
    client_id: int, seg: Segment, width_m: float, thickness_m: float, rgba: Sequence[float], out: list[int]
) -> None:
    top = seg.start_z_m
    height = _round_up(max(top, 0.0) + thickness_m, _HEIGHT_BUCKET_M)
    lift = _GROUND_VISUAL_LIFT_M if abs(top) < 1e-6 else 0.0
    _static_box(
        client_id,
        (seg.length_m / 2, width_m / 2, height / 2),
        (seg.start_x_m + seg.length_m / 2, 0.0, top - height / 2),
        (0.0, 0.0, 0.0, 1.0),
        rgba,
        out,
        lift,
    )


def _ramp_boxes(
    client_id: int,
    seg: Segment,
    previous: Segment | None,
    width_m: float,
    thickness_m: float,
    rgba: Sequence[float],
    out: list[int],
) -> None:
    theta = math.radians(seg.pitch_deg)
    cos_t, sin_t = math.cos(theta), math.sin(theta)
    exact_len = seg.length_m / cos_t  # along the slope
    slab_len = exact_len
    # The slab may run further down-slope only where that part is buried inside the
    # preceding flat box (uphill ramp directly after a flat segment long enough to hide it).
    if (
        theta >= 0.0
        and previous is not None
        and previous.kind == FLAT
        and abs(previous.end_x_m - seg.start_x_m) < _EPS
        and abs(previous.end_z_m - seg.start_z_m) < _EPS
    ):
        bucketed = _round_up(exact_len, _SLAB_BUCKET_M)
        if (bucketed - exact_len) * cos_t <= previous.length_m:
            slab_len = bucketed
    # Anchor at the upper end so the top face ends exactly at (end_x, end_z).
    top_x = seg.end_x_m - (slab_len / 2) * cos_t
    top_z = seg.end_z_m - (slab_len / 2) * sin_t
    centre = (top_x + (thickness_m / 2) * sin_t, 0.0, top_z - (thickness_m / 2) * cos_t)
    orientation = p.getQuaternionFromEuler([0.0, -theta, 0.0])  # uphill: negative about +y
    _static_box(client_id, (slab_len / 2, width_m / 2, thickness_m / 2), centre, orientation, rgba, out)
    support_top = min(seg.start_z_m, seg.end_z_m)
    if support_top > 1e-6:
        height = _round_up(support_top + thickness_m, _HEIGHT_BUCKET_M)
        _static_box(
            client_id,
            (seg.length_m / 2, width_m / 2, height / 2),
            (seg.start_x_m + seg.length_m / 2, 0.0, support_top - height / 2),
            (0.0, 0.0, 0.0, 1.0),
            rgba,
            out,
        )


def _build_path(client_id: int, segments: Sequence[Segment], cfg: Any, bodies: list[int]) -> None:
    width_m = float(cfg.path_width_m)
    thickness_m = float(cfg.thickness_m)
    flat_rgba, ramp_rgba = path_colors(str(getattr(cfg, "coloring", "by_kind")))
    previous = None
    for seg in segments:
        first_new = len(bodies)
        if seg.kind == FLAT:
            _flat_box(client_id, seg, width_m, thickness_m, flat_rgba, bodies)
        else:
            _ramp_boxes(client_id, seg, previous, width_m, thickness_m, ramp_rgba, bodies)
        for body in bodies[first_new:]:
            _set_friction(client_id, body, cfg)
        previous = seg


def build_slope(client_id: int, segments: Sequence[Segment], cfg: Any) -> list[int]:
    """Build the ground plane (z = 0) and one static box per segment (two per raised ramp).

    Returns all body ids, ground plane first; pass them to :func:`remove_bodies` before the
    next build. ``cfg`` needs ``path_width_m``, ``thickness_m`` and ``lateral_friction`` (``coloring`` optional).
    """
    if not float(cfg.path_width_m) > 0 or not float(cfg.thickness_m) > 0:
        raise ValueError("path_width_m and thickness_m must be positive")
    bodies = [_load_ground(client_id, cfg)]
    try:
        try:
            _build_path(client_id, segments, cfg, bodies)
        except _StaleCache:
            # The client was reset or replaced since the shapes were cached: start afresh once.
            remove_bodies(client_id, bodies[1:])
            del bodies[1:]
            clear_shape_cache(client_id)
            try:
                _build_path(client_id, segments, cfg, bodies)
            except _StaleCache:
                raise RuntimeError("pybullet did not give terrain bodies the shapes just created") from None
    except BaseException:
        remove_bodies(client_id, bodies)
        raise
    return bodies


def remove_bodies(client_id: int, body_ids: Iterable[int]) -> None:
    """Remove the given bodies from the client (newest first)."""
    for body in reversed(list(body_ids)):
        p.removeBody(int(body), physicsClientId=client_id)
