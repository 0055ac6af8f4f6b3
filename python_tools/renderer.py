"""Which pybullet renderer draws a frame, and how the two are made to sample the same rays.

TinyRenderer (CPU, always there) samples a pixel at its integer corner, with rows counted
from the bottom of the viewport. OpenGL through the EGL plugin that ships inside the pybullet
wheel (Mesa's llvmpipe when there is no GPU) samples pixel centres. `projection_shift` moves
the frustum by a fraction of a pixel so that every frame, whichever renderer draws it and at
whatever size, samples the rays of the full-size TinyRenderer frame: pixel (i, j) of a frame
reduced by `scale` is the ray of full-size pixel (scale * i, scale * j). Measured on a val
house, this makes reduced TinyRenderer depth equal to every scale-th full-size pixel (within
float rounding), and EGL depth and segmentation agree with TinyRenderer's on every pixel but
a few on silhouette edges.

The EGL plugin must be loaded into a client before any body is created: loaded afterwards it
draws nothing and its segmentation buffer is all -1.
"""

from __future__ import annotations

import contextlib
import os
import pkgutil
import sys
import tempfile

import numpy as np
import pybullet as p

RENDERERS = ("auto", "tiny", "egl")

# Self-check tolerances (the equivalence the harness relies on).
DEPTH_TOLERANCE_M = 0.01
MIN_AGREEMENT = 0.99
# Colour (textured meshes): the two shade a face differently (up to ~15 % in brightness) and
# TinyRenderer samples a texture at the nearest texel where OpenGL blends four, so colours are
# compared as chromaticity (r, g, b) / (r + g + b), on the pixels both give to the same body.
# Texels smaller than a pixel agree; where one spans many pixels (a tiny texture up close) the
# blend along its edges does not, hence the lower share.
CHROMA_TOLERANCE = 0.05
MIN_COLOUR_AGREEMENT = 0.95


def projection_shift(width, height, scale, gl):
    """Off-centre terms (NDC) added to the projection matrix's [8] and [9] entries, for a
    frame of (width / scale) x (height / scale) pixels of a full-size width x height camera."""
    dx = -scale / width if gl else 0.0
    dy = 2.0 * (scale - 1) / height - (scale / height if gl else 0.0)
    return dx, dy


def plugin_path():
    """The EGL renderer plugin inside the installed pybullet wheel, or None."""
    loader = pkgutil.get_loader("eglRenderer")
    if loader is None:
        return None
    path = getattr(loader, "get_filename", lambda: None)()
    return path if path and os.path.exists(path) else None


@contextlib.contextmanager
def captured_c_output():
    """Send what C code prints to stdout/stderr into a temporary file (the plugin prints
    its GL strings, which would corrupt a command's JSON on stdout). Yields a function that
    returns the captured text."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    sink = tempfile.TemporaryFile(mode="w+b")
    libc = _libc()
    try:
        os.dup2(sink.fileno(), 1)
        os.dup2(sink.fileno(), 2)

        def text():
            if libc is not None:
                libc.fflush(None)
            sink.seek(0)
            return sink.read().decode("utf-8", "replace")

        yield text
    finally:
        if libc is not None:
            libc.fflush(None)
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in saved:
            os.close(fd)
        sink.close()


def _libc():
    try:
        import ctypes

        return ctypes.CDLL(None)
    except OSError:
        return None


def load_egl(client):
    """Load the EGL plugin into `client` (which must not have bodies yet). Returns
    (ok, detail): the GL renderer string on success, what went wrong otherwise."""
    path = plugin_path()
    if path is None:
        return False, "the pybullet wheel has no eglRenderer plugin"
    with captured_c_output() as output:
        plugin = p.loadPlugin(path, "_eglRendererPlugin", physicsClientId=client)
        said = output()
    if plugin < 0:
        last = [line for line in said.splitlines() if line.strip()][-1:] or ["no message"]
        return False, f"the EGL plugin did not load ({last[0].strip()}); is libegl1 + Mesa installed?"
    gl = next((line.split("=", 1)[1].strip() for line in said.splitlines() if line.startswith("GL_RENDERER=")), "an unknown GL renderer")
    return True, gl


def disconnect_quietly(client):
    with captured_c_output():
        p.disconnect(physicsClientId=client)


def agreement(tiny, egl, depth_max_m):
    """(depth share, segmentation share) of two (depth, seg) frames of the same view: depth
    within DEPTH_TOLERANCE_M on the pixels where TinyRenderer has a return, equal ids on all."""
    (dt, st), (de, se) = tiny, egl
    valid = dt < np.float32(depth_max_m) - np.float32(1e-3)
    depth_ok = float((np.abs(dt[valid] - de[valid]) <= DEPTH_TOLERANCE_M).mean()) if valid.any() else 1.0
    return depth_ok, float((st == se).mean())


def colour_agreement(tiny_rgb, egl_rgb, same_body):
    """Share of the `same_body` pixels (a boolean mask: both frames see the same body there)
    whose chromaticity differs by at most CHROMA_TOLERANCE in every channel."""
    if not same_body.any():
        return 1.0

    def chroma(rgb):
        x = np.asarray(rgb, dtype=np.float32)[same_body]
        return x / np.maximum(x.sum(axis=1, keepdims=True), np.float32(1.0))

    return float((np.abs(chroma(tiny_rgb) - chroma(egl_rgb)).max(axis=1) <= CHROMA_TOLERANCE).mean())


# Colour on textured models (furniture/render_check.py). The renderers light differently
# (TinyRenderer's fixed ambient/diffuse/specular mix; the EGL plugin's shader with shadow
# mapping) and filter textures differently (nearest texel vs OpenGL filtering), so colours
# are compared after matching the model's overall brightness, per pixel within
# RGB_TOLERANCE (of 255) on MIN_RGB_AGREEMENT of its pixels, and the texture pattern must
# line up: luminance correlation at least MIN_RGB_CORRELATION (a flat colour, a missing or
# shifted texture fails it).
RGB_TOLERANCE = 32
MIN_RGB_AGREEMENT = 0.9
MIN_RGB_CORRELATION = 0.8


def rgb_agreement(tiny_rgb, egl_rgb, mask):
    """(share of `mask` pixels whose colours agree within RGB_TOLERANCE after brightness
    matching, luminance correlation over the mask) of two RGB frames of the same view."""
    if not mask.any():
        return 0.0, 0.0
    a = tiny_rgb[mask].astype(np.float64)
    b = egl_rgb[mask].astype(np.float64)
    gain = a.mean() / max(1e-6, b.mean())
    b = np.clip(b * gain, 0.0, 255.0)
    close = float((np.abs(a - b).max(axis=1) <= RGB_TOLERANCE).mean())
    la, lb = a.mean(axis=1), b.mean(axis=1)
    if la.std() < 1e-6 or lb.std() < 1e-6:
        corr = 1.0 if np.allclose(la, lb, atol=RGB_TOLERANCE) else 0.0
    else:
        corr = float(np.corrcoef(la, lb)[0, 1])
    return close, corr
