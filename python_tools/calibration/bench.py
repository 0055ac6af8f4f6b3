"""`harnessvln bench detector SUITE [--fit] [--check SUITE2]`: NanoDet against the sensor
model on views of a suite's furnished worlds; the measured-vs-modelled tables; optionally
the fitted `calibrated` profile (written into perception_profiles.json) and its check on the
frames of a second suite.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import sys
import time

import perception

from . import fit as fitting
from .frames import DISTANCE_BINS_M, render_suite, scenario_files
from .measure import MODEL_SEEDS, model_records, nanodet_records, pose_logs, query_set, replicate, stats, truth_of, visible

PROGRESS_EVERY = 10
TOLERANCE = 0.30


def _say(msg):
    sys.stderr.write(msg + "\n")
    sys.stderr.flush()


# A folder to keep rendered frames in (with NanoDet's detections), so a rerun on the same
# suite skips rendering; unset, nothing is kept.
FRAMES_CACHE_ENV = "HARNESSVLN_CALIBRATION_FRAMES"


def _cache_file(suite, frames_per_object):
    folder = os.environ.get(FRAMES_CACHE_ENV)
    if not folder:
        return None
    h = hashlib.sha256(repr((os.path.abspath(suite), frames_per_object)).encode())
    for path in scenario_files(suite):
        with open(path, "rb") as f:
            h.update(f.read())
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, f"frames-{h.hexdigest()[:16]}.pickle")


def collect(suite, frames_per_object, model_dir=None):
    """Frames of a suite with NanoDet's raw detections, and the seconds spent."""
    cache = _cache_file(suite, frames_per_object)
    if cache and os.path.exists(cache):
        with open(cache, "rb") as f:
            frames, spent = pickle.load(f)
        _say(f"bench detector: {suite}: {len(frames)} frames from {cache}")
        return frames, spent
    net = perception._nanodet(model_dir)
    t0 = time.time()
    spent = {"nanodet_s": 0.0}

    def on_frame(frame, rgb):
        t = time.time()
        frame.raw = net.detect(rgb, score_threshold=perception.NANODET_PROBE_SCORE)
        spent["nanodet_s"] += time.time() - t

    def progress(n, house, houses):
        if n % PROGRESS_EVERY == 0:
            _say(f"bench detector: {suite}: {n} frames rendered (house {house + 1}/{houses}, {time.time() - t0:.0f} s)")

    skipped = []
    frames = render_suite(suite, frames_per_object, on_frame, progress, skipped)
    for s in skipped:
        _say(f"bench detector: {suite}: left out {s}")
    spent["skipped_houses"] = skipped
    if cache:
        with open(cache, "wb") as f:
            pickle.dump((frames, spent), f)
    spent["total_s"] = time.time() - t0
    _say(f"bench detector: {suite}: {len(frames)} frames in {spent['total_s']:.0f} s (NanoDet {spent['nanodet_s']:.0f} s)")
    return frames, spent


class Measured:
    """A suite's frames with their ground truth, queries and NanoDet's statistics."""

    def __init__(self, suite, frames_per_object, queries=None):
        self.suite = suite
        self.frames, self.timing = collect(suite, frames_per_object)
        self.truths = [truth_of(f) for f in self.frames]
        self.queries = queries or query_set([f.labels for f in self.frames])
        self.objects = [o for fi, t in enumerate(self.truths) for o in visible(fi, t, self.queries)]
        recs = [r for fi, (f, t) in enumerate(zip(self.frames, self.truths)) for r in nanodet_records(fi, f, t, self.queries)]
        self.stats = {"measured": stats(len(self.frames), self.objects, recs, self.queries)}
        self.logs = pose_logs(self.frames)

    def model(self, name, profile):
        t = time.time()
        n, k = len(self.frames), MODEL_SEEDS
        recs = model_records(self.frames, self.truths, self.queries, profile, self.logs, seeds=k)
        self.stats[name] = stats(n * k, replicate(self.objects, n, k), recs, self.queries)
        self.stats[name]["frames"] = n
        self.stats[name]["episode_seeds"] = k
        _say(f"bench detector: sensor model {name} on {n} frames x {len(self.queries)} queries x {k} episode seeds in {time.time() - t:.0f} s")


