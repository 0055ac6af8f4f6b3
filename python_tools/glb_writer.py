"""A minimal glTF 2.0 binary (.glb) writer for scenes built in code: textured quads and boxes,
z-up positions as given (a scenario opening the file says `up: z`). The mesh-texture tests and
the docs' textured-scene frame build their scenes with it; no imaging library is needed, since
images go in as encoded PNG or JPEG bytes."""

import json
import struct

import numpy as np


def quad(a, b, c, d):
    """Two triangles of the quad a b c d (counter-clockwise seen from its front), with UVs
    (u left to right, v top to bottom as glTF has them, a the bottom-left corner)."""
    return [a, b, c, d], [[0, 1], [1, 1], [1, 0], [0, 0]], [[0, 1, 2], [0, 2, 3]]


def box_faces(lo, hi):
    """{name: quad} of the six faces of an axis-aligned box, each seen from outside, z up."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    return {
        "-x": quad([x0, y1, z0], [x0, y0, z0], [x0, y0, z1], [x0, y1, z1]),
        "+x": quad([x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]),
        "-y": quad([x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]),
        "+y": quad([x1, y1, z0], [x0, y1, z0], [x0, y1, z1], [x1, y1, z1]),
        "-z": quad([x0, y1, z0], [x1, y1, z0], [x1, y0, z0], [x0, y0, z0]),
        "+z": quad([x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]),
    }


def merge(quads):
    vs, uvs, fs = [], [], []
    for v, uv, f in quads:
        fs += [[i + len(vs) for i in tri] for tri in f]
        vs += v
        uvs += uv
    return vs, uvs, fs


class Glb:
    """A minimal glTF 2.0 binary writer: z-up positions as given (the scenario says up: z)."""

    def __init__(self):
        self.tree = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [],
                     "materials": [], "textures": [], "images": [], "samplers": [{}], "accessors": [], "bufferViews": [],
                     "buffers": [{"byteLength": 0}]}
        self.blob = bytearray()

    def view(self, data):
        while len(self.blob) % 4:
            self.blob.append(0)
        self.tree["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)})
        self.blob += data
        return len(self.tree["bufferViews"]) - 1

    def accessor(self, array, kind, component):
        array = np.ascontiguousarray(array)
        acc = {"bufferView": self.view(array.tobytes()), "componentType": component, "count": len(array), "type": kind}
        if kind == "VEC3":
            acc["min"], acc["max"] = array.min(axis=0).tolist(), array.max(axis=0).tolist()
        self.tree["accessors"].append(acc)
        return len(self.tree["accessors"]) - 1

    def image(self, data, mime):
        self.tree["images"].append({"bufferView": self.view(data), "mimeType": mime})
        return len(self.tree["images"]) - 1

    def material(self, rgba=(1, 1, 1, 1), image=None, basis=False):
        mat = {"pbrMetallicRoughness": {"baseColorFactor": list(rgba), "metallicFactor": 0.0}}
        if image is not None:
            texture = {"sampler": 0, "extensions": {"KHR_texture_basisu": {"source": image}}} if basis else {"sampler": 0, "source": image}
            self.tree["textures"].append(texture)
            mat["pbrMetallicRoughness"]["baseColorTexture"] = {"index": len(self.tree["textures"]) - 1}
        self.tree["materials"].append(mat)
        return len(self.tree["materials"]) - 1

    def node(self, name, primitives):
        """primitives: [((vertices, uvs, faces), material)]."""
        prims = []
        for (v, uv, f), material in primitives:
            prims.append({
                "attributes": {"POSITION": self.accessor(np.asarray(v, np.float32), "VEC3", 5126),
                               "TEXCOORD_0": self.accessor(np.asarray(uv, np.float32), "VEC2", 5126)},
                "indices": self.accessor(np.asarray(f, np.uint32).ravel(), "SCALAR", 5125),
                "material": material,
            })
        self.tree["meshes"].append({"name": name, "primitives": prims})
        self.tree["nodes"].append({"name": name, "mesh": len(self.tree["meshes"]) - 1})
        self.tree["scenes"][0]["nodes"].append(len(self.tree["nodes"]) - 1)

    def write(self, path, extensions=()):
        if extensions:
            self.tree["extensionsUsed"] = list(extensions)
        while len(self.blob) % 4:
            self.blob.append(0)
        self.tree["buffers"][0]["byteLength"] = len(self.blob)
        text = json.dumps(self.tree).encode()
        text += b" " * (-len(text) % 4)
        body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(self.blob), 0x004E4942) + bytes(self.blob)
        with open(path, "wb") as f:
            f.write(b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)
