"""surfaces.py: textured floors and walls from the Sweet Home 3D catalog (`make textures`).

The world is a val-suite house built twice: by world.World as it is (plain boxes), and by a
World whose _build calls surfaces.build_surfaces the way world.py is meant to (floors and walls
from build_surfaces, objects as before). Without the textures these tests FAIL, saying to run
`make textures`; they do not skip.
"""

import os

import numpy as np
import pybullet as p
import pybullet_data
import pytest
import yaml

import renderer
import surfaces
import world as world_mod
from world_layout import parse_layout

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(REPO, "scenarios", "suites", "val", "gen-s0-h000-objnav-plant.yaml")
# 320 x 240 keeps the suite fast; the camera is otherwise world.py's.
SIM = {"image_width": 320, "image_height": 240}
# Poses in that house (kitchen 0..2.6 x 0..4, living room 2.6..6.1 x 0..4) that see both
# floors, several walls and furniture.
POSES = [(3.4, 1.2, 90.0), (3.4, 1.2, 0.0), (4.0, 2.8, -90.0), (1.2, 1.0, -150.0), (5.5, 1.0, 150.0)]
FLOOR_VIEW = (3.4, 1.2, 90.0)


def _require_textures():
    st = surfaces.status()
    if not st["ready"]:
        pytest.fail(f"surface textures are not installed: {st['detail']}; {st['fix']}", pytrace=False)


class TexturedWorld(world_mod.World):
    """world.World with floors and walls from surfaces.build_surfaces and the box objects
    kept (world.py textures its surfaces only with library furniture; this isolates the
    surfaces)."""

    def _build(self, c, lay):
        built = surfaces.build_surfaces(c, lay, seed=0)
        self.surface_ids = built["floors"] + built["walls"]
        self.built = built
        labels, obstacles, objects = {}, [], []
        for w in lay.walls:
            hx, hy = (w.x1 - w.x0) / 2.0, (w.y1 - w.y0) / 2.0
            obstacles.append((world_mod.Rect(w.x0 + hx, w.y0 + hy, hx, hy), "a wall"))
        for obj in lay.objects:
            bodies, footprint = self._object(c, obj, lay)
            labels[bodies[0]] = obj.category
            obstacles.append((footprint, f"object '{obj.category}'"))
        return labels, obstacles, objects


def _scenario():
    with open(SCENARIO, encoding="utf-8") as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="module")
def worlds():
    _require_textures()
    sc = _scenario()
    plain = world_mod.World(sc["world"], sc["agent"]["start"], {**SIM, "renderer": "tiny"})
    textured = TexturedWorld(sc["world"], sc["agent"]["start"], {**SIM, "renderer": "auto"})
    yield plain, textured
    plain.close()
    textured.close()


def _at(w, pose):
    w._x, w._y, w._yaw_deg = pose


def _frame(w, egl=False, light=None):
    """(rgb, depth, seg) with the world's own camera, drawn by TinyRenderer or EGL, lit by
    `light` (getCameraImage kwargs) or world.py's light."""
    s = w.sim
    width, height = s["image_width"], s["image_height"]
    client = w._egl_client if egl else w._client
    view, proj = w._camera(client, 1, egl)
    _, _, rgba, zbuf, ids = p.getCameraImage(
        width,
        height,
        view,
        proj,
        renderer=p.ER_BULLET_HARDWARE_OPENGL if egl else p.ER_TINY_RENDERER,
        physicsClientId=client,
        **(light or {"lightDirection": [0.4, 0.6, 1.0]}),
    )
    near, far = w._clip_planes()
    zb = np.asarray(zbuf, dtype=np.float32).reshape(height, width)
    depth = np.float32(far * near) / (np.float32(far) - np.float32(far - near) * zb)
    np.clip(depth, np.float32(s["depth_min_m"]), np.float32(s["depth_max_m"]), out=depth)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
    seg = np.asarray(ids, dtype=np.int32).reshape(height, width)
    return rgb, depth, np.where(seg >= 0, seg & 0xFFFFFF, -1)


def test_status_and_attribution():
    _require_textures()
    st = surfaces.status()
    assert st["ready"] and st["fix"] == ""
    lines = surfaces.attribution()
    assert "GNU GPL / CC-BY 3.0" in lines[0] and "Emmanuel Puybaret / eTeks" in lines[0]
    assert any("GPL-2+" in line for line in lines)
    missing = surfaces.status(textures_dir="/nonexistent/textures")
    assert not missing["ready"] and "make textures" in missing["fix"]
    with pytest.raises(RuntimeError, match="make textures"):
        surfaces.build_surfaces(None, None, textures_dir="/nonexistent/textures")


def test_choices_follow_room_types_and_seed():
    _require_textures()
    lay = parse_layout(_scenario()["world"], pybullet_data.getDataPath())
    floors, wall = surfaces.choose(lay, seed=0)
    assert floors == surfaces.choose(lay, seed=0)[0] and wall == surfaces.choose(lay, seed=0)[1]
    for room, tid in zip(lay.rooms, floors):
        family = surfaces.FLOOR_CHOICES.get(room.type, surfaces.WOOD)
        assert tid in family, (room.type, tid)
    assert wall in surfaces.WALLS
    seen = {tuple(surfaces.choose(lay, seed=s)[0]) + (surfaces.choose(lay, seed=s)[1],) for s in range(8)}
    assert len(seen) > 1, "the seed never changes the textures"


