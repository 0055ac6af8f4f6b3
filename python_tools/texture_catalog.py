"""Extract Sweet Home 3D's default textures catalog into the project cache (`make textures`).

The Debian package `sweethome3d` ships its textures inside /usr/share/sweethome3d/sweethome3d.jar:
the catalog `com/eteks/sweethome3d/io/DefaultTexturesCatalog.properties` (id#N, name#N,
category#N, image#N, width#N/height#N in cm, creator#N, and one licence line for the whole
catalog) and the JPEGs it names. `make textures` downloads the .deb without installing it (the
package depends on Java) and unpacks it; this script then reads the jar (a zip) and writes

    <out>/images/<name>.jpg      the catalog's JPEGs, unchanged
    <out>/index.json             {"catalog": ..., "licence": ..., "copyright": ..., "textures": [
                                   {id, name, category, file, tile_m: [w, h], creator, licence}]}

Standard library only, so it runs before the venv exists.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import zipfile

CATALOG = "com/eteks/sweethome3d/io/DefaultTexturesCatalog.properties"
JAR = "usr/share/sweethome3d/sweethome3d.jar"
COPYRIGHT = "usr/share/doc/sweethome3d/copyright"
INDEX_VERSION = 1


def parse_properties(text):
    """A Java .properties file as a dict (key=value lines; # and ! comments; no continuations
    are used by this catalog, but a trailing backslash joins lines anyway)."""
    out, pending = {}, ""
    for raw in text.splitlines():
        line = pending + raw.strip()
        pending = ""
        if not line or line[0] in "#!":
            continue
        if line.endswith("\\"):
            pending = line[:-1]
            continue
        key, sep, value = line.partition("=")
        if sep:
            out[key.strip()] = value.strip()
    return out


def textures(props, licence):
    rows, n = [], 1
    while f"id#{n}" in props:
        image = props[f"image#{n}"].lstrip("/")
        rows.append(
            {
                "id": props[f"id#{n}"],
                "name": props.get(f"name#{n}", ""),
                "category": props.get(f"category#{n}", ""),
                "file": "images/" + os.path.basename(image),
                "jar_entry": image,
                # width/height: centimetres of real surface one image covers.
                "tile_m": [float(props[f"width#{n}"]) / 100.0, float(props[f"height#{n}"]) / 100.0],
                "creator": props.get(f"creator#{n}", ""),
                "licence": licence,
            }
        )
        n += 1
    return rows


def copyright_header(path):
    """The 'Files: *' paragraph of the Debian copyright file (the one that covers the jar)."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError:
        return None
    for para in text.split("\n\n"):
        if para.startswith("Files: *"):
            return para.strip()
    return None


def extract(root, out):
    jar = os.path.join(root, JAR)
    with zipfile.ZipFile(jar) as z:
        # The catalog is ISO-8859-1 (its licence line has a raw 0xA9 copyright sign).
        props = parse_properties(z.read(CATALOG).decode("latin-1"))
        licence = " ".join(props.get("license", "").split())
        rows = textures(props, licence)
        os.makedirs(os.path.join(out, "images"), exist_ok=True)
        for row in rows:
            data = z.read(row.pop("jar_entry"))
            dest = os.path.join(out, row["file"])
            tmp = dest + ".tmp"
            with open(tmp, "wb") as f:
                f.write(data)
            os.replace(tmp, dest)
    index = {
        "version": INDEX_VERSION,
        "catalog": props.get("name", ""),
        "catalog_id": props.get("id", ""),
        "catalog_version": props.get("version", ""),
        "provider": props.get("provider", ""),
        "licence": licence,
        # The line exactly as the catalog has it (two spaces before the copyright sign).
        "licence_exact": props.get("license", ""),
        "source": "Debian package sweethome3d, " + JAR + ": " + CATALOG,
        "debian_copyright": copyright_header(os.path.join(root, COPYRIGHT)),
        "textures": rows,
    }
    tmp = os.path.join(out, "index.json.tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(index, f, indent=1, ensure_ascii=False)
    os.replace(tmp, os.path.join(out, "index.json"))
    return index


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", required=True, help="the unpacked .deb (dpkg-deb -x output)")
    ap.add_argument("--out", required=True, help="where images/ and index.json go")
    args = ap.parse_args(argv)
    index = extract(args.root, args.out)
    cats = {}
    for t in index["textures"]:
        cats[t["category"]] = cats.get(t["category"], 0) + 1
    summary = ", ".join(f"{n} {c}" for c, n in sorted(cats.items()))
    print(f"textures: {len(index['textures'])} textures ({summary}); licence: {index['licence']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
