"""Base-colour textures of a glTF scene (.glb/.gltf), for mesh_scene.py.

glTF keeps a material's base colour as `pbrMetallicRoughness.baseColorTexture` (an index into
`textures`, whose `source` is an image: PNG or JPEG, in a buffer view or behind a URI) times
`baseColorFactor`. HM3D and other compressed scans store the image as Basis Universal in a
KTX2 file instead, named by the texture's `KHR_texture_basisu` extension; those need a
transcoder (the `opengl_basisu` wheel), and without one the scene renders in base colours.

`texture_status(path)` says which, reading the glTF JSON only (cheap enough for `doctor`).
`material_textures(path)` decodes the textures of the materials to RGB images with the
factor multiplied in (8-bit, as pybullet draws texels: no colour management, the same way the
untextured scene uses the factor as its colour). `tagged_scene_bytes(path)` is the file with
every material renamed to its index, so the meshes trimesh reads can be matched to them.
"""

from __future__ import annotations

import base64
import importlib.util
import json
import os
import struct
import urllib.parse

import numpy as np

GLB_MAGIC = b"glTF"
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
KTX2_MAGIC = b"\xabKTX 20\xbb\r\n\x1a\n"
BASIS_MAGIC = b"sB"
BASISU_EXTENSION = "KHR_texture_basisu"
TRANSCODER = "opengl_basisu"
# Materials are renamed to this prefix + their index before trimesh reads the file.
TAG = "hvln-material-"


def transcoder_available():
    """Whether the Basis Universal transcoder wheel is importable (does not import it)."""
    return importlib.util.find_spec(TRANSCODER) is not None


def _read_glb(path, with_bin):
    """(json dict, BIN chunk bytes or None) of a .glb; only the JSON chunk when not with_bin."""
    with open(path, "rb") as f:
        head = f.read(12)
        if len(head) < 12 or head[:4] != GLB_MAGIC:
            raise ValueError(f"{path} is not a binary glTF (no glTF header)")
        length, kind = struct.unpack("<II", f.read(8))
        if kind != CHUNK_JSON:
            raise ValueError(f"{path}: the first glb chunk is not JSON")
        tree = json.loads(f.read(length).decode("utf-8"))
        binary = None
        if with_bin:
            more = f.read(8)
            if len(more) == 8:
                length, kind = struct.unpack("<II", more)
                if kind == CHUNK_BIN:
                    binary = f.read(length)
    return tree, binary


def read_gltf(path, with_bin=True):
    """(json dict, glb BIN bytes or None) of a .glb or .gltf."""
    if path.lower().endswith(".glb"):
        return _read_glb(path, with_bin)
    with open(path, "rb") as f:
        return json.loads(f.read().decode("utf-8")), None


def _base_texture(tree, material):
    """(texture dict, texCoord) of a material's base-colour texture, or (None, None)."""
    ref = (material.get("pbrMetallicRoughness") or {}).get("baseColorTexture")
    textures = tree.get("textures") or []
    if not isinstance(ref, dict) or not isinstance(ref.get("index"), int) or not 0 <= ref["index"] < len(textures):
        return None, None
    return textures[ref["index"]], int(ref.get("texCoord", 0))


def _sources(texture):
    """(plain image index or None, Basis image index or None) of a texture."""
    plain = texture.get("source")
    basis = ((texture.get("extensions") or {}).get(BASISU_EXTENSION) or {}).get("source")
    return (plain if isinstance(plain, int) else None), (basis if isinstance(basis, int) else None)


def texture_status(path):
    """{"textured", "untextured_reason", "textures", "basis"} of a scene file, from its glTF
    JSON only. `textures` counts the materials' base-colour textures, `basis` those stored only
    as Basis Universal / KTX2. `textured` is whether any of them will be drawn."""
    status = {"textured": False, "untextured_reason": None, "textures": 0, "basis": 0}
    if not path.lower().endswith((".glb", ".gltf")):
        status["untextured_reason"] = f"{os.path.basename(path)} is not glTF: only glTF base-colour textures are read"
        return status
    try:
        tree, _ = read_gltf(path, with_bin=False)
    except (OSError, ValueError, UnicodeDecodeError, struct.error) as err:
        status["untextured_reason"] = f"cannot read the glTF JSON of {path}: {err}"
        return status
    used = set()
    basis_only = 0
    for material in tree.get("materials") or []:
        texture, _ = _base_texture(tree, material)
        if texture is None or id(texture) in used:
            continue
        used.add(id(texture))
        plain, basis = _sources(texture)
        if plain is not None and _image_is_basis(tree, plain):
            plain, basis = None, plain  # a KTX2 image named as the plain source
        if plain is None and basis is not None:
            basis_only += 1
    status["textures"], status["basis"] = len(used), basis_only
    drawable = len(used) - (0 if transcoder_available() else basis_only)
    status["textured"] = drawable > 0
    if not used:
        status["untextured_reason"] = "its materials have no base-colour textures"
    elif basis_only and not transcoder_available():
        which = "its" if basis_only == len(used) else f"{basis_only} of its {len(used)}"
        status["untextured_reason"] = (
            f"{which} base-colour textures are Basis Universal / KTX2 ({BASISU_EXTENSION}) and no "
            f"transcoder is installed (pip install {TRANSCODER}): those materials render in their base colour"
        )
    return status


