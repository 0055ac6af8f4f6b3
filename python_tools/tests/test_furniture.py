"""The furniture library (python_tools/furniture/): every categorised model loads, is the
size the catalog says, keeps its textures, and draws the same under both renderers.

Needs the cache built by `make furniture`; without it these tests FAIL and say so (CI runs
`make test`, whose set-up builds it)."""

import json
import math
import os

import numpy as np
import pybullet as p
import pytest

from furniture import categories, library, load

SIZE_TOLERANCE = 0.10  # loaded AABB vs catalog dimensions
# pybullet pads a convex hull's AABB by its collision margin (about 2 mm a side).
MARGIN_M = 0.006


@pytest.fixture(scope="module")
def ready():
    st = library.status()
    if not st["ready"]:
        pytest.fail(st["message"], pytrace=False)
    return st


def _seg_sees(client, body, dims):
    """A small TinyRenderer frame from the front-left, above: does it show the body?"""
    d = max(dims)
    eye = [-0.8 * d - 0.3 + 1e-4, -1.4 * d - 0.6, dims[2] + 0.5 * d]
    view = p.computeViewMatrix(eye, [0, 0, dims[2] / 2.0], [0, 0, 1], physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(60.0, 4 / 3, 0.05, 20.0, physicsClientId=client)
    _, _, _, _, seg = p.getCameraImage(64, 48, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    return int((np.asarray(seg) == body).sum())


@pytest.fixture(scope="module")
def loaded(ready):
    """Load every categorised model once (one DIRECT client, one model at a time) and record
    what each test checks."""
    client = p.connect(p.DIRECT)
    out = []
    try:
        for e in library.entries():
            if not e["category"]:
                continue
            rec = {"id": e["id"], "category": e["category"], "dims": e["dimensions_m"]}
            try:
                got = load.load_model(client, e, 0.0, 0.0, 0.0)
            except Exception as err:  # recorded, reported by the test
                rec["error"] = f"{type(err).__name__}: {err}"
                out.append(rec)
                continue
            body = got.bodies[0]
            rec["loaded"] = got
            rec["collision"] = [s[2] for s in p.getCollisionShapeData(body, -1, physicsClientId=client)]
            lo, hi = p.getAABB(body, -1, physicsClientId=client)
            rec["aabb"] = (lo, hi)
            rec["seg_pixels"] = _seg_sees(client, body, e["dimensions_m"])
            shapes = p.getVisualShapeData(body, flags=p.VISUAL_SHAPE_DATA_TEXTURE_UNIQUE_IDS, physicsClientId=client)
            rec["texture_ids"] = {s[1]: s[8] for s in shapes}
            rec["textured_parts"] = [k - 1 for k, part in enumerate(e["parts"]) if part["texture"]]
            rec["links"] = p.getNumJoints(body, physicsClientId=client)
            rec["parts"] = len(e["parts"])
            p.removeBody(body, physicsClientId=client)
            out.append(rec)
    finally:
        p.disconnect(physicsClientId=client)
    return out


def test_mapping_targets_are_canonical_vocabulary_names():
    canon = categories.canonical_names()
    with open(categories.RULES_FILE, encoding="utf-8") as f:
        targets = {r["to"] for r in json.load(f)["rules"]} - {None}
    assert targets and targets <= canon, sorted(targets - canon)
    for name in ("chair", "armchair", "stool", "sofa", "bed", "toilet", "tv", "plant", "table", "desk",
                 "cabinet", "shelf", "sink", "refrigerator", "lamp", "counter", "bathtub", "bench"):
        assert name in targets, f"no rule maps to {name}"


def test_status_says_what_to_run_when_not_set_up(tmp_path, monkeypatch):
    monkeypatch.setenv(library.ENV_CACHE, str(tmp_path / "none"))
    st = library.status()
    assert not st["ready"] and "make furniture" in st["message"]
    monkeypatch.setattr(library.catalog_mod, "catalog_files", lambda folder=None: [])
    st = library.status()
    assert "apt-get install sweethome3d-furniture" in st["message"] and "make furniture" in st["message"]
    with pytest.raises(RuntimeError, match="make furniture"):
        library.entries()


def test_every_categorised_model_loads_with_collision_and_is_seen(loaded):
    assert len(loaded) >= 150, len(loaded)
    errors = [(r["id"], r["error"]) for r in loaded if "error" in r]
    assert not errors, errors[:10]
    no_col = [r["id"] for r in loaded if r["collision"] != [p.GEOM_MESH]]
    assert not no_col, no_col[:10]
    unseen = [r["id"] for r in loaded if r["seg_pixels"] == 0]
    assert not unseen, unseen[:10]
    few_links = [r["id"] for r in loaded if r["links"] != r["parts"] - 1]
    assert not few_links, few_links[:10]


def test_loaded_models_have_their_category(loaded):
    canon = categories.canonical_names()
    for r in loaded:
        got = r["loaded"]
        assert got.category == r["category"] and got.category in canon, r["id"]
        assert got.model_id == r["id"] and len(got.bodies) == 1


def test_loaded_size_matches_the_catalog(loaded):
    bad = []
    for r in loaded:
        lo, hi = r["aabb"]
        ext = np.asarray(hi) - np.asarray(lo)
        dims = np.asarray(r["dims"])
        if np.any(np.abs(ext - dims) > np.maximum(SIZE_TOLERANCE * dims, MARGIN_M)):
            bad.append((r["id"], ext.round(3).tolist(), dims.tolist()))
        # Base on the floor, footprint centred on the placement.
        if abs(lo[2]) > MARGIN_M or abs((lo[0] + hi[0]) / 2) > 0.01 or abs((lo[1] + hi[1]) / 2) > 0.01:
            bad.append((r["id"], "not centred / not on the floor", lo, hi))
    assert not bad, bad[:10]


def test_split_parts_keep_their_textures(loaded):
    textured = [r for r in loaded if r["textured_parts"]]
    assert len(textured) >= 30, len(textured)
    lost = [(r["id"], link) for r in textured for link in r["textured_parts"] if r["texture_ids"].get(link, -1) < 0]
    assert not lost, lost[:10]
    # Untextured parts draw their own colour, not someone's texture.
    stray = [(r["id"], k) for r in loaded for k, tid in r["texture_ids"].items()
             if tid >= 0 and k not in r["textured_parts"]]
    assert not stray, stray[:10]
    for r in textured[:5]:
        e = library.entry(r["id"])
        for part in e["parts"]:
            if part["texture"]:
                obj = os.path.join(e["root"], part["obj"])
                mtl = obj[:-4] + ".mtl"
                with open(mtl) as f:
                    assert f"map_Kd {os.path.basename(part['texture'])}" in f.read()
                with open(obj) as f:
                    assert any(line.startswith("vt ") for line in f)
                assert os.path.exists(os.path.join(e["root"], part["texture"]))


def test_scaled_and_turned_model_footprint(ready):
    e = library.choose("table", seed=1)
    client = p.connect(p.DIRECT)
    try:
        got = load.load_model(client, e, 2.0, -1.0, math.radians(90), size=[1.2, 0.6, 0.75])
        lo, hi = p.getAABB(got.bodies[0], -1, physicsClientId=client)
        ext = np.asarray(hi) - np.asarray(lo)
        # Turned a quarter: the 1.2 m side lies along y.
        assert np.allclose(ext, [0.6, 1.2, 0.75], atol=0.01), ext
        fp = got.footprint
        assert (fp.cx, fp.cy, fp.hx, fp.hy) == (2.0, -1.0, 0.6, 0.3)
        assert np.allclose(fp.world_half_extents(), ext[:2] / 2, atol=0.01)
        with pytest.raises(ValueError, match=e["id"]):
            load.load_model(client, e, 0, 0, 0, size=[1, 0, 1])
    finally:
        p.disconnect(physicsClientId=client)


def test_renderers_agree_on_a_textured_model(ready):
    import renderer
    from furniture import render_check

    if renderer.plugin_path() is None:
        pytest.skip("this pybullet wheel has no EGL plugin")
    res = render_check.check()
    if not res.get("egl"):
        pytest.skip(f"EGL cannot run here: {res['detail']}")
    assert res["ok"], res["detail"]
    tiny, egl = res["images"]
    assert tiny.reshape(-1, 3).std(0).max() > 10 and egl.reshape(-1, 3).std(0).max() > 10


def test_choose_is_deterministic_and_stays_in_its_category(ready):
    for cat in library.categories():
        a = library.choose(cat, seed=7, salt="room-1")
        assert a == library.choose(cat, seed=7, salt="room-1")
        assert a["category"] == cat
    ids = {library.choose("chair", seed=s)["id"] for s in range(30)}
    assert len(ids) > 3, ids
    # A size preference picks among the models of the closest proportions.
    long_low = [2.0, 0.9, 0.45]
    pool = library.entries("table")
    best = sorted(library._misfit(m["dimensions_m"], long_low) for m in pool)
    cut = best[max(1, math.ceil(len(best) / 3)) - 1]
    for s in range(10):
        m = library.choose("table", seed=s, size=long_low)
        assert library._misfit(m["dimensions_m"], long_low) <= cut


def test_unknown_id_and_empty_category_are_clear_errors(ready):
    with pytest.raises(ValueError, match="unknown model id 'Scopia/no-such-thing'"):
        library.entry("Scopia/no-such-thing")
    with pytest.raises(ValueError, match="unknown model id 'nope'"):
        client = p.connect(p.DIRECT)
        try:
            load.load_model(client, "nope", 0, 0, 0)
        finally:
            p.disconnect(physicsClientId=client)
    with pytest.raises(ValueError, match="no model of category 'unicorn'"):
        library.choose("unicorn", seed=0)


def test_summary_and_attribution(ready):
    s = library.summary()
    assert s["models"] == sum(s["by_category"].values()) == sum(s["by_licence"].values())
    assert s["models"] >= 800 and s["mapped"] >= 150
    assert set(s["by_licence"]) <= {"CC0-1.0", "CC-BY-3.0", "CC-BY-3.0-US"}
    lines = library.attribution()
    assert len(lines) == s["models"]
    assert any("Scopia catalog, CC-BY-3.0" in line for line in lines)
    with open(library.attribution_file(), encoding="utf-8") as f:
        text = f.read()
    assert "| model | id | creator | catalog | licence |" in text and text.count("\n|") >= s["models"]
