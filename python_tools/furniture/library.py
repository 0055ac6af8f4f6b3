"""Read the furniture cache (built by `make furniture` / `python -m furniture.index`) and
choose models from it.

The cache folder is `$HARNESSVLN_FURNITURE_CACHE` if set, else `.cache/furniture/` at the
project root. Entries are the index records with an extra `root` (the cache folder) that the
relative part paths are under.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections import Counter

from furniture import catalog as catalog_mod
from furniture import index as index_mod

ENV_CACHE = "HARNESSVLN_FURNITURE_CACHE"
INSTALL_HINT = (
    f"run `make furniture` in the project root (it needs the Debian package {catalog_mod.PACKAGE}: "
    f"`apt-get install {catalog_mod.PACKAGE}`)"
)

_loaded = {}  # cache folder -> (stamp mtime, index dict)


def cache_dir():
    return os.environ.get(ENV_CACHE) or index_mod.DEFAULT_CACHE


def status():
    """{ready: bool, cache, models, message}: whether the library is set up and, if not,
    exactly what to install or run."""
    root = cache_dir()
    stamp = os.path.join(root, index_mod.STAMP)
    installed = bool(catalog_mod.catalog_files())
    if os.path.exists(stamp) and os.path.exists(os.path.join(root, index_mod.INDEX_FILE)):
        try:
            n = len(_index(root)["models"])
        except (RuntimeError, OSError, ValueError) as err:  # another indexer version, a torn file
            return {"ready": False, "cache": root, "models": 0, "message": str(err) if isinstance(err, RuntimeError)
                    else f"furniture library not set up: {root} cannot be read ({err}): run `make furniture`"}
        return {"ready": True, "cache": root, "models": n, "message": f"furniture library ready: {n} models in {root}"}
    if installed:
        why = f"the package {catalog_mod.PACKAGE} is installed but {root} is not built: run `make furniture`"
    else:
        why = (f"the Debian package {catalog_mod.PACKAGE} is not installed ({catalog_mod.CATALOG_DIR} has no catalogs): "
               f"run `apt-get install {catalog_mod.PACKAGE}` (as root), then `make furniture`")
    return {"ready": False, "cache": root, "models": 0, "message": f"furniture library not set up: {why}"}


def _index(root=None):
    root = root or cache_dir()
    stamp = os.path.join(root, index_mod.STAMP)
    try:
        mtime = os.path.getmtime(stamp)
    except OSError:
        raise RuntimeError(status()["message"]) from None
    hit = _loaded.get(root)
    if hit is None or hit[0] != mtime:
        with open(os.path.join(root, index_mod.INDEX_FILE), encoding="utf-8") as f:
            data = json.load(f)
        if data.get("version") != index_mod.INDEX_VERSION:
            raise RuntimeError(f"furniture library not set up: {root} was built by another version of the indexer: run `make furniture`")
        for m in data["models"]:
            m["root"] = root
        data["by_id"] = {m["id"]: m for m in data["models"]}
        hit = _loaded[root] = (mtime, data)
    return hit[1]


def entries(category=None):
    """Index records (all, or those whose vocabulary category is `category`), in index order."""
    models = _index()["models"]
    if category is None:
        return [dict(m) for m in models]
    return [dict(m) for m in models if m["category"] == category]


def entry(model_id):
    """The record of one model id (e.g. "Scopia/bed1"); ValueError naming an unknown id."""
    m = _index()["by_id"].get(model_id)
    if m is None:
        raise ValueError(f"furniture: unknown model id {model_id!r} (see furniture.library.entries() for the {len(_index()['models'])} ids)")
    return dict(m)


def categories():
    """Vocabulary categories that have at least one model, sorted."""
    return sorted({m["category"] for m in _index()["models"] if m["category"]})


def _unit(seed, salt, model_id):
    h = hashlib.sha256(f"{seed}\x00{salt}\x00{model_id}".encode()).digest()
    return int.from_bytes(h[:8], "big") / 2.0**64


def _misfit(dims, size):
    """How badly a model's proportions suit a requested size: log-ratio distance of the
    extents, each normalised by its largest, compared with the footprint either way round."""
    def shape(v):
        top = max(v)
        return [math.log(max(1e-6, a) / top) for a in v]

    want = shape(size)
    best = None
    for d in (dims, [dims[1], dims[0], dims[2]]):
        have = shape(d)
        err = sum((a - b) ** 2 for a, b in zip(have, want))
        best = err if best is None else min(best, err)
    return best


def choose(category, seed, salt="", size=None):
    """A model record for a vocabulary category, deterministic in (seed, salt): the same
    arguments give the same model. With `size` ([sx, sy, sz] metres) the models whose
    proportions suit it best are preferred (the draw is among the closest third, at least
    one). ValueError when no model has that category."""
    pool = [m for m in _index()["models"] if m["category"] == category]
    if not pool:
        have = ", ".join(categories())
        raise ValueError(f"furniture: no model of category {category!r} (categories with models: {have})")
    if size is not None:
        size = [float(s) for s in size]
        if len(size) != 3 or not all(s > 0 for s in size):
            raise ValueError(f"furniture.choose: size must be three positive extents, got {size!r}")
        ranked = sorted(pool, key=lambda m: (_misfit(m["dimensions_m"], size), m["id"]))
        pool = ranked[: max(1, math.ceil(len(ranked) / 3))]
    pick = min(pool, key=lambda m: (_unit(seed, salt, m["id"]), m["id"]))
    return dict(pick)


def summary():
    """{models (converted, each with a category), unmapped (catalog models without a
    vocabulary category, not converted), by_category, by_licence, by_catalog, failures}."""
    idx = _index()
    models = idx["models"]
    return {
        "models": len(models),
        "unmapped": len(idx.get("unmapped", [])),
        "by_category": dict(sorted(Counter(m["category"] for m in models).items())),
        "by_licence": dict(sorted(Counter(m["licence"] for m in models).items())),
        "by_catalog": dict(sorted(Counter(m["catalog"] for m in models).items())),
        "failures": len(idx.get("failures", [])),
    }


def attribution():
    """The attribution lines (model name, id, creator, catalog, licence), one per model."""
    return index_mod.attribution_lines(_index())


def attribution_file():
    """Path of the generated attribution markdown in the cache."""
    _index()
    return os.path.join(cache_dir(), index_mod.ATTRIBUTION_FILE)


def size_ranges(categories_wanted=None):
    """{category: {width_m: [lo, hi], height_m: [lo, hi], models: n}} from the catalog's own
    dimensions (the index's `dimensions_m` [width, depth, height]): how wide a model of the
    category can look from some side (from min(width, depth), seen edge-on, to
    hypot(width, depth), seen across the diagonal) and how tall it is, over its models.
    Used by size_check.py to refuse a detection whose measured size no model has."""
    out = {}
    for m in _index()["models"]:
        cat = m["category"]
        if not cat or (categories_wanted is not None and cat not in categories_wanted):
            continue
        w, d, h = (float(x) for x in m["dimensions_m"])
        r = out.setdefault(cat, {"width_m": [math.inf, 0.0], "height_m": [math.inf, 0.0], "models": 0})
        r["width_m"] = [min(r["width_m"][0], min(w, d)), max(r["width_m"][1], math.hypot(w, d))]
        r["height_m"] = [min(r["height_m"][0], h), max(r["height_m"][1], h)]
        r["models"] += 1
    for r in out.values():
        r["width_m"] = [round(x, 3) for x in r["width_m"]]
        r["height_m"] = [round(x, 3) for x in r["height_m"]]
    return dict(sorted(out.items()))
