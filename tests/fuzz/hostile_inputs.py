#!/usr/bin/env python3
"""Hostile-input campaign of the release binary over what a run and an eval read besides the
scenario: benchmark episode files (`import`), planner config files (`--planner-config`) and
Rhai planner scripts.

Builds hostile inputs of each kind (extreme, non-finite and negative numbers, wrong types,
missing fields, huge counts, deep nesting, FIFOs and folders for files, re-imports that fail
late, loops the operation limit alone let run for an hour) and runs

    target/release/harnessvln import vlnce|objectnav --episodes F --scenes S --out O
    target/release/harnessvln run SCENARIO --planner-config F --out DIR --quiet
    target/release/harnessvln run SCENARIO(planner script F) --out DIR --quiet

on each, one at a time, under a wall-clock limit and an address-space limit, then counts the
outcomes: a clean refusal naming the file and where in it (`refused_located`), a recorded
outcome (`completed`, `completed_error`), and the bad ones: `refused_unlocated`, `panic`,
`hang`, `abort` (killed by a signal or out of memory). Exit status 1 on any bad outcome.

    cargo build --release
    nice -n 10 .venv/bin/python tests/fuzz/hostile_inputs.py

Inputs, outputs and `summary.json` go to --work (a fresh temp folder by default).
"""

from __future__ import annotations

import argparse
import copy
import gzip
import json
import math
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SMOKE = ROOT / "scenarios/smoke/objectnav-in-view.yaml"
SCENE_ID = "mp3d/House/House.glb"
S = math.sqrt(0.5)

GOOD = {"completed", "completed_error", "refused_located"}
QUIET = {"completed", "refused_located"}


def hab(x, y, h=0.3):
    return [x, h, -y]


def r2r_doc():
    ep = lambda i, start, goal: {
        "episode_id": i, "trajectory_id": 10 + i, "scene_id": SCENE_ID,
        "start_position": hab(*start), "start_rotation": [0, -S, 0, S],
        "info": {"geodesic_distance": 5.5},
        "goals": [{"position": hab(*goal), "radius": 3.0}],
        "instruction": {"instruction_text": "Walk into the kitchen and stop.", "instruction_tokens": [1, 2]},
        "reference_path": [hab(*start), hab(*goal)],
    }
    return {"episodes": [ep(1, (1.5, 2.5), (7.0, 2.5)), ep(2, (1.5, 4.0), (3.5, 6.5))],
            "instruction_vocab": {"word_list": ["a"]}}


def objectnav_2020_doc():
    goal = {"position": hab(8.0, 1.5, 0.75), "object_id": 6, "object_category": "chair",
            "view_points": [{"agent_state": {"position": hab(7.4, 1.5), "rotation": [0, 0, 0, 1]}, "iou": 0.4}]}
    return {"episodes": [{
        "episode_id": "0", "scene_id": SCENE_ID, "start_position": hab(1.5, 2.5),
        "start_rotation": [0, -S, 0, S], "info": {"geodesic_distance": 6.2},
        "goals": [goal], "object_category": "chair"}]}


def edited(doc, path, value):
    doc = copy.deepcopy(doc)
    node = doc
    for k in path[:-1]:
        node = node[k]
    if value is DELETE:
        node.pop(path[-1], None)
    else:
        node[path[-1]] = value
    return doc


DELETE = object()
HUGE = [1e308, -1e308, 1e300, -1.0, 0.0, 4294967296, -9223372036854775808]