def test_uvs_tile_in_world_metres():
    room = type("R", (), {"x0": 2.6, "y0": 0.0, "x1": 6.1, "y1": 4.0})()
    (corners, uvs, normal), = surfaces.floor_quads(room, (0.425, 0.425), (0.0, 0.0))
    us = [u for u, _ in uvs]
    assert max(us) - min(us) == pytest.approx(3.5 / 0.425) and normal == (0.0, 0.0, 1.0)
    wall = type("W", (), {"x0": 0.0, "y0": -0.05, "x1": 5.0, "y1": 0.05})()
    quads = surfaces.wall_quads(wall, 2.5, (0.2, 0.2), (0.0, -0.05))
    south = quads[0]
    assert max(u for u, _ in south[1]) == pytest.approx(25.0) and max(v for _, v in south[1]) == pytest.approx(12.5)
    # every quad is counter-clockwise seen from the side its normal points to
    for corners, _, n in quads:
        a, b, c = (np.array(v) for v in corners[:3])
        assert np.dot(np.cross(b - a, c - a), n) > 0


def test_body_ids_replace_the_boxes_one_for_one(worlds):
    plain, textured = worlds
    lay = parse_layout(_scenario()["world"], pybullet_data.getDataPath())
    assert len(textured.built["floors"]) == len(lay.rooms) and len(textured.built["walls"]) == len(lay.walls)
    assert textured.surface_ids == list(range(len(lay.rooms) + len(lay.walls)))
    # the objects keep the ids (and labels) they have in the plain world
    assert textured.labels() == plain.labels()
    assert not set(textured.surface_ids) & set(textured.labels())


def test_floors_show_tiles(worlds):
    plain, textured = worlds
    _at(plain, FLOOR_VIEW)
    _at(textured, FLOOR_VIEW)
    rgb_p, _, seg_p = _frame(plain)
    rgb_t, _, seg_t = _frame(textured)
    for floor in textured.built["floors"]:
        mp, mt = seg_p == floor, seg_t == floor
        assert mt.sum() > 500, f"floor body {floor} hardly visible"
        std_plain = float(rgb_p[mp].astype(float).std(axis=0).mean())
        std_tex = float(rgb_t[mt].astype(float).std(axis=0).mean())
        assert std_tex > 5.0 and std_tex > 5 * std_plain + 2.0, (floor, std_plain, std_tex)


def test_segmentation_and_depth_match_the_plain_world(worlds):
    """Floors and walls are the same geometry with the same ids: every pixel that is not an
    object is one of build_surfaces' bodies (or no return), as in the box world."""
    plain, textured = worlds
    objects = set(textured.labels())
    for pose in POSES:
        _at(plain, pose)
        _at(textured, pose)
        _, dp, sp = _frame(plain)
        _, dt, st = _frame(textured)
        structure = ~np.isin(st, list(objects)) & (st >= 0)
        assert structure.any()
        assert np.isin(st[structure], textured.surface_ids).all()
        depth_ok, seg_ok = renderer.agreement((dp, sp), (dt, st), plain.sim["depth_max_m"])
        assert min(depth_ok, seg_ok) >= renderer.MIN_AGREEMENT, (pose, depth_ok, seg_ok)


def test_tiny_and_egl_agree_with_light_settings(worlds):
    _, textured = worlds
    status = textured.renderer_status()
    assert status["active"] == "egl", f"EGL did not start ({status['reason']}); run `make egl-deps`"
    light = surfaces.light_settings()
    for pose in POSES:
        _at(textured, pose)
        rgb_t, dt, st = _frame(textured, egl=False, light=light)
        rgb_e, de, se = _frame(textured, egl=True, light=light)
        depth_ok, seg_ok = renderer.agreement((dt, st), (de, se), textured.sim["depth_max_m"])
        assert min(depth_ok, seg_ok) >= renderer.MIN_AGREEMENT, (pose, depth_ok, seg_ok)
        # Not one of renderer.py's tolerances (it compares depth and ids only), but the
        # colours should not drift apart either: mean |difference| in 8-bit levels.
        assert np.abs(rgb_t.astype(int) - rgb_e).mean() < 30.0, pose


def test_light_settings_shade_furniture(worlds):
    """Box faces of different orientation come out at different brightness."""
    _, textured = worlds
    _at(textured, FLOOR_VIEW)
    rgb, _, seg = _frame(textured, light=surfaces.light_settings())
    sofa = [b for b, cat in textured.labels().items() if cat == "sofa"][0]
    px = rgb[seg == sofa].astype(float).mean(axis=1)
    assert px.size > 200
    # two faces at least: the brightness histogram of the sofa is not one level
    assert px.max() - px.min() > 15.0


def test_a_furnished_world_has_textured_floors_and_walls():
    """world.py itself: `furniture: library` builds the surfaces (every floor and wall body
    carries a texture) and lights them; a box world keeps its plain colours."""
    _require_textures()
    sc = _scenario()
    spec = {**sc["world"], "furniture": "library"}
    furnished = world_mod.World(spec, sc["agent"]["start"], {**SIM, "renderer": "tiny"})
    plain = world_mod.World(sc["world"], sc["agent"]["start"], {**SIM, "renderer": "tiny"})
    try:
        def textured_structure(w):
            """(structure bodies, those drawn from build_surfaces' textured meshes)."""
            c = w._client
            structure = [b for b in range(p.getNumBodies(physicsClientId=c)) if b not in w.labels()]
            files = [d[4].decode() for b in structure for d in p.getVisualShapeData(b, physicsClientId=c)]
            return len(structure), sum(1 for f in files if f.startswith(surfaces.MESH_CACHE_DIR))

        lay = parse_layout(sc["world"], pybullet_data.getDataPath())
        n, textured = textured_structure(furnished)
        assert n == len(lay.rooms) + len(lay.walls) and textured == n
        assert textured_structure(plain)[1] == 0
        assert furnished._light == surfaces.light_settings()
        assert plain._light == {"lightDirection": [0.4, 0.6, 1.0]}
    finally:
        furnished.close()
        plain.close()
