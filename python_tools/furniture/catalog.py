"""Read the Sweet Home 3D furniture catalogs (`.sh3f` zips) of the Debian package
`sweethome3d-furniture`: each holds `PluginFurnitureCatalog.properties` (Java properties,
ISO-8859-1 with \\uXXXX escapes) describing model N by `id#N`, `name#N`, `category#N`,
`model#N` (a path inside the zip), `width#N`/`depth#N`/`height#N` (cm), `creator#N`, and
optional keys such as `modelRotation#N` (a row-major 3x3 matrix that turns the OBJ into
Sweet Home 3D's Y-up frame).

Licences come from the package's Debian copyright file (`Files: <catalog>/*` stanzas), with
the catalog's own `license=` line kept as the long text.
"""

from __future__ import annotations

import os
import re
import zipfile
from dataclasses import dataclass, field

CATALOG_DIR = "/usr/share/sweethome3d/furniture"
COPYRIGHT_FILE = "/usr/share/doc/sweethome3d-furniture/copyright"
PACKAGE = "sweethome3d-furniture"
PROPERTIES = "PluginFurnitureCatalog.properties"

# Short licence names for the Debian copyright file's licence keywords.
_LICENCE_NAMES = {"CC0": "CC0-1.0", "CC-BY-3.0": "CC-BY-3.0", "CC-BY-3.0-USA": "CC-BY-3.0-US"}


@dataclass
class Catalog:
    name: str  # file stem, e.g. "Scopia"; the first half of a model's stable id
    path: str
    header: dict
    licence: str  # short name, e.g. "CC-BY-3.0"
    licence_text: str  # the catalog's `license=` line
    models: list = field(default_factory=list)  # dicts, one per model (keys without "#N")


def parse_properties(text):
    """Java .properties text -> dict (comments, line continuations, \\uXXXX escapes)."""
    out = {}
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].lstrip()
        i += 1
        if not line or line[0] in "#!":
            continue
        while _odd_backslashes(line) and i < len(lines):
            line = line[:-1] + lines[i].lstrip()
            i += 1
        m = re.match(r"((?:\\.|[^=:\s\\])*)\s*[=:\s]\s*(.*)$", line)
        if m is None:
            out[_unescape(line)] = ""
            continue
        out[_unescape(m.group(1))] = _unescape(m.group(2))
    return out


def _odd_backslashes(line):
    n = len(line) - len(line.rstrip("\\"))
    return n % 2 == 1


def _unescape(s):
    def rep(m):
        c = m.group(1)
        if c[0] == "u":
            return chr(int(c[1:], 16))
        return {"t": "\t", "n": "\n", "r": "\r", "f": "\f"}.get(c, c)

    return re.sub(r"\\(u[0-9a-fA-F]{4}|.)", rep, s)


def debian_licences(path=COPYRIGHT_FILE):
    """{catalog name: short licence} from the `Files: X/*` stanzas of the copyright file."""
    out = {}
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError:
        return out
    for stanza in re.split(r"\n\s*\n", text):
        files = re.search(r"^Files:\s*(\S+)/\*", stanza, re.M)
        lic = re.search(r"^License:\s*(\S+)", stanza, re.M)
        if files and lic:
            out[files.group(1)] = _LICENCE_NAMES.get(lic.group(1), lic.group(1))
    return out


def _licence_from_text(text):
    t = text.lower()
    if "public domain" in t or "cc0" in t:
        return "CC0-1.0"
    if "attribution 3.0 united states" in t:
        return "CC-BY-3.0-US"
    if "attribution 3.0" in t:
        return "CC-BY-3.0"
    return text.strip() or "unknown"


def catalog_files(folder=CATALOG_DIR):
    if not os.path.isdir(folder):
        return []
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".sh3f"))


def read_catalog(path, licences=None):
    """One catalog: header keys, licence, and its models in catalog order."""
    name = os.path.splitext(os.path.basename(path))[0]
    with zipfile.ZipFile(path) as z:
        props = parse_properties(z.read(PROPERTIES).decode("latin-1"))
    header = {k: v for k, v in props.items() if "#" not in k}
    text = header.get("license", "")
    licences = debian_licences() if licences is None else licences
    cat = Catalog(name, path, header, licences.get(name) or _licence_from_text(text), text)
    numbers = sorted({int(k.split("#", 1)[1]) for k in props if re.fullmatch(r"id#\d+", k)})
    for n in numbers:
        entry = {k.split("#", 1)[0]: v for k, v in props.items() if k.endswith(f"#{n}") and k.count("#") == 1}
        entry["number"] = n
        cat.models.append(entry)
    return cat


def read_catalogs(folder=CATALOG_DIR):
    licences = debian_licences()
    return [read_catalog(p, licences) for p in catalog_files(folder)]


def model_rotation(entry):
    """The 3x3 modelRotation (rows) of a catalog entry, or None."""
    raw = entry.get("modelRotation")
    if not raw:
        return None
    v = [float(x) for x in raw.split()]
    if len(v) != 9:
        raise ValueError(f"modelRotation of {entry.get('id')}: expected 9 numbers, got {raw!r}")
    return [v[0:3], v[3:6], v[6:9]]
