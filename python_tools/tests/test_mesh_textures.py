"""glTF base-colour textures in the mesh world, under TinyRenderer and EGL, and the texture
report for Basis Universal / KTX2 scenes. The .glb files are written here byte by byte (no
downloads, no Pillow): a 4 x 4 m room whose floor is a checker, whose far wall (x = 4) is red
on its y > 2 half and blue on the other, a labelled chair whose face towards the agent is green
above yellow (the rest of it a plain magenta material: two materials in one labelled body) and
a labelled plant textured with a KTX2 image (red left, cyan right) when a transcoder is
installed."""

import base64
import json
import struct

import numpy as np
import pytest

import gltf_textures
from glb_writer import Glb, box_faces, merge, quad
import renderer
from frames import decode
from mesh_scene import MeshScene, texture_status

# An 8 x 8 UASTC KTX2 (Basis Universal) image: left half red, right half cyan. Written by
# alktx2.encode_image_to_ktx2(png, ktx2, codec="uastc") from such a PNG.
KTX2_RED_CYAN = base64.b64decode(
    "q0tUWCAyMLsNChoKAAAAAAEAAAAIAAAACAAAAAAAAAAAAAAAAQAAAAEAAAAAAAAAaAAAACwAAACUAAAALAAAAAAAAAAAAAAAAAAAAAAA"
    "AADAAAAAAAAAAEAAAAAAAAAAQAAAAAAAAAAsAAAAAAAAAAIAKACmAQIAAwMAABAAAAAAAAAAAAB/AAAAAAAAAAAA/////x8AAABLVFh3"
    "cml0ZXIAQmFzaXMgVW5pdmVyc2FsIDIuMTAAAAQAAAB/fwAA9x8A4B96AAAAAAAAAAAAABfg//8fBO8BAAAAAAAAAAD3HwDgH3oAAAAA"
    "AAAAAAAAF+D//x8E7wEAAAAAAAAAAA=="
)

START = [0.8, 2.0]  # facing +x: the far wall 3.15 m ahead, the chair right of centre
CHAIR = {"category": "chair", "at": [2.5, 1.0], "z": 0.45}
PLANT = {"category": "plant", "at": [2.5, 3.0], "z": 0.45}


def png(rgb):
    """PNG bytes of an (h, w, 3) RGB image."""
    import cv2

    ok, data = cv2.imencode(".png", np.ascontiguousarray(rgb[:, :, ::-1]))
    assert ok
    return data.tobytes()


def checker():
    img = np.full((256, 256, 3), 230, np.uint8)
    for i in range(4):
        for j in range(4):
            if (i + j) % 2:
                img[64 * i : 64 * i + 64, 64 * j : 64 * j + 64] = 30
    return img


def halves(left, right, vertical=False):
    """Two-colour image: `left` on the left (or top, if vertical) half, `right` on the other.
    Texels smaller than a pixel keep TinyRenderer's nearest and OpenGL's bilinear sampling
    alike."""
    img = np.zeros((256, 256, 3), np.uint8)
    if vertical:
        img[:128], img[128:] = left, right
    else:
        img[:, :128], img[:, 128:] = left, right
    return img


def textured_room(path, basis=True):
    g = Glb()
    floor = g.material(image=g.image(png(checker()), "image/png"))
    wall = g.material(rgba=(0.85, 0.85, 0.8, 1.0))
    # Seen from inside, u runs from y = 4 (the view's left) to y = 0: red on y > 2, blue on y < 2.
    far = g.material(image=g.image(png(halves((255, 0, 0), (0, 0, 255))), "image/png"))
    front = g.material(image=g.image(png(halves((0, 200, 0), (230, 230, 0), vertical=True)), "image/png"))
    # The factor halves the magenta: multiplied, not replaced.
    rest = g.material(rgba=(0.8, 0.0, 0.8, 1.0))
    g.node("floor", [(quad([0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]), floor)])
    t, h = 0.1, 2.5
    for name, lo, hi in [("wall_s", [-t, -t, 0], [4 + t, 0, h]), ("wall_n", [-t, 4, 0], [4 + t, 4 + t, h]),
                         ("wall_w", [-t, 0, 0], [0, 4, h])]:
        g.node(name, [(merge(box_faces(lo, hi).values()), wall)])
    faces = box_faces([4, 0, 0], [4 + t, 4, h])
    g.node("wall_e", [(faces.pop("-x"), far), (merge(faces.values()), wall)])
    faces = box_faces([2.25, 0.75, 0.0], [2.75, 1.25, 0.9])
    g.node("chair", [(faces.pop("-x"), front), (merge(faces.values()), rest)])
    if basis:
        plant = g.material(rgba=(1, 1, 1, 1), image=g.image(KTX2_RED_CYAN, "image/ktx2"), basis=True)
        g.node("plant", [(merge(box_faces([2.25, 2.75, 0.0], [2.75, 3.25, 0.9]).values()), plant)])
    g.write(path, extensions=["KHR_texture_basisu"] if basis else ())
    return path


