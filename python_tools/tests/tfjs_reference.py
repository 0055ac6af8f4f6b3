"""A slow numpy interpreter of a TFJS graph model, written from TensorFlow's op definitions
(NHWC Conv2D/MaxPool, TF's ResizeBilinear coordinate rules, SparseToDense, ...) in
float64. It shares nothing with detector/convert.py but the weight reader (tfjs.load), so
the converted ONNX model matching it is evidence the conversion keeps TF's semantics."""

from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "detector"))
import tfjs  # noqa: E402


def _window_pads(size, k, s, d, mode, explicit=(0, 0)):
    eff = (k - 1) * d + 1
    if mode == "VALID":
        return 0, 0
    if mode == "EXPLICIT":
        return explicit
    out = -(-size // s)  # SAME
    total = max(0, (out - 1) * s + eff - size)
    return total // 2, total - total // 2


def _to_nhwc(x, fmt):
    return x if fmt == "NHWC" else np.transpose(x, (0, 2, 3, 1))


def _from_nhwc(x, fmt):
    return x if fmt == "NHWC" else np.transpose(x, (0, 3, 1, 2))


def _hw(values, fmt):
    return (values[1], values[2]) if fmt == "NHWC" else (values[2], values[3])


def conv2d(node, x, w):
    fmt = tfjs.attr(node, "data_format", "NHWC")
    x = _to_nhwc(x, fmt)
    sh, sw = _hw(tfjs.attr(node, "strides", [1, 1, 1, 1]), fmt)
    dh, dw = _hw(tfjs.attr(node, "dilations", [1, 1, 1, 1]), fmt)
    mode = tfjs.attr(node, "padding")
    ex = tfjs.attr(node, "explicit_paddings", []) or [0] * 8
    exh, exw = (ex[2:4], ex[4:6]) if fmt == "NHWC" else (ex[4:6], ex[6:8])
    kh, kw, cin, cout = w.shape
    n, h, wd, c = x.shape
    ph = _window_pads(h, kh, sh, dh, mode, exh)
    pw = _window_pads(wd, kw, sw, dw, mode, exw)
    xp = np.pad(x, ((0, 0), ph, pw, (0, 0)))
    oh = (xp.shape[1] - (kh - 1) * dh - 1) // sh + 1
    ow = (xp.shape[2] - (kw - 1) * dw - 1) // sw + 1
    groups = c // cin
    out = np.zeros((n, oh, ow, cout))
    per = cout // groups
    for g in range(groups):
        xs = xp[..., g * cin : (g + 1) * cin]
        for i in range(kh):
            for j in range(kw):
                patch = xs[:, i * dh : i * dh + (oh - 1) * sh + 1 : sh, j * dw : j * dw + (ow - 1) * sw + 1 : sw, :]
                out[..., g * per : (g + 1) * per] += patch @ w[i, j, :, g * per : (g + 1) * per]
    return _from_nhwc(out, fmt)


def max_pool(node, x):
    fmt = tfjs.attr(node, "data_format", "NHWC")
    x = _to_nhwc(x, fmt)
    kh, kw = _hw(tfjs.attr(node, "ksize"), fmt)
    sh, sw = _hw(tfjs.attr(node, "strides"), fmt)
    mode = tfjs.attr(node, "padding")
    ph = _window_pads(x.shape[1], kh, sh, 1, mode)
    pw = _window_pads(x.shape[2], kw, sw, 1, mode)
    xp = np.pad(x, ((0, 0), ph, pw, (0, 0)), constant_values=-np.inf)
    oh = (xp.shape[1] - kh) // sh + 1
    ow = (xp.shape[2] - kw) // sw + 1
    out = np.full((x.shape[0], oh, ow, x.shape[3]), -np.inf)
    for i in range(kh):
        for j in range(kw):
            out = np.maximum(out, xp[:, i : i + (oh - 1) * sh + 1 : sh, j : j + (ow - 1) * sw + 1 : sw, :])
    return _from_nhwc(out, fmt)


def _resize_axis(in_size, out_size, align_corners, half_pixel):
    """TF's resize_bilinear sampling of one axis: (lower index, upper index, weight of upper)."""
    if align_corners and out_size > 1:
        scale = (in_size - 1) / (out_size - 1)
    else:
        scale = in_size / out_size
    out = np.arange(out_size, dtype=np.float64)
    src = (out + 0.5) * scale - 0.5 if half_pixel else out * scale
    floor = np.floor(src)
    lower = np.maximum(floor, 0).astype(int)
    upper = np.minimum(np.ceil(src), in_size - 1).astype(int)
    return lower, upper, src - floor


def resize_bilinear(node, x, size):
    align = tfjs.attr(node, "align_corners", False)
    half = tfjs.attr(node, "half_pixel_centers", False)
    oh, ow = (int(v) for v in size)
    y0, y1, fy = _resize_axis(x.shape[1], oh, align, half)
    x0, x1, fx = _resize_axis(x.shape[2], ow, align, half)
    fy, fx = fy[None, :, None, None], fx[None, None, :, None]
    top = x[:, y0][:, :, x0] * (1 - fx) + x[:, y0][:, :, x1] * fx
    bottom = x[:, y1][:, :, x0] * (1 - fx) + x[:, y1][:, :, x1] * fx
    return top * (1 - fy) + bottom * fy


def _pad(x, paddings, value=0.0):
    return np.pad(x, [(int(a), int(b)) for a, b in np.asarray(paddings)], constant_values=value)


def _reshape(x, shape):
    return x.reshape([int(v) for v in shape])


def _split_v(x, sizes, axis):
    axis = int(axis) % x.ndim
    sizes = [int(v) for v in sizes]
    if -1 in sizes:
        sizes[sizes.index(-1)] = x.shape[axis] - sum(v for v in sizes if v != -1)
    return np.split(x, np.cumsum(sizes)[:-1], axis=axis)


def _sparse_to_dense(indices, shape, values, default):
    shape = [int(v) for v in np.atleast_1d(shape)]
    dense = np.full(shape, default)
    for k, idx in enumerate(np.asarray(indices).reshape(-1, len(shape)) if np.size(indices) else []):
        dense[tuple(int(i) for i in idx)] = np.asarray(values).reshape(-1)[k] if np.size(values) > 1 else values
    return dense


def run(model_json, feeds, outputs=None):
    """{output name: float64 array} of the graph on feeds ({placeholder name: array})."""
    nodes, weights, signature = tfjs.load(model_json)
    outputs = outputs or [k.split(":")[0] for k in signature["outputs"]]
    values = {}

    def get(ref):
        name, index = tfjs.tensor_ref(ref)
        return values[name][index]

    for node in tfjs.topological(nodes):
        op, name = node["op"], node["name"]
        args = [get(r) for r in tfjs.data_inputs(node)]
        if op == "Const":
            out = [weights[name].astype(np.float64) if weights[name].dtype == np.float32 else weights[name]]
        elif op == "Placeholder":
            out = [np.asarray(feeds[name], dtype=np.float64)]
        elif op in ("Identity", "Cast"):
            out = [args[0]]
        elif op in ("Add", "AddV2", "BiasAdd"):
            out = [args[0] + args[1]]
        elif op == "Sub":
            out = [args[0] - args[1]]
        elif op == "Mul":
            out = [args[0] * args[1]]
        elif op == "Transpose":
            out = [np.transpose(args[0], [int(p) for p in args[1]])]
        elif op == "Conv2D":
            out = [conv2d(node, *args)]
        elif op == "MaxPool":
            out = [max_pool(node, *args)]
        elif op == "Pad":
            out = [_pad(*args)]
        elif op == "PadV2":
            out = [_pad(args[0], args[1], float(args[2]))]
        elif op == "LeakyRelu":
            alpha = tfjs.attr(node, "alpha", 0.2)
            out = [np.where(args[0] > 0, args[0], alpha * args[0])]
        elif op == "Relu":
            out = [np.maximum(args[0], 0)]
        elif op == "Sigmoid":
            out = [1.0 / (1.0 + np.exp(-args[0]))]
        elif op == "ConcatV2":
            out = [np.concatenate(args[:-1], axis=int(args[-1]))]
        elif op == "Reshape":
            out = [_reshape(*args)]
        elif op == "SplitV":
            out = _split_v(*args)
        elif op == "ResizeBilinear":
            out = [resize_bilinear(node, *args)]
        elif op == "SparseToDense":
            out = [_sparse_to_dense(*args)]
        else:
            raise ValueError(f"{name}: the reference interpreter has no op {op}")
        values[name] = out
    return {k: values[k][0] for k in outputs}
