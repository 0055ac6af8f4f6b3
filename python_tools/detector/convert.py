"""Convert a TFJS graph model to ONNX without TensorFlow: op for op with onnx.helper.

    python convert.py MODEL.json OUT.onnx

How:
1. tfjs.load reads the GraphDef JSON and the weights (float16-quantized weights widened).
2. Nodes whose inputs are all constants are evaluated here with numpy (constant folding:
   the SparseToDense/AddV2 chains onnx-tf left to build reshape targets, casts, ...).
3. Every other node becomes ONNX nodes with TF's semantics. TF's Conv2D, MaxPool and
   ResizeBilinear are NHWC (data_format) where ONNX's Conv/MaxPool/Resize are NCHW, so they
   are wrapped in Transposes (NHWC -> NCHW -> op -> NHWC); a Conv2D followed by an Add of
   a per-channel constant takes it as its bias. Static shapes are tracked along the way
   (groups, Resize sizes, Reshape targets without -1).
4. Peephole passes: consecutive Transposes are composed and identity ones dropped (the model
   came from ONNX through onnx-tf, so its NCHW<->NHWC transposes around every convolution
   cancel with ours), a Pad of zeros before a Conv and a Pad of -inf before a MaxPool
   become the op's own pads, dead nodes are removed.
Supported ops: Const, Placeholder, Identity, Transpose, Add, AddV2, BiasAdd, Sub, Mul,
Conv2D, Pad, PadV2, MaxPool, LeakyRelu, Relu, Sigmoid, ConcatV2, Reshape, SplitV,
ResizeBilinear, SparseToDense (constant only), Cast (constant only).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tfjs  # noqa: E402

OPSET = 13
TO_NCHW = [0, 3, 1, 2]
TO_NHWC = [0, 2, 3, 1]


class _Builder:
    def __init__(self, nodes, weights):
        self.nodes = tfjs.topological(nodes)
        self.const = {}  # tensor name -> numpy value (folded)
        self.shape = {}  # tensor name -> static shape
        self.onnx_nodes = []
        self.initializers = {}
        self.inputs = []
        self.weights = weights
        self.alias = {}  # TF tensor name -> ONNX tensor name (fused nodes)
        self.consumers = {}
        for n in self.nodes:
            for ref in tfjs.data_inputs(n):
                self.consumers.setdefault(self._key(ref), []).append(n)
        self.fused = set()
        self._uid = 0

    @staticmethod
    def _key(ref):
        name, index = tfjs.tensor_ref(ref)
        return f"{name}:{index}"

    def _name(self, ref):
        key = self._key(ref)
        return self.alias.get(key, key)

    def _fresh(self, hint):
        self._uid += 1
        return f"{hint}__{self._uid}"

    def _init(self, value, hint):
        name = self._fresh(hint)
        self.initializers[name] = numpy_helper.from_array(np.array(value, order="C"), name)
        return name

    def _emit(self, op, inputs, outputs, **attrs):
        self.onnx_nodes.append(helper.make_node(op, inputs, outputs, name=self._fresh(op), **attrs))

    def _tensor(self, ref):
        """ONNX name of a TF tensor; a folded constant becomes an initializer on first use."""
        key = self._key(ref)
        if key in self.const and key not in self.shape:
            value = self.const[key]
            if value.dtype == np.float64:
                value = value.astype(np.float32)
            name = self._init(value, key.replace(":", "_"))
            self.alias[key] = name
            self.shape[key] = list(value.shape)
        return self._name(ref)

    # ---- conversion ----------------------------------------------------------------------

    def run(self, outputs):
        for n in self.nodes:
            if n["name"] in self.fused:
                continue
            op = n["op"]
            ins = tfjs.data_inputs(n)
            out = f"{n['name']}:0"
            if op == "Const":
                self.const[out] = self.weights[n["name"]]
                continue
            if op == "Placeholder":
                shape = tfjs.attr(n, "shape")
                self.inputs.append(helper.make_tensor_value_info(n["name"], TensorProto.FLOAT, shape))
                self.alias[out] = n["name"]
                self.shape[out] = shape
                continue
            if all(self._key(r) in self.const for r in ins) and op in _FOLD:
                for i, value in enumerate(_FOLD[op](n, *[self.const[self._key(r)] for r in ins])):
                    self.const[f"{n['name']}:{i}"] = value
                continue
            handler = getattr(self, f"op_{op}", None)
            if handler is None:
                raise ValueError(f"{n['name']}: unsupported op {op}")
            handler(n, ins, out)
        graph_outputs = []
        for name in outputs:
            src = self._name(f"{name}:0")
            self._emit("Identity", [src], [name])
            graph_outputs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, self.shape[f"{name}:0"]))
        return graph_outputs

    def _unary(self, onnx_op, n, ins, out, **attrs):
        self._emit(onnx_op, [self._tensor(ins[0])], [out], **attrs)
        self.shape[out] = list(self.shape[self._key(ins[0])])

    def op_Identity(self, n, ins, out):
        self._unary("Identity", n, ins, out)

    def op_Sigmoid(self, n, ins, out):
        self._unary("Sigmoid", n, ins, out)

    def op_Relu(self, n, ins, out):
        self._unary("Relu", n, ins, out)

    def op_LeakyRelu(self, n, ins, out):
        self._unary("LeakyRelu", n, ins, out, alpha=tfjs.attr(n, "alpha", 0.2))

    def op_Transpose(self, n, ins, out):
        perm = [int(p) for p in self.const[self._key(ins[1])]]
        self._emit("Transpose", [self._tensor(ins[0])], [out], perm=perm)
        s = self.shape[self._key(ins[0])]
        self.shape[out] = [s[p] for p in perm]

    def _binary(self, onnx_op, n, ins, out):
        a, b = (self._tensor(r) for r in ins)
        self._emit(onnx_op, [a, b], [out])
        self.shape[out] = list(np.broadcast_shapes(tuple(self.shape[self._key(ins[0])]), tuple(self.shape[self._key(ins[1])])))

    def op_Add(self, n, ins, out):
        self._binary("Add", n, ins, out)

    op_AddV2 = op_Add
    op_BiasAdd = op_Add

    def op_Sub(self, n, ins, out):
        self._binary("Sub", n, ins, out)

    def op_Mul(self, n, ins, out):
        self._binary("Mul", n, ins, out)

    def op_ConcatV2(self, n, ins, out):
        axis = int(self.const[self._key(ins[-1])])
        shapes = [self.shape[self._key(r)] for r in ins[:-1]]
        axis = axis % len(shapes[0])
        self._emit("Concat", [self._tensor(r) for r in ins[:-1]], [out], axis=axis)
        s = list(shapes[0])
        s[axis] = sum(x[axis] for x in shapes)
        self.shape[out] = s

    def _pad(self, n, ins, out, value):
        pads = np.asarray(self.const[self._key(ins[1])], dtype=np.int64)  # [rank, 2]
        onnx_pads = np.concatenate([pads[:, 0], pads[:, 1]])
        inputs = [self._tensor(ins[0]), self._init(onnx_pads, "pads")]
        if value != 0.0:
            inputs.append(self._init(np.asarray(value, dtype=np.float32), "pad_value"))
        self._emit("Pad", inputs, [out], mode="constant")
        s = self.shape[self._key(ins[0])]
        self.shape[out] = [d + int(p[0]) + int(p[1]) for d, p in zip(s, pads)]

    def op_Pad(self, n, ins, out):
        self._pad(n, ins, out, 0.0)

    def op_PadV2(self, n, ins, out):
        self._pad(n, ins, out, float(self.const[self._key(ins[2])]))

    def op_Reshape(self, n, ins, out):
        target = [int(v) for v in self.const[self._key(ins[1])]]
        size = int(np.prod(self.shape[self._key(ins[0])]))
        if -1 in target:
            known = int(np.prod([v for v in target if v != -1]))
            target[target.index(-1)] = size // known
        if int(np.prod(target)) != size:
            raise ValueError(f"{n['name']}: cannot reshape {self.shape[self._key(ins[0])]} to {target}")
        self._emit("Reshape", [self._tensor(ins[0]), self._init(np.asarray(target, np.int64), "shape")], [out])
        self.shape[out] = target

    def op_SplitV(self, n, ins, out):
        s = self.shape[self._key(ins[0])]
        axis = int(self.const[self._key(ins[2])]) % len(s)
        sizes = [int(v) for v in self.const[self._key(ins[1])]]
        if -1 in sizes:
            sizes[sizes.index(-1)] = s[axis] - sum(v for v in sizes if v != -1)
        outs = [f"{n['name']}:{i}" for i in range(len(sizes))]
        self._emit("Split", [self._tensor(ins[0]), self._init(np.asarray(sizes, np.int64), "split")], outs, axis=axis)
        for o, size in zip(outs, sizes):
            self.shape[o] = [size if i == axis else d for i, d in enumerate(s)]

    def _nhwc(self, n, ins):
        """(ONNX NCHW tensor name, NHWC input shape): the op's data input moved to NCHW."""
        fmt = tfjs.attr(n, "data_format", "NHWC")
        src = self._tensor(ins[0])
        shape = self.shape[self._key(ins[0])]
        if fmt == "NCHW":
            return src, [shape[0], shape[2], shape[3], shape[1]], fmt
        if fmt != "NHWC":
            raise ValueError(f"{n['name']}: unsupported data_format {fmt}")
        nchw = self._fresh("nchw")
        self._emit("Transpose", [src], [nchw], perm=TO_NCHW)
        return nchw, shape, fmt

    def _finish_nhwc(self, nchw_out, out, shape_nhwc, fmt):
        if fmt == "NCHW":
            self.alias[out] = nchw_out
            self.shape[out] = [shape_nhwc[0], shape_nhwc[3], shape_nhwc[1], shape_nhwc[2]]
        else:
            self._emit("Transpose", [nchw_out], [out], perm=TO_NHWC)
            self.shape[out] = shape_nhwc

    @staticmethod
    def _spatial(n, fmt, key):
        v = tfjs.attr(n, key, [1, 1, 1, 1])
        return [v[1], v[2]] if fmt == "NHWC" else [v[2], v[3]]

    @staticmethod
    def _window(size, k, s, d, mode, explicit):
        """(output size, pad begin, pad end) of one spatial axis, TF's rules."""
        eff = (k - 1) * d + 1
        if mode == "VALID":
            return (size - eff) // s + 1, 0, 0
        if mode == "SAME":
            out = -(-size // s)
            total = max(0, (out - 1) * s + eff - size)
            return out, total // 2, total - total // 2  # the extra pixel at the end (SAME_UPPER)
        if mode == "EXPLICIT":
            b, e = explicit
            return (size + b + e - eff) // s + 1, b, e
        raise ValueError(f"unsupported padding {mode}")

    def _window_attrs(self, n, fmt, shape, ksize):
        mode = tfjs.attr(n, "padding", "VALID")
        strides = self._spatial(n, fmt, "strides")
        dil = self._spatial(n, fmt, "dilations")
        explicit = tfjs.attr(n, "explicit_paddings", []) or [0] * 8
        ex = [explicit[2:4], explicit[4:6]] if fmt == "NHWC" else [explicit[4:6], explicit[6:8]]
        dims = [self._window(shape[1 + i], ksize[i], strides[i], dil[i], mode, ex[i]) for i in range(2)]
        pads = [dims[0][1], dims[1][1], dims[0][2], dims[1][2]]
        return strides, dil, pads, [d[0] for d in dims]

    def op_Conv2D(self, n, ins, out):
        x, shape, fmt = self._nhwc(n, ins)
        w = self.const[self._key(ins[1])]  # HWIO
        kh, kw, cin, cout = w.shape
        strides, dil, pads, (oh, ow) = self._window_attrs(n, fmt, shape, [kh, kw])
        group = shape[3] // cin
        if group * cin != shape[3]:
            raise ValueError(f"{n['name']}: {shape[3]} input channels for filter {list(w.shape)}")
        inputs = [x, self._init(np.transpose(w, (3, 2, 0, 1)).astype(np.float32), "W")]
        fused_out = None
        # Take a following per-channel constant Add as the bias.
        users = self.consumers.get(out, [])
        if fmt == "NHWC" and len(users) == 1 and users[0]["op"] in ("Add", "AddV2", "BiasAdd"):
            add = users[0]
            other = [r for r in tfjs.data_inputs(add) if self._key(r) != out]
            if len(other) == 1 and self._key(other[0]) in self.const:
                b = np.asarray(self.const[self._key(other[0])])
                if b.size == cout and b.shape[-1:] == (cout,):
                    inputs.append(self._init(b.reshape(cout).astype(np.float32), "B"))
                    self.fused.add(add["name"])
                    fused_out = f"{add['name']}:0"
                    self.alias[fused_out] = out
        y = self._fresh("conv")
        self._emit("Conv", inputs, [y], kernel_shape=[kh, kw], strides=strides, dilations=dil, pads=pads, group=group)
        self._finish_nhwc(y, out, [shape[0], oh, ow, cout], fmt)
        if fused_out:
            self.shape[fused_out] = self.shape[out]

    def op_MaxPool(self, n, ins, out):
        x, shape, fmt = self._nhwc(n, ins)
        ksize = self._spatial(n, fmt, "ksize")
        strides, _, pads, (oh, ow) = self._window_attrs(n, fmt, shape, ksize)
        y = self._fresh("maxpool")
        self._emit("MaxPool", [x], [y], kernel_shape=ksize, strides=strides, pads=pads)
        self._finish_nhwc(y, out, [shape[0], oh, ow, shape[3]], fmt)

    def op_ResizeBilinear(self, n, ins, out):
        x, shape, fmt = self._nhwc(n, ins)
        oh, ow = (int(v) for v in self.const[self._key(ins[1])])
        if tfjs.attr(n, "align_corners", False):
            mode = "align_corners"
        elif tfjs.attr(n, "half_pixel_centers", False):
            mode = "half_pixel"
        else:
            mode = "asymmetric"
        sizes = self._init(np.asarray([shape[0], shape[3], oh, ow], np.int64), "sizes")
        y = self._fresh("resize")
        self._emit("Resize", [x, "", "", sizes], [y], mode="linear", coordinate_transformation_mode=mode)
        self._finish_nhwc(y, out, [shape[0], oh, ow, shape[3]], fmt)


def _sparse_to_dense(n, indices, shape, values, default):
    """TF SparseToDense: `default` everywhere, `values` at `indices` ([N] or [N, rank])."""
    shape = [int(s) for s in np.atleast_1d(shape)]
    dense = np.full(shape, default, dtype=np.asarray(default).dtype)
    idx = np.asarray(indices).reshape(-1, len(shape)) if np.size(indices) else np.zeros((0, len(shape)), np.int64)
    vals = np.broadcast_to(np.asarray(values), (len(idx),))
    for i, v in zip(idx, vals):
        dense[tuple(int(k) for k in i)] = v
    return [dense]


_FOLD = {
    "AddV2": lambda n, a, b: [np.add(a, b)],
    "Add": lambda n, a, b: [np.add(a, b)],
    "Sub": lambda n, a, b: [np.subtract(a, b)],
    "Mul": lambda n, a, b: [np.multiply(a, b)],
    "Identity": lambda n, a: [a],
    "Cast": lambda n, a: [a.astype({"DT_FLOAT": np.float32, "DT_INT32": np.int32, "DT_INT64": np.int64}[tfjs.attr(n, "DstT")])],
    "Transpose": lambda n, a, p: [np.transpose(a, [int(v) for v in p])],
    "Reshape": lambda n, a, s: [np.reshape(a, [int(v) for v in s])],
    "SparseToDense": _sparse_to_dense,
}


# ---- peephole passes over the ONNX node list -----------------------------------------------


def _optimise(nodes, inits, graph_outputs):
    changed = True
    while changed:
        changed = _compose_transposes(nodes, graph_outputs) | _fold_pads(nodes, inits) | _dead_code(nodes, graph_outputs)
    return nodes


def _producers(nodes):
    return {o: n for n in nodes for o in n.output}


def _users(nodes):
    users = {}
    for n in nodes:
        for i in n.input:
            users.setdefault(i, []).append(n)
    return users


def _perm(node):
    return list(next(a for a in node.attribute if a.name == "perm").ints)


def _rename_input(nodes, old, new):
    for n in nodes:
        for i, name in enumerate(n.input):
            if name == old:
                n.input[i] = new


def _compose_transposes(nodes, graph_outputs):
    changed = False
    prod = _producers(nodes)
    for n in list(nodes):
        if n.op_type != "Transpose":
            continue
        src = prod.get(n.input[0])
        if src is not None and src.op_type == "Transpose":
            inner, outer = _perm(src), _perm(n)
            composed = [inner[p] for p in outer]
            n.input[0] = src.input[0]
            del n.attribute[:]
            n.attribute.extend([helper.make_attribute("perm", composed)])
            changed = True
        if _perm(n) == list(range(len(_perm(n)))) and n.output[0] not in graph_outputs:
            _rename_input(nodes, n.output[0], n.input[0])
            nodes.remove(n)
            changed = True
            prod = _producers(nodes)
    return changed


def _fold_pads(nodes, inits):
    """Pad(constant) on H, W only, feeding Conv (zeros) or MaxPool (-inf) alone: the op's pads."""
    changed = False
    prod, users = _producers(nodes), _users(nodes)
    for n in list(nodes):
        if n.op_type not in ("Conv", "MaxPool"):
            continue
        pad = prod.get(n.input[0])
        if pad is None or pad.op_type != "Pad" or len(users.get(pad.output[0], [])) != 1:
            continue
        pads = numpy_helper.to_array(inits[pad.input[1]])
        value = float(numpy_helper.to_array(inits[pad.input[2]])) if len(pad.input) > 2 and pad.input[2] else 0.0
        want = 0.0 if n.op_type == "Conv" else -np.inf
        if value != want or pads[[0, 1, 4, 5]].any() or (pads < 0).any():
            continue
        attr = next(a for a in n.attribute if a.name == "pads")
        old = list(attr.ints)
        new = [old[0] + int(pads[2]), old[1] + int(pads[3]), old[2] + int(pads[6]), old[3] + int(pads[7])]
        del attr.ints[:]
        attr.ints.extend(new)
        n.input[0] = pad.input[0]
        nodes.remove(pad)
        changed = True
        prod, users = _producers(nodes), _users(nodes)
    return changed


def _dead_code(nodes, graph_outputs):
    live = set(graph_outputs)
    keep = []
    for n in reversed(nodes):
        if any(o in live for o in n.output):
            keep.append(n)
            live.update(i for i in n.input if i)
    keep.reverse()
    changed = len(keep) != len(nodes)
    nodes[:] = keep
    return changed


def convert(model_json, out_path=None):
    """The ONNX ModelProto of the TFJS graph model at model_json (written to out_path if
    given). Graph input and outputs keep the TFJS signature's names (without ':0')."""
    nodes, weights, signature = tfjs.load(model_json)
    outputs = sorted((k.split(":")[0] for k in signature.get("outputs", {})), key=_natural)
    if not outputs:
        raise ValueError(f"{model_json}: the signature names no outputs")
    b = _Builder(nodes, weights)
    graph_outputs = b.run(outputs)
    onnx_nodes = _optimise(b.onnx_nodes, b.initializers, set(outputs))
    used = {i for n in onnx_nodes for i in n.input}
    inits = [t for name, t in b.initializers.items() if name in used]
    graph = helper.make_graph(onnx_nodes, "nanodet", b.inputs, graph_outputs, inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)], producer_name="harnessvln-tfjs2onnx")
    model.ir_version = 8
    model.doc_string = f"converted from {os.path.basename(model_json)} (sha256 {_sha256(model_json)})"
    onnx.checker.check_model(model, full_check=True)
    if out_path:
        tmp = out_path + ".tmp"
        onnx.save(model, tmp)
        os.replace(tmp, out_path)
    return model


def _natural(name):
    head, _, tail = name.partition("_")
    return (head, int(tail) if tail.isdigit() else -1)


def _sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model_json")
    ap.add_argument("out_onnx")
    args = ap.parse_args(argv)
    model = convert(args.model_json, args.out_onnx)
    ops = {}
    for n in model.graph.node:
        ops[n.op_type] = ops.get(n.op_type, 0) + 1
    print(f"convert: wrote {args.out_onnx}: {len(model.graph.node)} nodes {dict(sorted(ops.items()))}")


if __name__ == "__main__":
    main()