def _f(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def _q(qs):
    return "-" if not qs or qs[0] is None else "/".join(f"{x:.2f}" for x in qs)


def tables(all_stats, queries, n_frames, suite, title):
    """Text tables (title, columns, rows) of one suite from its statistics: per class and
    pooled, one row per detector (measured = NanoDet, then the sensor-model profiles). The
    models' counts are per episode (their statistics pool MODEL_SEEDS episodes); objects and
    look-alike pairs are the frames' own."""
    names = list(all_stats)
    bins = " / ".join(f"{lo:g}-{hi:g}" for lo, hi in DISTANCE_BINS_M)
    cols = ["class", "detector", f"objects {bins} m", "recall by bin", "precision", "look-alike", "structure FP", "hit score q10/50/90"]
    rows = []
    meas = all_stats["measured"]

    def count(n, k):
        return str(n) if k == 1 else f"{n / k:.1f}"

    for q in list(queries) + ["(all)"]:
        for n in names:
            s, m = (all_stats[n]["all"], meas["all"]) if q == "(all)" else (all_stats[n]["classes"][q], meas["classes"][q])
            k = all_stats[n].get("episode_seeds", 1)
            fp = _f(s["fp_per_frame"]) + " /frame" if q == "(all)" else count(s["structure_fp"], k)
            look = f"{_f(s['lookalike_rate'])} of {m['lookalike_pairs']}"
            rows.append([q, n, "/".join(str(x) for x in m["objects_by_bin"]), "/".join(_f(x) for x in s["recall_by_bin"]), _f(s["precision"]), look, fp, _q(s["score_quantiles"])])
    out = [{"title": f"{title}: {n_frames} frames of {suite}, queries {', '.join(queries)}", "columns": cols, "rows": rows}]
    crow = []
    for c in meas["confusions"][:15]:
        row = [f"reported {c['reported']} for {c['object']}", "yes" if c["lookalike"] else "no", str(c["count"])]
        for n in names[1:]:
            k = all_stats[n].get("episode_seeds", 1)
            got = next((x["count"] for x in all_stats[n]["confusions"] if x["reported"] == c["reported"] and x["object"] == c["object"]), 0)
            row.append(count(got, k))
        crow.append(row)
    out.append({"title": f"{title}: confusions NanoDet makes (detections; the models' per episode)", "columns": ["confusion", "vocabulary look-alike", "measured"] + names[1:], "rows": crow})
    return out


def comparison(m, name="calibrated", tolerance=TOLERANCE):
    """The rates the calibration promises: (rows, all within tolerance)."""
    meas, mod = m.stats["measured"]["all"], m.stats[name]["all"]
    rows, ok = [], True
    pairs = [
        ("miss rate, 0.5-3 m", None if meas["recall_close"] is None else 1 - meas["recall_close"], None if mod["recall_close"] is None else 1 - mod["recall_close"]),
        ("miss rate, 3-5 m", None if meas["recall_far"] is None else 1 - meas["recall_far"], None if mod["recall_far"] is None else 1 - mod["recall_far"]),
        ("look-alike rate", meas["lookalike_rate"], mod["lookalike_rate"]),
        ("structure FP per frame", meas["fp_per_frame"], mod["fp_per_frame"]),
    ]
    noisy = m.stats.get("noisy", {}).get("all")
    for label, a, b in pairs:
        rel = None if a in (None, 0) or b is None else (b - a) / a
        within = rel is not None and abs(rel) <= tolerance
        ok &= within
        rows.append([label, _f(a, 3), _f(b, 3), "-" if rel is None else f"{100 * rel:+.0f} %", "yes" if within else "NO"])
    return rows, ok


def run(suite, fit=False, check=None, frames_per_object=2, json_path=None):
    """The whole bench; returns a JSON string {tables, profile, check_ok, stats, timing}."""
    if frames_per_object < 1:
        raise ValueError(f"--frames-per-object must be at least 1, got {frames_per_object}")
    m = Measured(suite, frames_per_object)
    m.model("noisy", {"profile": "noisy"})
    result = {"suite": suite, "frames": len(m.frames), "queries": m.queries, "timing": {"fit": m.timing}}
    params, notes = None, []
    if fit:
        t = time.time()
        draws = fitting.Draws(m.frames, m.truths, m.objects, m.queries)
        params, notes = fitting.fit(draws, m.stats["measured"]["all"])
        _say(f"bench detector: fitted in {time.time() - t:.0f} s: " + ", ".join(f"{k} {params[k]}" for k in fitting.FITTED))
        path = fitting.write_profile(params)
        result["written"] = path
    elif "calibrated" in perception.PROFILES:
        params = dict(perception.PROFILES["calibrated"])
    if params is not None:
        profile = dict(params, profile="noisy")  # noisy with every value set: the calibrated row
        m.model("calibrated", profile)
        result["profile"] = {k: params[k] for k in fitting.FITTED}
        result["notes"] = notes
    out_tables = tables(m.stats, m.queries, len(m.frames), suite, "fit" if fit else "measured vs modelled")
    if params is not None:
        rows, ok = comparison(m)
        out_tables.append({"title": f"{'fit' if fit else 'this'} suite: calibrated vs measured", "columns": ["rate", "measured", "calibrated", "relative", f"within {TOLERANCE:.0%}"], "rows": rows})
        result["fit_ok"] = ok
    if check:
        c = Measured(check, frames_per_object, queries=m.queries)
        c.model("noisy", {"profile": "noisy"})
        if params is not None:
            c.model("calibrated", dict(params, profile="noisy"))
        out_tables += tables(c.stats, c.queries, len(c.frames), check, "held out")
        if params is not None:
            rows, ok = comparison(c)
            out_tables.append({"title": "held-out suite: calibrated vs measured", "columns": ["rate", "measured", "calibrated", "relative", f"within {TOLERANCE:.0%}"], "rows": rows})
            result["check_ok"] = ok
        result["check"] = {"suite": check, "frames": len(c.frames), "stats": c.stats}
        result["timing"]["check"] = c.timing
    if params is not None:
        result["calibrated"] = {k: params[k] for k in perception.PROFILES["noisy"]}
    result["stats"] = m.stats
    result["tables"] = out_tables
    text = json.dumps(result, indent=2)
    if json_path:
        with open(json_path, "w", encoding="utf-8") as f:
            f.write(text + "\n")
    return text


def retable(res):
    """A saved result's tables rebuilt from its statistics (the fit and held-out tables)."""
    t = tables(res["stats"], res["queries"], res["frames"], res["suite"], "fit" if "written" in res else "measured vs modelled")
    if "check" in res:
        c = res["check"]
        t += tables(c["stats"], res["queries"], c["frames"], c["suite"], "held out")
    comp = [x for x in res["tables"] if "calibrated vs measured" in x["title"]]
    return dict(res, tables=t[:2] + comp[:1] + t[2:] + comp[1:])


def print_tables(result_json):
    """Plain-text rendering of the tables (the CLI prints the same layout)."""
    res = json.loads(result_json)
    for t in res["tables"]:
        print(f"\n== {t['title']}")
        rows = [t["columns"]] + t["rows"]
        widths = [max(len(str(r[i])) for r in rows if i < len(r)) for i in range(len(t["columns"]))]
        for r in rows:
            print("  ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip())


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser()
    ap.add_argument("suite")
    ap.add_argument("--fit", action="store_true")
    ap.add_argument("--check")
    ap.add_argument("--frames-per-object", type=int, default=2)
    ap.add_argument("--json")
    ap.add_argument("--from-json", action="store_true", help="reprint the tables of a saved --json result (SUITE is that file)")
    a = ap.parse_args()
    if a.from_json:
        with open(a.suite, encoding="utf-8") as f:
            print_tables(json.dumps(retable(json.load(f))))
    else:
        print_tables(run(a.suite, a.fit, a.check, a.frames_per_object, a.json))
