"""Decode a World.render() dict into numpy arrays (tests only)."""

import math

import numpy as np


def decode(frame):
    h, w = frame["height"], frame["width"]
    rgb = np.frombuffer(frame["rgb"], dtype=np.uint8).reshape(h, w, 3)
    depth = np.frombuffer(frame["depth"], dtype="<f4").reshape(h, w)
    seg = np.frombuffer(frame["seg"], dtype="<i4").reshape(h, w)
    return rgb, depth, seg


def intrinsics(width=640, height=480, hfov_deg=79.0):
    """The ARCH.md pinhole model: fx = fy = (W/2)/tan(HFOV/2), principal point at the centre."""
    f = (width / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)
    return f, width / 2.0, height / 2.0