def room_spec(path):
    return {"rooms": [], "mesh": {"file": path, "up": "z", "floor": 0.0, "labels": [CHAIR, PLANT]}}


@pytest.fixture(autouse=True)
def private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("HARNESSVLN_MESH_CACHE", str(tmp_path / "cache"))


@pytest.fixture
def room(tmp_path):
    return textured_room(str(tmp_path / "room.glb"))


def share(rgb, mask, test):
    px = rgb[mask].astype(int)
    return float(test(px[:, 0], px[:, 1], px[:, 2]).mean()) if len(px) else 0.0


def red(r, g, b):
    return (r > 60) & (r > 2 * g) & (r > 2 * b)


def blue(r, g, b):
    return (b > 60) & (b > 2 * r) & (b > 2 * g)


def green(r, g, b):
    return (g > 60) & (g > 2 * r) & (g > 2 * b)


def yellow(r, g, b):
    return (r > 60) & (g > 60) & (abs(r - g) < 0.25 * r) & (b < 0.3 * r)


def magenta(r, g, b):
    return (r > 60) & (b > 60) & (abs(r - b) < 0.25 * r) & (g < 0.3 * r)


def cyan(r, g, b):
    return (g > 60) & (b > 60) & (abs(g - b) < 0.25 * g) & (r < 0.3 * g)


def check_textures(w, rgb, seg, basis):
    labels = w.labels()
    body = {c: b for b, c in labels.items()}
    # The far wall: red left of centre (y > 2), blue right of it, in the rows above the chair.
    band = np.zeros(seg.shape, bool)
    band[60:140] = True
    right, left = band.copy(), band.copy()
    right[:, :340] = False
    right[:, 540:] = False
    left[:, :100] = False
    left[:, 300:] = False
    assert share(rgb, left, red) > 0.9 and share(rgb, right, blue) > 0.9, (rgb[100, 160], rgb[100, 480])
    # The floor's checker: both light and dark cells in the bottom rows.
    floor = np.zeros(seg.shape, bool)
    floor[440:] = True
    floor &= ~np.isin(seg, list(labels))
    grey = rgb[floor].astype(int).mean(axis=1)
    assert (grey > 120).mean() > 0.1 and (grey < 60).mean() > 0.1
    # The chair: its own body, green above yellow on the face towards the agent, and the
    # rest of it (another material, in the same body) not drawn from that texture.
    chair = seg == body["chair"]
    assert chair.sum() > 2000
    px = rgb.astype(int)
    side = magenta(px[:, :, 0], px[:, :, 1], px[:, :, 2]) & chair
    assert 0.1 < side.sum() / chair.sum() < 0.5, "the chair's side (its second material) is in view"
    front = chair & ~side
    rows = np.nonzero(front)[0]
    top, bottom = front.copy(), front.copy()
    mid = (rows.min() + rows.max()) // 2
    top[mid:], bottom[: mid + 1] = False, False
    assert share(rgb, top, green) > 0.8 and share(rgb, bottom, yellow) > 0.8
    if basis:
        plant = seg == body["plant"]
        assert plant.sum() > 2000
        assert share(rgb, plant, red) > 0.3 and share(rgb, plant, cyan) > 0.3


def test_textures_show_under_tinyrenderer(make_world, room):
    w = make_world(room_spec(room), START, yaw=0)
    rgb, _, seg = decode(w.render())
    check_textures(w, rgb, seg, basis=gltf_textures.transcoder_available())


def test_textures_show_under_egl_as_under_tinyrenderer(make_world, room):
    if renderer.plugin_path() is None:
        pytest.skip("this pybullet wheel has no EGL plugin")
    w = make_world(room_spec(room), START, yaw=0, renderer="auto")
    status = w.renderer_status()
    if status["active"] != "egl":
        pytest.skip(status["reason"])
    t = make_world(room_spec(room), START, yaw=0)
    (re, de, se), (rt, dt, st) = decode(w.render()), decode(t.render())
    check_textures(w, re, se, basis=gltf_textures.transcoder_available())
    depth_ok, seg_ok = renderer.agreement((dt, st), (de, se), 5.0)
    assert depth_ok >= renderer.MIN_AGREEMENT and seg_ok >= renderer.MIN_AGREEMENT, (depth_ok, seg_ok)
    colour_ok = renderer.colour_agreement(rt, re, (st == se) & (st >= 0))
    assert colour_ok >= renderer.MIN_COLOUR_AGREEMENT, colour_ok


