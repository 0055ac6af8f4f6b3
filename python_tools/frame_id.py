"""A frame's identity: a 64-bit digest of its depth buffer.

Shared by the world, which remembers where each frame was taken (the camera pose a real
robot stamps on its images), and the sensor models, whose view-dependent errors and depth
noise are functions of the frame, so reading the same frame twice gives the same answer.
"""

from __future__ import annotations

import zlib

import numpy as np


def frame_key(depth):
    """Digest of a depth buffer (bytes, or an array of little-endian float32)."""
    if isinstance(depth, np.ndarray):
        depth = np.ascontiguousarray(depth, dtype="<f4").tobytes()
    data = memoryview(depth)
    return (zlib.crc32(data) << 32) | zlib.adler32(data)
