"""Read a TensorFlow.js graph model (model.json + weight shards) without TensorFlow.

A TFJS graph model is a TF GraphDef written as JSON (`modelTopology.node`: name, op, input,
attr) plus a `weightsManifest`: groups of shard files whose bytes are the listed weights
laid end to end, in manifest order. A weight is stored in its `dtype` unless it carries a
`quantization` entry, in which case it is stored in `quantization.dtype` and is restored to
`dtype` here:
- float16: IEEE half precision, widened to float32 (exact);
- uint8 / uint16 with `scale` and `min`: value = q * scale + min (affine quantization);
- uint8 / uint16 with `scale` and no `min`... is not used by TFJS converters and is refused.
"""

from __future__ import annotations

import base64
import json
import os

import numpy as np

_DTYPES = {"float32": np.float32, "int32": np.int32, "bool": np.bool_, "uint8": np.uint8, "uint16": np.uint16, "float16": np.float16}


def _decode_weight(spec, buf, offset):
    """(array, bytes used) of one manifest entry read from buf at offset."""
    shape = [int(s) for s in spec["shape"]]
    count = int(np.prod(shape)) if shape else 1
    quant = spec.get("quantization")
    stored = quant["dtype"] if quant else spec["dtype"]
    if stored not in _DTYPES:
        raise ValueError(f"{spec['name']}: unsupported weight dtype {stored!r}")
    raw_type = np.dtype(_DTYPES[stored])
    nbytes = count * raw_type.itemsize
    if offset + nbytes > len(buf):
        raise ValueError(f"{spec['name']}: weights file too short ({len(buf)} bytes, need {offset + nbytes})")
    raw = np.frombuffer(buf, dtype=raw_type.newbyteorder("<"), count=count, offset=offset)
    if quant:
        target = _DTYPES[spec["dtype"]]
        if stored == "float16":
            value = raw.astype(target)
        elif "scale" in quant and "min" in quant:
            value = (raw.astype(np.float64) * float(quant["scale"]) + float(quant["min"])).astype(target)
        else:
            raise ValueError(f"{spec['name']}: unsupported quantization {quant!r}")
    else:
        value = raw.astype(raw_type.newbyteorder("="))
    return value.reshape(shape), nbytes


def load(model_json):
    """(nodes, weights, signature) of the graph model at `model_json` (its shards beside it).

    nodes: the GraphDef's nodes (dicts as in the JSON); weights: {const name: ndarray}."""
    with open(model_json, encoding="utf-8") as f:
        model = json.load(f)
    if model.get("format") != "graph-model":
        raise ValueError(f"{model_json}: not a TFJS graph model (format {model.get('format')!r})")
    base = os.path.dirname(os.path.abspath(model_json))
    weights = {}
    for group in model["weightsManifest"]:
        buf = b"".join(open(os.path.join(base, p), "rb").read() for p in group["paths"])
        offset = 0
        for spec in group["weights"]:
            weights[spec["name"]], used = _decode_weight(spec, buf, offset)
            offset += used
        if offset != len(buf):
            raise ValueError(f"{group['paths']}: {len(buf) - offset} trailing bytes after the manifest's weights")
    return model["modelTopology"]["node"], weights, model.get("signature", {})


def attr(node, key, default=None):
    """A node attribute as a plain Python value (string, int, float, bool, list of ints)."""
    a = node.get("attr", {}).get(key)
    if a is None:
        return default
    if "s" in a:
        return base64.b64decode(a["s"]).decode()
    if "i" in a:
        return int(a["i"])
    if "f" in a:
        return float(a["f"])
    if "b" in a:
        return bool(a["b"])
    if "list" in a:
        lst = a["list"]
        if "i" in lst:
            return [int(v) for v in lst["i"]]
        if "f" in lst:
            return [float(v) for v in lst["f"]]
        return []
    if "shape" in a:
        return [int(d.get("size", -1)) for d in a["shape"].get("dim", [])]
    if "type" in a:
        return a["type"]
    return default


def tensor_ref(ref):
    """(node name, output index) of a GraphDef input reference ("name", "name:1")."""
    name, _, index = ref.partition(":")
    return name, int(index) if index else 0


def data_inputs(node):
    """The node's data inputs (control inputs, "^name", dropped)."""
    return [r for r in node.get("input", []) if not r.startswith("^")]


def topological(nodes):
    """The nodes in an order where every node follows its inputs."""
    by_name = {n["name"]: n for n in nodes}
    done, order = set(), []
    for root in nodes:
        stack = [(root["name"], False)]
        while stack:
            name, expanded = stack.pop()
            if name in done:
                continue
            if expanded:
                done.add(name)
                order.append(by_name[name])
                continue
            stack.append((name, True))
            for ref in data_inputs(by_name[name]):
                dep = tensor_ref(ref)[0]
                if dep not in done:
                    if dep not in by_name:
                        raise ValueError(f"{name}: input {ref!r} is not a node of the graph")
                    stack.append((dep, False))
    return order
