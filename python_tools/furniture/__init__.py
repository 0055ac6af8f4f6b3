"""Furniture library: textured Sweet Home 3D models (Debian package `sweethome3d-furniture`)
indexed into `.cache/furniture/` and loaded into pybullet.

- `catalog.py`  reads the `.sh3f` catalogs (properties, licences)
- `categories.py` maps a catalog entry to our vocabulary category (rules in categories.json)
- `objmesh.py`  parses OBJ/MTL and writes per-material part OBJs and the hull
- `index.py`    builds the cache (`python -m furniture.index`), attribution and summary
- `library.py`  reads the cache: status, entries, choose, attribution, summary
- `load.py`     puts a model into a pybullet client
"""