def test_without_a_transcoder_the_basis_texture_is_the_base_colour(make_world, room, monkeypatch):
    monkeypatch.setattr(gltf_textures, "transcoder_available", lambda: False)
    w = make_world(room_spec(room), START, yaw=0)
    rgb, _, seg = decode(w.render())
    check_textures(w, rgb, seg, basis=False)
    plant = seg == {c: b for b, c in w.labels().items()}["plant"]
    px = rgb[plant].astype(int)
    assert px.std(axis=0).max() < 8, "one colour: the white base colour, shaded"


def test_texture_status_reads_the_json(room, tmp_path, monkeypatch):
    if gltf_textures.transcoder_available():
        assert texture_status(room) == {"textured": True, "untextured_reason": None, "textures": 4, "basis": 1}
    monkeypatch.setattr(gltf_textures, "transcoder_available", lambda: False)
    partly = texture_status(room)
    assert partly["textured"] is True and (partly["textures"], partly["basis"]) == (4, 1)
    assert partly["untextured_reason"].startswith("1 of its 4 base-colour textures are Basis Universal / KTX2")
    monkeypatch.undo()
    monkeypatch.setenv("HARNESSVLN_MESH_CACHE", str(tmp_path / "cache"))
    plain = textured_room(str(tmp_path / "plain.glb"), basis=False)
    assert texture_status(plain) == {"textured": True, "untextured_reason": None, "textures": 3, "basis": 0}
    # An HM3D-like file: every texture Basis only, no buffers at all (only the JSON is read).
    tree = {"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_texture_basisu"], "extensionsRequired": ["KHR_texture_basisu"],
            "images": [{"uri": "a.ktx2", "mimeType": "image/ktx2"}, {"uri": "b.ktx2", "mimeType": "image/ktx2"}],
            "textures": [{"extensions": {"KHR_texture_basisu": {"source": 0}}}, {"extensions": {"KHR_texture_basisu": {"source": 1}}}],
            "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}},
                          {"pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}},
                          {"pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}}]}
    text = json.dumps(tree).encode()
    text += b" " * (-len(text) % 4)
    hm3d = tmp_path / "hm3d.basis.glb"
    hm3d.write_bytes(b"glTF" + struct.pack("<II", 2, 20 + len(text)) + struct.pack("<II", len(text), 0x4E4F534A) + text)
    monkeypatch.setattr(gltf_textures, "transcoder_available", lambda: False)
    status = texture_status(str(hm3d))
    assert status["textured"] is False and (status["textures"], status["basis"]) == (2, 2)
    assert "Basis Universal / KTX2" in status["untextured_reason"] and "no transcoder is installed" in status["untextured_reason"]
    monkeypatch.setattr(gltf_textures, "transcoder_available", lambda: True)
    assert texture_status(str(hm3d)) == {"textured": True, "untextured_reason": None, "textures": 2, "basis": 2}
    untextured = texture_status(str(tmp_path / "missing.glb"))
    assert untextured["textured"] is False and "cannot read" in untextured["untextured_reason"]


def test_textured_conversion_writes_one_texture_per_material(room):
    scene = MeshScene(room_spec(room), {"sensor_height_m": 0.88, "agent_radius_m": 0.1}, {"at": START})
    meta = scene.meta
    expected = 4 if gltf_textures.transcoder_available() else 3
    assert meta["textures"] == expected
    chair = next(c for c in meta["chunks"] if c["label"] == 0)
    # Two materials, two meshes of one body: the textured face and the plain rest.
    assert sorted(part["texture"] is not None for part in chair["parts"]) == [False, True]
    assert chair["file"] not in [part["file"] for part in chair["parts"]], "one collision mesh of both"


def test_a_gltf_with_external_buffer_and_jpeg_renders_its_textures(make_world, room, tmp_path):
    """The same room as .gltf: the buffer in a .bin beside it, the floor's checker a JPEG file."""
    import cv2

    tree, blob = gltf_textures.read_gltf(room)
    folder = tmp_path / "split"
    folder.mkdir()
    (folder / "room.bin").write_bytes(blob)
    tree["buffers"] = [{"uri": "room.bin", "byteLength": len(blob)}]
    floor_image = tree["textures"][tree["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"]]["source"]
    cv2.imwrite(str(folder / "floor tiles.jpg"), checker()[:, :, ::-1])
    tree["images"][floor_image] = {"uri": "floor%20tiles.jpg", "mimeType": "image/jpeg"}
    path = folder / "room.gltf"
    path.write_text(json.dumps(tree))
    assert texture_status(str(path))["textures"] == 4
    w = make_world(room_spec(str(path)), START, yaw=0)
    rgb, _, seg = decode(w.render())
    check_textures(w, rgb, seg, basis=gltf_textures.transcoder_available())