def import_cases():
    """(name, kind, document or raw bytes, extra args, fail_second_import)."""
    base = r2r_doc()
    cases = [("r2r-valid", "vlnce", base, [], False)]
    for field in [("start_position",), ("goals", 0, "position")]:
        for v in [[1e308, 1e308, -1e308], [float("nan")] * 3, [1, 2], "x", None, [[1]] * 3]:
            if isinstance(v, list) and any(isinstance(x, float) and math.isnan(x) for x in v):
                continue  # JSON has no NaN
            name = "r2r-" + "-".join(map(str, field)) + "-" + re.sub(r"\W+", "_", json.dumps(v))[:20]
            cases.append((name, "vlnce", edited(base, ("episodes", 1) + field, v), [], False))
    for v in HUGE:
        cases.append((f"r2r-radius-{v}", "vlnce", edited(base, ("episodes", 0, "goals", 0, "radius"), v), [], False))
        cases.append((f"r2r-geodesic-{v}", "vlnce", edited(base, ("episodes", 0, "info", "geodesic_distance"), v), [], False))
    cases.append(("r2r-start-rotation-zero", "vlnce", edited(base, ("episodes", 0, "start_rotation"), [0, 0, 0, 0]), [], False))
    cases.append(("r2r-no-goals", "vlnce", edited(base, ("episodes", 0, "goals"), []), [], False))
    cases.append(("r2r-no-instruction", "vlnce", edited(base, ("episodes", 0, "instruction"), DELETE), [], False))
    cases.append(("r2r-episodes-object", "vlnce", {"episodes": {"a": 1}}, [], False))
    cases.append(("r2r-deep-json", "vlnce", b"[" * 100000 + b"]" * 100000, [], False))
    cases.append(("r2r-not-gzip", "vlnce", b"\x1f\x8b\x08garbage", [], False))
    for n in ["100000000", "18446744073709551615", "0", "-1"]:
        cases.append((f"r2r-sample-{n}", "vlnce", base, ["--sample", n], False))
    cases.append(("r2r-reimport-fails-late", "vlnce",
                  edited(base, ("episodes", 1, "start_position"), [1e308, 1e308, -1e308]), [], True))
    onav = objectnav_2020_doc()
    cases.append(("objnav-2020-valid", "objectnav", onav, [], False))
    cases.append(("objnav-2020-category-in-goals-only", "objectnav", edited(onav, ("episodes", 0, "object_category"), DELETE), [], False))
    cases.append(("objnav-no-category-anywhere", "objectnav",
                  edited(edited(onav, ("episodes", 0, "object_category"), DELETE), ("episodes", 0, "goals", 0, "object_category"), DELETE), [], False))
    for v in [-1.0, 1e308]:
        cases.append((f"objnav-geodesic-{v}", "objectnav", edited(onav, ("episodes", 0, "info", "geodesic_distance"), v), [], False))
    cases.append(("objnav-goal-far", "objectnav", edited(onav, ("episodes", 0, "goals", 0, "position"), [1e308, 0, 0]), [], False))
    return cases


PLANNER_KEYS = ["timeout_s", "call_timeout_s", "max_retries", "max_consecutive_failures", "max_tokens", "temperature"]
PLANNER_VALUES = ["-5", "0", ".nan", ".inf", "-.inf", "1e308", "4294967296", "-1", "x", "[]", "{}", "~"]


def planner_cases():
    """(name, text or a special kind)."""
    cases = [("valid", "timeout_s: 30\ncall_timeout_s: 60\n")]
    for key in PLANNER_KEYS:
        for v in PLANNER_VALUES:
            cases.append((f"{key}={v}", f"kind: heuristic\n{key}: {v}\n"))
    for key in ["temperature", "max_tokens"]:
        cases.append((f"roles.plan.{key}=-1", f"roles:\n  plan:\n    {key}: -1\n"))
    cases += [("fifo", "FIFO"), ("directory", "DIR"), ("missing", "MISSING"),
              ("not-utf8", b"timeout_s: \xff\n"), ("deep", "a: " + "[" * 5000 + "]" * 5000 + "\n"),
              ("alias-bomb", "a: &a [" + ",".join(["x"] * 9) + "]\n" + "".join(
                  f"b{k}: &b{k} [" + ",".join([f"*{'a' if k == 0 else 'b' + str(k - 1)}"] * 9) + "]\n" for k in range(9)))]
    return cases


RHAI_BODIES = {
    "push-loop": "let a = []; loop { a.push(a.len()); }",
    "nest-loop": "let a = []; loop { a = [a]; }",
    "debug-loop": 'let s = "x"; while s.len() < 524288 { s += s; } loop { debug(s); }',
    "print-loop": 'let s = "y"; while s.len() < 524288 { s += s; } loop { print(s); }',
    "map-loop": "let m = #{}; let i = 0; loop { m[`k${i}`] = i; i += 1; }",
    "string-grow": 'let s = "xxxxxxxx"; loop { s += s; }',
    "op-loop": "let i = 0; loop { i += 1; }",
    "recursion": "deep(0)",
    "bad-return": "42",
    "throw": 'throw "nope";',
}


