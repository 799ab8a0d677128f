"""Slope-path description (pure) and its pybullet builder (DESIGN §4.11, thesis §3.3.3)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pybullet as p
import pytest

from gaitlab.config import TerrainConfig
from gaitlab.sim import terrain
from gaitlab.sim.terrain import Segment

SEEDS = range(200)
RAY_TOP_M, RAY_BOTTOM_M = 5.0, -1.0
# Bullet's ray test against a convex shape (GJK convex cast) stops once the ray point is
# within 1 mm of the shape, so a hit on a *rotated* box can lie up to 1 mm from its face
# (measured perpendicular to it; 1 mm / cos(pitch) vertically). Almost every hit is exact to
# ~1e-15, axis-aligned boxes always are. Errors are therefore checked perpendicular to the
# surface: within 1 mm of the described surface.
RAY_TOL_M = 1e-3
EXACT_M = 1e-6


def _cfg(**overrides) -> TerrainConfig:
    values = dict(lateral_friction=0.5)
    values.update(overrides)
    return TerrainConfig(**values)


def _paths(cfg=None):
    cfg = cfg or _cfg()
    return [terrain.slope_path(np.random.default_rng(seed), cfg) for seed in SEEDS]


@pytest.fixture
def client():
    cid = p.connect(p.DIRECT)
    yield cid
    p.disconnect(physicsClientId=cid)


def _ray_hits(cid, xs, y_m):
    rays = p.rayTestBatch(
        [[float(x), y_m, RAY_TOP_M] for x in xs],
        [[float(x), y_m, RAY_BOTTOM_M] for x in xs],
        physicsClientId=cid,
    )
    return np.array([r[0] for r in rays]), np.array([r[3][2] for r in rays])


def _surface_distance(path, xs, z):
    """Distance (perpendicular to the surface) between ray hits and the described surface."""
    starts = np.array([seg.start_x_m for seg in path])
    idx = np.clip(np.searchsorted(starts, xs, side="right") - 1, 0, len(path) - 1)
    cos_pitch = np.cos(np.radians([path[i].pitch_deg for i in idx]))
    return np.abs(z - terrain.heights_at(path, xs)) * cos_pitch


def _hand_built():
    """Pad [-1, 1], ramp 1 -> 3 at 10 degrees, platform 3 -> 6."""
    rise = 2.0 * math.tan(math.radians(10.0))
    return (
        Segment("flat", -1.0, 2.0, 0.0, 0.0),
        Segment("ramp", 1.0, 2.0, 10.0, 0.0),
        Segment("flat", 3.0, 3.0, 0.0, rise),
    ), rise


# ------------------------------------------------------------------ description: slope_path


def test_path_starts_with_flat_pad_centred_on_robot():
    cfg = _cfg()
    for path in _paths(cfg):
        pad = path[0]
        assert pad.kind == "flat"
        assert pad.start_x_m == pytest.approx(-cfg.start_pad_m / 2)
        assert pad.end_x_m == pytest.approx(cfg.start_pad_m / 2)
        assert pad.start_z_m == 0.0 and pad.pitch_deg == 0.0
        assert terrain.kind_at(path, 0.0) == "flat" and terrain.height_at(path, 0.0) == 0.0


def test_kinds_alternate_ramp_first_after_pad():
    for path in _paths():
        kinds = [s.kind for s in path]
        expected = ["flat"] + ["ramp" if i % 2 == 0 else "flat" for i in range(len(path) - 1)]
        assert kinds == expected
        assert len(path) >= 2


def test_segment_lengths_and_pitches_within_config():
    for path in _paths():
        for seg in path[1:]:
            assert seg.length_m in {2.0, 3.0, 4.0}
            if seg.kind == "ramp":
                assert 5.0 <= seg.pitch_deg <= 10.0
            else:
                assert seg.pitch_deg == 0.0


def test_segments_contiguous_in_x_and_z_and_never_descend():
    for path in _paths():
        for prev, nxt in zip(path, path[1:]):
            assert abs(nxt.start_x_m - prev.end_x_m) < 1e-9
            assert abs(nxt.start_z_m - prev.end_z_m) < 1e-9
            assert nxt.start_z_m >= prev.start_z_m
        assert all(seg.end_z_m >= seg.start_z_m for seg in path)


def test_path_reaches_configured_length_and_stops_there():
    cfg = _cfg()
    for path in _paths(cfg):
        assert path[-1].end_x_m >= cfg.path_length_m
        assert path[-2].end_x_m < cfg.path_length_m  # no segment beyond the one that gets there


def test_same_seed_same_path_different_seeds_differ():
    cfg = _cfg()
    first = terrain.slope_path(np.random.default_rng(7), cfg)
    again = terrain.slope_path(np.random.default_rng(7), cfg)
    assert first == again
    assert len(set(_paths(cfg))) >= 190


def test_all_lengths_occur_and_pitches_spread_over_range():
    lengths, pitches = set(), []
    for path in _paths():
        lengths.update(s.length_m for s in path[1:])
        pitches.extend(s.pitch_deg for s in path if s.kind == "ramp")
    assert lengths == {2.0, 3.0, 4.0}
    counts, _ = np.histogram(pitches, bins=5, range=(5.0, 10.0))
    assert counts.min() > 0.1 * len(pitches)  # roughly uniform: every degree is populated
    assert min(pitches) < 5.2 and max(pitches) > 9.8


def test_slope_path_accepts_duck_typed_config():
    cfg = SimpleNamespace(
        lateral_friction=None, start_pad_m=1.0, segment_lengths_m=[1.5], ramp_pitch_deg=[3.0, 3.0],
        path_width_m=1.0, path_length_m=5.0, thickness_m=0.05,
    )
    path = terrain.slope_path(np.random.default_rng(0), cfg)
    assert [s.start_x_m for s in path] == [-0.5, 0.5, 2.0, 3.5]
    assert all(s.pitch_deg == 3.0 for s in path if s.kind == "ramp")


def test_slope_path_rejects_path_not_longer_than_half_pad():
    cfg = SimpleNamespace(**{**vars(_cfg()), "path_length_m": 1.0})  # start_pad_m = 2
    with pytest.raises(ValueError, match="path_length_m"):
        terrain.slope_path(np.random.default_rng(0), cfg)


def test_segment_rejects_unknown_kind_and_pitched_flat():
    with pytest.raises(ValueError, match="kind"):
        Segment("stairs", 0.0, 1.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="flat"):
        Segment("flat", 0.0, 1.0, 5.0, 0.0)


# ------------------------------------------------------------------ description: queries


def test_kind_and_height_queries_match_hand_computed_values():
    path, rise = _hand_built()
    assert path[1].end_z_m == pytest.approx(rise)
    assert terrain.kind_at(path, 2.0) == "ramp"
    assert terrain.kind_at(path, 1.0) == "ramp"  # a seam belongs to the segment it starts
    assert terrain.kind_at(path, 3.0) == "flat"
    assert terrain.kind_at(path, 0.0) == "flat"
    assert terrain.kind_at(path, -5.0) == "flat"
    assert terrain.kind_at(path, 100.0) == "flat"
    assert terrain.height_at(path, 2.0) == pytest.approx(math.tan(math.radians(10.0)))
    assert terrain.height_at(path, 3.0) == pytest.approx(rise)
    assert terrain.height_at(path, 5.0) == pytest.approx(rise)
    assert terrain.height_at(path, -5.0) == 0.0
    assert terrain.height_at(path, 100.0) == pytest.approx(rise)


def test_vectorised_queries_agree_with_scalar_ones():
    path, _ = _hand_built()
    xs = np.concatenate([np.linspace(-3.0, 8.0, 1001), [-1.0, 1.0, 3.0, 6.0]])
    kinds = terrain.kinds_at(path, xs)
    assert kinds.shape == xs.shape
    assert list(kinds) == [terrain.kind_at(path, x) for x in xs]
    np.testing.assert_allclose(terrain.heights_at(path, xs), [terrain.height_at(path, x) for x in xs], atol=1e-12)
    drawn = terrain.slope_path(np.random.default_rng(3), _cfg())
    xs = np.linspace(-2.0, 20.0, 777)
    assert list(terrain.kinds_at(drawn, xs)) == [terrain.kind_at(drawn, x) for x in xs]


def test_plain_floor_is_flat_at_zero_everywhere():
    floor = terrain.plain_floor()
    for x in (-10.0, 0.0, 3.3, 1e4):
        assert terrain.kind_at(floor, x) == "flat"
        assert terrain.height_at(floor, x) == 0.0
    assert list(terrain.kinds_at(floor, [0.0, 5.0])) == ["flat", "flat"]
    np.testing.assert_array_equal(terrain.heights_at(floor, [0.0, 5.0]), [0.0, 0.0])


# ------------------------------------------------------------------ builder


def test_pybullet_positive_pitch_tilts_plus_x_down(client):
    """The convention build_slope relies on: uphill ramps need a negative angle about +y."""
    shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[1.0, 1.0, 0.01], physicsClientId=client)
    orn = p.getQuaternionFromEuler([0.0, math.radians(10.0), 0.0])
    body = p.createMultiBody(0.0, shape, -1, [0, 0, 0], orn, physicsClientId=client)
    _, (z_ahead, z_behind) = _ray_hits(client, [0.5, -0.5], 0.0)
    assert z_ahead < 0.0 < z_behind
    p.removeBody(body, physicsClientId=client)


def test_built_surface_matches_description_on_centre_line_and_near_edges(client):
    cfg = _cfg()
    for seed in range(5):
        path = terrain.slope_path(np.random.default_rng(seed), cfg)
        ids = terrain.build_slope(client, path, cfg)
        xs = np.linspace(path[0].start_x_m + 0.01, path[-1].end_x_m - 0.01, 1500)
        expected = terrain.heights_at(path, xs)
        for y in (0.0, 0.9, -0.9):
            bodies, z = _ray_hits(client, xs, y)
            raised = expected > EXACT_M  # at height 0 the pad and the ground plane coincide
            assert set(bodies[raised]) <= set(ids[1:]), "rays on the raised path must hit path boxes"
            err = _surface_distance(path, xs, z)
            assert err.max() < RAY_TOL_M, f"seed {seed}, y {y}: worst {err.max():.2e} m at x={xs[err.argmax()]:.3f}"
            assert np.mean(err < EXACT_M) > 0.98
        terrain.remove_bodies(client, ids)


def test_ramp_slab_top_face_ends_exactly_at_segment_corners(client):
    cfg = _cfg()
    path = terrain.slope_path(np.random.default_rng(11), cfg)
    ids = terrain.build_slope(client, path, cfg)
    for seg in (s for s in path if s.kind == "ramp"):
        # The slab is the body whose top-face upper corner is the ramp's upper end.
        found = False
        for body in ids[1:]:
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=client)
            half = np.array(p.getCollisionShapeData(body, -1, physicsClientId=client)[0][3]) / 2
            rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
            upper = np.array(pos) + rot @ (half * [1.0, 0.0, 1.0])
            if np.allclose(upper, [seg.end_x_m, 0.0, seg.end_z_m], atol=EXACT_M):
                found = True
                lower = np.array(pos) + rot @ (half * [-1.0, 0.0, 1.0])
                slope = (upper[2] - lower[2]) / (upper[0] - lower[0])
                assert slope == pytest.approx(math.tan(math.radians(seg.pitch_deg)), abs=1e-9)
                # top line passes through the ramp's lower corner too
                z_at_start = upper[2] - (upper[0] - seg.start_x_m) * slope
                assert z_at_start == pytest.approx(seg.start_z_m, abs=EXACT_M)
                assert lower[0] <= seg.start_x_m + EXACT_M  # any extra length is down-slope
        assert found, f"no slab ends at the top of {seg}"
    terrain.remove_bodies(client, ids)


def test_rays_beside_the_path_hit_the_ground_plane(client):
    cfg = _cfg()
    path = terrain.slope_path(np.random.default_rng(1), cfg)
    ids = terrain.build_slope(client, path, cfg)
    xs = np.linspace(-0.9, path[-1].end_x_m - 0.1, 200)
    for y in (1.2, -1.2):
        bodies, z = _ray_hits(client, xs, y)
        assert set(bodies) == {ids[0]}
        np.testing.assert_allclose(z, 0.0, atol=EXACT_M)
    terrain.remove_bodies(client, ids)


def test_every_slope_body_gets_configured_friction(client):
    cfg = _cfg(lateral_friction=0.5)
    ids = terrain.build_slope(client, terrain.slope_path(np.random.default_rng(2), cfg), cfg)
    for body in ids:
        assert p.getDynamicsInfo(body, -1, physicsClientId=client)[1] == pytest.approx(0.5)
        assert p.getDynamicsInfo(body, -1, physicsClientId=client)[0] == 0.0  # static
    terrain.remove_bodies(client, ids)


def test_unset_friction_keeps_plane_default(client):
    cfg = _cfg(lateral_friction=None)
    (plane,) = terrain.build_plain(client, cfg)
    assert p.getDynamicsInfo(plane, -1, physicsClientId=client)[1] == pytest.approx(1.0)  # plane.urdf's value


def test_flat_and_ramp_bodies_have_distinct_colours_seen_by_camera(client):
    cfg = _cfg()
    path = terrain.slope_path(np.random.default_rng(0), cfg)
    ids = terrain.build_slope(client, path, cfg)
    colour = {b: p.getVisualShapeData(b, physicsClientId=client)[0][7] for b in ids[1:]}
    flat = [b for b, c in colour.items() if np.allclose(c, terrain.FLAT_RGBA, atol=1e-3)]
    ramp = [b for b, c in colour.items() if np.allclose(c, terrain.RAMP_RGBA, atol=1e-3)]
    assert len(flat) == sum(s.kind == "flat" for s in path)
    assert len(flat) + len(ramp) == len(ids) - 1
    view = p.computeViewMatrix([0.0, 0.0, 3.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(90.0, 1.0, 0.1, 30.0, physicsClientId=client)
    w, h, rgb, _, seg = p.getCameraImage(64, 64, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    rgb = np.reshape(rgb, (h, w, 4))[..., :3].astype(float)
    seg = np.reshape(seg, (h, w))
    flat_px, ramp_px = np.isin(seg, flat), np.isin(seg, ramp)
    assert flat_px.sum() > 100 and ramp_px.sum() > 100
    assert np.abs(rgb[flat_px].mean(0) - rgb[ramp_px].mean(0)).max() > 40
    # The pad sits on the ground plane's height: the camera must see the pad, not the plane.
    centre = seg[h // 2 - 4 : h // 2 + 4, w // 2 - 4 : w // 2 + 4]
    assert np.all(centre == ids[1])
    terrain.remove_bodies(client, ids)


def test_uniform_coloring_gives_every_path_piece_the_code_grey(client):
    cfg = _cfg(coloring="uniform")
    ids = terrain.build_slope(client, terrain.slope_path(np.random.default_rng(0), cfg), cfg)
    colours = [p.getVisualShapeData(b, physicsClientId=client)[0][7] for b in ids[1:]]
    assert len(colours) > 4
    np.testing.assert_allclose(colours, [terrain.UNIFORM_RGBA] * len(colours), atol=1e-3)
    terrain.remove_bodies(client, ids)


def test_unknown_coloring_names_the_key_and_the_choices():
    with pytest.raises(Exception, match=r"env\.terrain\.coloring.*by_kind or uniform"):
        TerrainConfig(coloring="checkered")
    with pytest.raises(ValueError, match="by_kind"):
        terrain.path_colors("checkered")


def test_remove_bodies_leaves_only_other_bodies(client):
    cfg = _cfg()
    shape = p.createCollisionShape(p.GEOM_SPHERE, radius=0.1, physicsClientId=client)
    other = p.createMultiBody(1.0, shape, -1, [0, 0, 2], physicsClientId=client)
    ids = terrain.build_slope(client, terrain.slope_path(np.random.default_rng(4), cfg), cfg)
    assert p.getNumBodies(physicsClientId=client) == 1 + len(ids)
    terrain.remove_bodies(client, ids)
    assert p.getNumBodies(physicsClientId=client) == 1
    assert p.getBodyUniqueId(0, physicsClientId=client) == other


def test_rebuilding_reuses_shapes_and_survives_simulation_reset(client):
    cfg = _cfg()
    path = terrain.slope_path(np.random.default_rng(5), cfg)
    terrain.remove_bodies(client, terrain.build_slope(client, path, cfg))
    cached = dict(terrain._shape_cache[client])
    terrain.remove_bodies(client, terrain.build_slope(client, path, cfg))
    assert terrain._shape_cache[client] == cached  # second build created no new shapes
    p.resetSimulation(physicsClientId=client)  # invalidates every cached shape id
    ids = terrain.build_slope(client, path, cfg)
    xs = np.linspace(-0.9, path[-1].end_x_m - 0.1, 300)
    _, z = _ray_hits(client, xs, 0.0)
    assert _surface_distance(path, xs, z).max() < RAY_TOL_M
    terrain.remove_bodies(client, ids)


def test_clients_do_not_share_shapes(client):
    cfg = _cfg()
    path = terrain.slope_path(np.random.default_rng(6), cfg)
    other = p.connect(p.DIRECT)
    try:
        ids_a = terrain.build_slope(client, path, cfg)
        ids_b = terrain.build_slope(other, path, cfg)
        xs = np.linspace(-0.9, path[-1].end_x_m - 0.1, 300)
        for cid in (client, other):
            _, z = _ray_hits(cid, xs, 0.0)
            assert _surface_distance(path, xs, z).max() < RAY_TOL_M
        terrain.remove_bodies(client, ids_a)
        terrain.remove_bodies(other, ids_b)
    finally:
        p.disconnect(physicsClientId=other)
        terrain.clear_shape_cache(other)


def test_plain_floor_surface_is_at_zero(client):
    cfg = _cfg(lateral_friction=0.5)
    ids = terrain.build_plain(client, cfg)
    assert len(ids) == 1
    xs = np.linspace(-20.0, 40.0, 61)
    for y in (0.0, 3.0, -7.0):
        bodies, z = _ray_hits(client, xs, y)
        assert set(bodies) == {ids[0]}
        np.testing.assert_allclose(z, 0.0, atol=EXACT_M)
    assert p.getDynamicsInfo(ids[0], -1, physicsClientId=client)[1] == pytest.approx(0.5)
    terrain.remove_bodies(client, ids)
    assert p.getNumBodies(physicsClientId=client) == 0
