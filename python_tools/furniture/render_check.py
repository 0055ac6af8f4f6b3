"""Renderer equivalence on textured furniture: the same model drawn by TinyRenderer and by the
EGL plugin, with the camera alignment of renderer.projection_shift.

Depth and segmentation must agree as in the world's self-check (renderer.agreement,
DEPTH_TOLERANCE_M, MIN_AGREEMENT). Colour cannot agree exactly: the two renderers light
differently (TinyRenderer: its own ambient/diffuse/specular mix; OpenGL: the plugin's shader
with shadow mapping, so self-shadowed texels are darker) and sample textures differently
(TinyRenderer nearest texel, OpenGL filtered). So colour is compared by
`renderer.rgb_agreement`: after matching overall brightness, most of the model's pixels must
be within RGB_TOLERANCE, and the texture's pattern must line up (luminance correlation).

    python furniture/render_check.py [MODEL_ID]      (from python_tools/; prints the numbers)
"""

from __future__ import annotations

import json
import math
import os
import sys

_TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if _TOOLS not in sys.path:
    sys.path.insert(0, _TOOLS)

import numpy as np  # noqa: E402
import pybullet as p  # noqa: E402

import renderer  # noqa: E402
from furniture import library, load  # noqa: E402

WIDTH, HEIGHT = 320, 240
DEFAULT_MODEL = "Scopia/bed1"  # wood and fabric textures on large faces
LIGHT = [0.4, 0.6, 1.0]  # world.py's light direction


def _scene(client, entry, gl):
    floor = p.createVisualShape(p.GEOM_BOX, halfExtents=[4, 4, 0.01], rgbaColor=[0.6, 0.6, 0.6, 1], physicsClientId=client)
    p.createMultiBody(0, -1, floor, [0, 0, -0.01], physicsClientId=client)
    return load.load_model(client, entry, 0.0, 0.0, math.radians(20.0))


def _draw(client, entry, gl):
    w, h = WIDTH, HEIGHT
    d = max(entry["dimensions_m"])
    eye = [0.9 * d + 1e-4, -1.6 * d - 0.5, 0.9 * entry["dimensions_m"][2] + 0.4]
    target = [0.0, 0.0, 0.4 * entry["dimensions_m"][2]]
    view = p.computeViewMatrix(eye, target, [0, 0, 1], physicsClientId=client)
    near, far = 0.05, 11.0
    proj = list(p.computeProjectionMatrixFOV(55.0, w / h, near, far, physicsClientId=client))
    dx, dy = renderer.projection_shift(w, h, 1, gl)
    proj[8] += dx
    proj[9] += dy
    _, _, rgba, zbuf, seg = p.getCameraImage(
        w, h, view, proj, lightDirection=LIGHT,
        renderer=p.ER_BULLET_HARDWARE_OPENGL if gl else p.ER_TINY_RENDERER, physicsClientId=client)
    zb = np.asarray(zbuf, dtype=np.float32).reshape(h, w)
    depth = np.float32(far * near) / (np.float32(far) - np.float32(far - near) * zb)
    np.clip(depth, 0.1, 10.0, out=depth)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3]
    return rgb, depth, np.asarray(seg, dtype=np.int32).reshape(h, w)


def check(model_id=DEFAULT_MODEL):
    """{ok, detail, depth_ok, seg_ok, rgb_ok, correlation, pixels}; ok False with the reason
    when EGL cannot run here (`egl: False`)."""
    entry = library.entry(model_id)
    tiny = p.connect(p.DIRECT)
    egl = p.connect(p.DIRECT)
    try:
        ok, gl = renderer.load_egl(egl)
        if not ok:
            return {"ok": False, "egl": False, "detail": gl}
        bt = _scene(tiny, entry, False).bodies[0]
        be = _scene(egl, entry, True).bodies[0]
        rt, dt, st = _draw(tiny, entry, False)
        with renderer.captured_c_output():
            re_, de, se = _draw(egl, entry, True)
        depth_ok, seg_ok = renderer.agreement((dt, st), (de, se), 10.0)
        mask = (st == bt) & (se == be)
        rgb_ok, corr = renderer.rgb_agreement(rt, re_, mask)
        good = min(depth_ok, seg_ok) >= renderer.MIN_AGREEMENT and rgb_ok >= renderer.MIN_RGB_AGREEMENT and corr >= renderer.MIN_RGB_CORRELATION
        detail = (f"{model_id} on {gl}: depth within {renderer.DEPTH_TOLERANCE_M * 100:.0f} cm on {depth_ok:.1%}, "
                  f"segmentation equal on {seg_ok:.1%}, colour within {renderer.RGB_TOLERANCE} on {rgb_ok:.1%} "
                  f"of {int(mask.sum())} model pixels, luminance correlation {corr:.3f}")
        return {"ok": bool(good), "egl": True, "detail": detail, "depth_ok": depth_ok, "seg_ok": seg_ok,
                "rgb_ok": rgb_ok, "correlation": corr, "pixels": int(mask.sum()), "images": (rt, re_)}
    finally:
        p.disconnect(physicsClientId=tiny)
        renderer.disconnect_quietly(egl)


if __name__ == "__main__":
    res = check(sys.argv[1] if len(sys.argv) > 1 else DEFAULT_MODEL)
    res.pop("images", None)
    print(json.dumps(res, indent=1))
    sys.exit(0 if res["ok"] else 1)