def rhai_script(body):
    return ("fn plan(role, ctx) {\n    if role == \"init\" { return #{ todos: [] }; }\n    "
            + body + "\n}\n\nfn deep(n) { deep(n + 1) }\n")


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def limit_resources(memory_bytes):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def run_one(cmd, timeout_s, memory):
    t0, cpu0 = time.monotonic(), children_cpu_s()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            preexec_fn=limit_resources(memory), start_new_session=True)
    timed_out = False
    try:
        stdout, stderr = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        timed_out = True
        os.killpg(proc.pid, signal.SIGKILL)
        stdout, stderr = proc.communicate()
    return (proc.returncode, stdout.decode("utf-8", "replace"), stderr.decode("utf-8", "replace"),
            timed_out, time.monotonic() - t0, children_cpu_s() - cpu0)


def bad_outcome(rc, stderr, timed_out):
    if timed_out:
        return "hang"
    if rc == 101 or "panicked" in stderr:
        return "panic"
    if rc < 0 or "memory allocation" in stderr or "out of memory" in stderr.lower():
        return "abort"
    return None


def classify_import(rc, stdout, stderr, timed_out, file, out):
    bad = bad_outcome(rc, stderr, timed_out)
    if bad:
        return bad
    if rc == 0:
        return "completed"
    # A refusal names the episode file (and the episode or field), the out folder, or the
    # argument; every absolute path it names exists.
    named = [w.rstrip(":,;)") for w in stderr.split() if w.startswith("/")]
    if any(not Path(w).exists() for w in named):
        return "refused_unlocated"
    if file.name in stderr and (re.search(r"episode \d+|episode_id|: [a-z_\[\]0-9.]+: ", stderr)):
        return "refused_located"
    if "--sample" in stderr or "--out" in stderr or "--episodes" in stderr:
        return "refused_located"
    return "refused_unlocated"


def classify_run(rc, stdout, stderr, timed_out, file):
    bad = bad_outcome(rc, stderr, timed_out)
    if bad:
        return bad
    # An episode that ran to its end in error (a script error) is recorded: `run` prints
    # the metrics, says so on stderr and exits 1.
    if rc == 0 or (rc == 1 and "recorded as failure_category error" in stderr):
        try:
            metrics = json.loads(stdout[: stdout.rindex("}") + 1])
        except ValueError:
            return "completed"
        return "completed_error" if metrics.get("failure_category") == "error" else "completed"
    name = re.escape(file.name)
    if re.search(name + r":\d+:\d+: \S", stderr) or re.search(name + r": not a regular file", stderr) \
            or re.search(r"cannot read scenario \S*" + name, stderr):
        return "refused_located"
    return "refused_unlocated"