def _image_is_basis(tree, index):
    images = tree.get("images") or []
    if not 0 <= index < len(images):
        return False
    image = images[index]
    uri = image.get("uri") or ""
    return image.get("mimeType") == "image/ktx2" or uri.lower().endswith((".ktx2", ".basis"))


def _buffer(tree, binary, path, index, cache):
    if index in cache:
        return cache[index]
    buf = (tree.get("buffers") or [])[index]
    uri = buf.get("uri")
    if uri is None:
        data = binary or b""
    else:
        data = _uri_bytes(uri, path)
    cache[index] = data
    return data


def _uri_bytes(uri, path):
    if uri.startswith("data:"):
        return base64.b64decode(uri.split(",", 1)[1])
    with open(os.path.join(os.path.dirname(path), urllib.parse.unquote(uri)), "rb") as f:
        return f.read()


def _image_bytes(tree, binary, path, index, buffers):
    image = (tree.get("images") or [])[index]
    if "bufferView" in image:
        view = tree["bufferViews"][image["bufferView"]]
        data = _buffer(tree, binary, path, view.get("buffer", 0), buffers)
        start = int(view.get("byteOffset", 0))
        return data[start : start + int(view["byteLength"])]
    if "uri" in image:
        return _uri_bytes(image["uri"], path)
    raise ValueError("an image with neither bufferView nor uri")


def decode_image(data):
    """RGB uint8 (h, w, 3) of PNG / JPEG / KTX2 / .basis bytes (row 0 the image's top)."""
    if data[:12] == KTX2_MAGIC or data[:2] == BASIS_MAGIC:
        import opengl_basisu

        texture = opengl_basisu.open(bytes(data))
        rgba = np.asarray(texture.transcode(opengl_basisu.Target.RGBA8).data, dtype=np.uint8)
        if getattr(texture, "y_flipped", False):
            rgba = rgba[::-1]
        return np.ascontiguousarray(rgba[:, :, :3])
    import cv2

    img = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise ValueError("not a PNG or JPEG image OpenCV can decode")
    if img.dtype == np.uint16:
        img = (img >> 8).astype(np.uint8)
    if img.ndim == 2:
        img = np.repeat(img[:, :, None], 3, axis=2)
    elif img.shape[2] == 4:
        img = cv2.cvtColor(img, cv2.COLOR_BGRA2RGB)
    else:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    return np.ascontiguousarray(img)


def material_textures(path, wanted=None):
    """Yield (material index, RGB uint8 image with the base colour factor multiplied in) for
    every material (of `wanted`, if given) whose base-colour texture can be decoded here
    (TEXCOORD_0 only). Images are decoded one at a time, each once for all the materials that
    use it, so a scan's many large textures are never all in memory."""
    tree, binary = read_gltf(path, with_bin=True)
    by_source = {}
    can_basis = transcoder_available()
    for m, material in enumerate(tree.get("materials") or []):
        if wanted is not None and m not in wanted:
            continue
        texture, texcoord = _base_texture(tree, material)
        if texture is None or texcoord != 0:
            continue
        plain, basis = _sources(texture)
        if plain is not None and _image_is_basis(tree, plain):
            plain, basis = None, plain
        source = plain if plain is not None else (basis if can_basis else None)
        if source is not None:
            by_source.setdefault(source, []).append(m)
    buffers = {}
    for source, materials in by_source.items():
        try:
            img = decode_image(_image_bytes(tree, binary, path, source, buffers))
        except Exception:  # a texture is cosmetic: an odd image leaves its materials their base colour
            continue
        for m in materials:
            pbr = tree["materials"][m].get("pbrMetallicRoughness") or {}
            factor = pbr.get("baseColorFactor") or [1.0, 1.0, 1.0, 1.0]
            factor = np.clip(np.asarray(factor[:3], dtype=np.float32), 0.0, 1.0)
            if np.all(factor == 1.0):
                yield m, img
            else:
                yield m, np.clip(np.rint(img.astype(np.float32) * factor), 0, 255).astype(np.uint8)


def tagged_scene_bytes(path):
    """(bytes, file_type) of the scene with material m renamed TAG + m, for trimesh.load."""
    tree, binary = read_gltf(path, with_bin=True)
    for m, material in enumerate(tree.get("materials") or []):
        material["name"] = f"{TAG}{m}"
    text = json.dumps(tree, separators=(",", ":")).encode("utf-8")
    if not path.lower().endswith(".glb"):
        return text, "gltf"
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), CHUNK_JSON) + text
    if binary is not None:
        binary = binary + b"\0" * (-len(binary) % 4)
        chunks += struct.pack("<II", len(binary), CHUNK_BIN) + binary
    return GLB_MAGIC + struct.pack("<II", 2, 12 + len(chunks)) + chunks, "glb"


def material_index(geometry):
    """The glTF material index of a mesh read from tagged_scene_bytes, or None."""
    material = getattr(getattr(geometry, "visual", None), "material", None)
    name = getattr(material, "name", None)
    if isinstance(name, str) and name.startswith(TAG) and name[len(TAG) :].isdigit():
        return int(name[len(TAG) :])
    return None
