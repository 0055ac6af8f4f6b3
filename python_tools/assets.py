"""What the set-up installed for real pixels, asked by `harnessvln doctor` and the run record:
the furniture library, the NanoDet weights, the wall and floor textures, the glTF texture
transcoder. Each is optional: without it the box world and the sensor model still run, and
the status says what to install."""

from __future__ import annotations

import json


def _furniture():
    from furniture import library

    s = library.status()
    detail = s["message"]
    if s["ready"]:
        summary = library.summary()
        cats = ", ".join(f"{k} {v}" for k, v in summary["by_category"].items())
        detail = f"{summary['models']} models ({cats}); credits: {library.attribution_file()}"
    return {"name": "furniture library", "ready": s["ready"], "detail": detail, "fix": "make furniture"}


def _detector():
    from detector import nanodet

    try:
        prov = nanodet.NanoDet().provenance()
    except nanodet.DetectorNotSetUp as err:
        return {"name": "detector nanodet", "ready": False, "detail": str(err), "fix": "make detector"}
    detail = f"{prov['package']}, weights sha256 {prov['weights_sha256'][:12]}…; {prov['licence']['package']}; {prov['licence']['upstream']}"
    return {"name": "detector nanodet", "ready": True, "detail": detail, "fix": "make detector"}


def _surfaces():
    import surfaces

    s = surfaces.status()
    return {"name": "wall and floor textures", "ready": bool(s["ready"]), "detail": s["detail"], "fix": s.get("fix") or "make textures"}


def _transcoder():
    import gltf_textures

    ready = gltf_textures.transcoder_available()
    detail = (
        "scans' Basis/KTX2 textures are decoded"
        if ready
        else f"scans with Basis/KTX2 textures (HM3D) render untextured (pip install {gltf_textures.TRANSCODER})"
    )
    return {"name": "glTF texture transcoder", "ready": ready, "detail": detail, "fix": "make setup"}


CHECKS = (_furniture, _detector, _surfaces, _transcoder)


def status():
    out = []
    for check in CHECKS:
        try:
            out.append(check())
        except ImportError as err:  # a part of the project that is not there is a bug; say it
            out.append({"name": check.__name__.strip("_"), "ready": False, "detail": f"cannot be checked: {err}", "fix": None})
    return out


def status_json(_unused=""):
    return json.dumps(status())


def detector_provenance(kind):
    """Where the detector `kind` comes from, for run.json (the one answer perception.py gives)."""
    import perception

    return perception.detector_provenance(kind)


def detector_provenance_json(kind):
    return json.dumps(detector_provenance(kind))


def texture_status_json(path):
    """How the scene file at `path` will render (`import` says so per scene)."""
    import gltf_textures

    return json.dumps(gltf_textures.texture_status(path))