def write_gz(path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    raw = data if isinstance(data, bytes) else json.dumps(data).encode()
    with gzip.open(path, "wb") as f:
        f.write(raw)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--timeout", type=float, default=120.0, help="wall-clock seconds per run")
    ap.add_argument("--memory-gb", type=float, default=4.0, help="address-space limit per run")
    ap.add_argument("--binary", default=str(ROOT / "target/release/harnessvln"))
    ap.add_argument("--work", default=None, help="folder for inputs and results (default: a new temp folder)")
    ap.add_argument("--only", choices=["import", "planner", "rhai"], default=None)
    args = ap.parse_args()

    work = Path(args.work or tempfile.mkdtemp(prefix="harnessvln-hostile-"))
    work.mkdir(parents=True, exist_ok=True)
    memory = int(args.memory_gb * (1 << 30))
    counts, by_family, records = Counter(), Counter(), []
    started = time.monotonic()

    def record(family, name, outcome, rc, seconds, stderr):
        counts[outcome] += 1
        by_family[(family, outcome)] += 1
        first = next((l for l in stderr.splitlines() if l.strip()), "")
        records.append({"family": family, "input": name, "outcome": outcome, "rc": rc,
                        "seconds": round(seconds, 2), "stderr": first[:400]})
        if outcome not in QUIET:
            print(f"{outcome:18s} {family}/{name} ({seconds:.0f} s): {first[:200]}", flush=True)

    if args.only in (None, "import"):
        scenes = work / "scenes"
        (scenes / SCENE_ID).parent.mkdir(parents=True, exist_ok=True)
        (scenes / SCENE_ID).write_bytes(b"glb")
        for name, kind, doc, extra, late in import_cases():
            d = work / "import" / name
            shutil.rmtree(d, ignore_errors=True)
            file = d / "val.json.gz"
            out = d / "suite"
            cmd = [args.binary, "import", kind, "--episodes", str(file), "--scenes", str(scenes), "--out", str(out)] + extra
            if late:  # an earlier good import in the same folder must survive
                write_gz(file, r2r_doc())
                run_one(cmd, args.timeout, memory)
                before = sorted(p.name for p in out.iterdir())
            write_gz(file, doc)
            rc, stdout, stderr, timed_out, seconds, _ = run_one(cmd, args.timeout, memory)
            outcome = classify_import(rc, stdout, stderr, timed_out, file, out)
            if late and rc != 0 and (not out.is_dir() or sorted(p.name for p in out.iterdir()) != before):
                outcome = "refused_unlocated"  # the earlier import was damaged
            record("import", name, outcome, rc, seconds, stderr)

    smoke_text = SMOKE.read_text()
    if args.only in (None, "planner"):
        for name, text in planner_cases():
            d = work / "planner" / re.sub(r"[^\w.=-]+", "_", name)
            shutil.rmtree(d, ignore_errors=True)
            d.mkdir(parents=True)
            file = d / "planner.yaml"
            if text == "FIFO":
                os.mkfifo(file)
            elif text == "DIR":
                file.mkdir()
            elif text == "MISSING":
                pass
            else:
                file.write_bytes(text if isinstance(text, bytes) else text.encode())
            cmd = [args.binary, "run", str(SMOKE), "--planner-config", str(file), "--out", str(d / "run"), "--quiet"]
            rc, stdout, stderr, timed_out, seconds, _ = run_one(cmd, args.timeout, memory)
            outcome = classify_run(rc, stdout, stderr, timed_out, file)
            record("planner", name, outcome, rc, seconds, stderr)
            shutil.rmtree(d / "run", ignore_errors=True)

    if args.only in (None, "rhai"):
        for name, body in RHAI_BODIES.items():
            d = work / "rhai" / name
            shutil.rmtree(d, ignore_errors=True)
            d.mkdir(parents=True)
            script = d / "planner.rhai"
            script.write_text(rhai_script(body))
            scenario = d / "scenario.yaml"
            scenario.write_text(smoke_text.replace("planner: {kind: heuristic}",
                                                   f"planner: {{kind: heuristic, script: {script}}}"))
            cmd = [args.binary, "run", str(scenario), "--out", str(d / "run"), "--quiet"]
            rc, stdout, stderr, timed_out, seconds, _ = run_one(cmd, args.timeout, memory)
            outcome = classify_run(rc, stdout, stderr, timed_out, scenario)
            if len(stderr) > 1 << 20:
                outcome = "abort"  # unbounded script output
            record("rhai", name, outcome, rc, seconds, stderr[-2000:])
            shutil.rmtree(d / "run", ignore_errors=True)

    summary = {
        "timeout_s": args.timeout,
        "memory_gb": args.memory_gb,
        "wall_s": round(time.monotonic() - started, 1),
        "inputs": len(records),
        "outcomes": dict(sorted(counts.items())),
        "by_family": {f"{f}/{o}": n for (f, o), n in sorted(by_family.items())},
        "load_average": os.getloadavg(),
        "slowest": sorted(records, key=lambda r: -r["seconds"])[:5],
    }
    (work / "summary.json").write_text(json.dumps({"summary": summary, "runs": records}, indent=1))
    print(json.dumps(summary, indent=1))
    print(f"results: {work / 'summary.json'}")
    return 0 if set(counts) <= GOOD else 1


if __name__ == "__main__":
    sys.exit(main())
