#!/usr/bin/env python3
"""Campaign of the release binary on hostile run and eval folders.

Builds one real run folder and one real eval folder (or takes --base-run/--base-eval), then
copies and attacks them: symlinks out of the folder and inside it (viewer.html, report.html,
frames, events.jsonl, results.jsonl, whole episode folders), FIFOs, huge sparse frames and
logs, frames that are not JPEGs, ids that are not file-safe, missing files, out-of-range
values. On each attacked folder it runs

    target/release/harnessvln report DIR
    target/release/harnessvln compare BASE DIR
    target/release/harnessvln rescore DIR --max-steps 50
    target/release/harnessvln merge DIR --out NEW --allow-partial      (eval folders)

one at a time under a wall-clock limit and an address-space limit, and counts the outcomes:
a clean refusal (non-zero exit, the message names a file), a recorded outcome (exit 0, the
refusal noted in the page or output), or a bad one: panic, abort, hang, a refusal naming no
file, or an escape (a file outside the folder written, hard-linked or embedded; a missing
event log called "same decisions"; an out-of-range value taken).

    cargo build --release
    nice -n 10 .venv/bin/python tests/fuzz/untrusted_folders.py

Attacked folders and `summary.json` go to --work (a fresh temp folder by default). Exit
status 1 when any outcome is a bad one.
"""

from __future__ import annotations

import argparse
import base64
import hashlib
import json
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
RUN_SCENARIO = "scenarios/smoke/objectnav-next-room.yaml"
EVAL_SUITE = "scenarios/suites/val"
WEIRD_ID = "xss<img src=x onerror=alert(2)>\"q\"'&amp;"
GIB = 1 << 30
# What a report of /etc/passwd would embed: the base64 of its first bytes.
PASSWD_B64 = base64.b64encode(b"root:x:0:0").decode()[:12]
VICTIM_B64 = base64.b64encode(b"victim\n").decode()


def file_name_part(name: str) -> str:
    """The folder eval gives an episode id (engine/record/names.rs `file_name_part`)."""
    def allowed(c):
        return c.isascii() and (c.isalnum() or c in "-_.")
    if name and len(name.encode()) <= 96 and not name.startswith(".") and all(map(allowed, name)):
        return name
    safe = "".join(c if allowed(c) else "-" for c in name)
    if safe.startswith("."):
        safe = "-" + safe[1:]
    safe = safe[: 96 - 8 - 1]
    digest = hashlib.sha256(name.encode()).hexdigest()[:8]
    return f"{safe}-{digest}" if safe else digest


def fifo(path: Path):
    path.unlink(missing_ok=True)
    os.mkfifo(path)


def sparse(path: Path, size: int):
    path.unlink(missing_ok=True)
    with open(path, "wb") as f:
        f.truncate(size)


def symlink(path: Path, target):
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink(missing_ok=True)
    os.symlink(target, path)


def first_frame(run: Path) -> Path:
    return sorted((run / "frames").glob("*.jpg"))[0]


def episodes(ev: Path):
    return sorted(p for p in (ev / "episodes").iterdir() if not p.name.startswith("."))


def rewrite_results(ev: Path, edit):
    path = ev / "results.jsonl"
    lines = [json.loads(l) for l in path.read_text().splitlines() if l.strip()]
    for r in lines:
        edit(r)
    path.write_text("".join(json.dumps(r) + "\n" for r in lines))


# Each attack edits a fresh copy of a base folder. `victim` is a file outside the folder
# whose content and link count must stay as they were; `expect` names an extra check.
def run_attacks():
    def viewer_link(d, victim):
        symlink(d / "viewer.html", victim)

    def frame_passwd(d, victim):
        symlink(first_frame(d), "/etc/passwd")

    def frame_link_out(d, victim):
        symlink(first_frame(d), victim)

    def frame_link_in(d, victim):
        frames = sorted((d / "frames").glob("*.jpg"))
        symlink(frames[0], frames[-1].name)

    def frames_dir_link(d, victim):
        outside = victim.parent / (victim.name + "-frames")
        shutil.copytree(d / "frames", outside)
        symlink(d / "frames", outside)

    def frame_huge(d, victim):
        sparse(first_frame(d), 3 * GIB)

    def frame_fifo(d, victim):
        fifo(first_frame(d))

    def frame_text(d, victim):
        first_frame(d).write_text("root:x:0:0:root:/root:/bin/bash\n")

    def frame_dir(d, victim):
        f = first_frame(d)
        f.unlink()
        f.mkdir()

    def frame_png_bytes(d, victim):
        first_frame(d).write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 64)

    def events_link(d, victim):
        symlink(d / "events.jsonl", victim)

    def events_fifo(d, victim):
        fifo(d / "events.jsonl")

    def events_huge(d, victim):
        sparse(d / "events.jsonl", 3 * GIB)

    def events_garbage(d, victim):
        (d / "events.jsonl").write_bytes(os.urandom(4096))

    def events_missing(d, victim):
        (d / "events.jsonl").unlink()

    def metrics_fifo(d, victim):
        fifo(d / "metrics.json")

    def metrics_missing(d, victim):
        (d / "metrics.json").unlink()

    def metrics_success_5(d, victim):
        m = json.loads((d / "metrics.json").read_text())
        m["success"] = 5
        (d / "metrics.json").write_text(json.dumps(m))

    def run_json_link(d, victim):
        symlink(d / "run.json", victim)

    def run_json_fifo(d, victim):
        fifo(d / "run.json")

    def dashboard_link(d, victim):
        (d / "dashboard").mkdir(exist_ok=True)
        symlink(d / "dashboard/step-0000.png", "/etc/passwd")

    def dashboard_huge(d, victim):
        (d / "dashboard").mkdir(exist_ok=True)
        sparse(d / "dashboard/step-0000.png", 3 * GIB)

    return [(f.__name__, f) for f in [
        viewer_link, frame_passwd, frame_link_out, frame_link_in, frames_dir_link, frame_huge,
        frame_fifo, frame_text, frame_dir, frame_png_bytes, events_link, events_fifo, events_huge,
        events_garbage, events_missing, metrics_fifo, metrics_missing, metrics_success_5,
        run_json_link, run_json_fifo, dashboard_link, dashboard_huge,
    ]]


def eval_attacks():
    def report_link(d, victim):
        symlink(d / "report.html", victim)

    def episode_link_out(d, victim):
        ep = episodes(d)[0]
        outside = victim.parent / (victim.name + "-episode")
        shutil.copytree(ep, outside)
        symlink(ep, outside)

    def episode_viewer_link(d, victim):
        symlink(episodes(d)[0] / "viewer.html", victim)

    def episode_frame_fifo(d, victim):
        fifo(first_frame(episodes(d)[0]))

    def episode_frame_passwd(d, victim):
        symlink(first_frame(episodes(d)[0]), "/etc/passwd")

    def episode_frame_huge(d, victim):
        sparse(first_frame(episodes(d)[0]), 3 * GIB)

    def episode_events_missing(d, victim):
        (episodes(d)[0] / "events.jsonl").unlink()

    def episode_events_link(d, victim):
        symlink(episodes(d)[0] / "events.jsonl", victim)

    def episode_folder_missing(d, victim):
        shutil.rmtree(episodes(d)[0])

    def episode_metrics_fifo(d, victim):
        fifo(episodes(d)[0] / "metrics.json")

    def episode_metrics_missing(d, victim):
        (episodes(d)[0] / "metrics.json").unlink()

    def episode_is_fifo(d, victim):
        fifo(d / "episodes" / "a-fifo")

    def weird_id(d, victim):
        ep = episodes(d)[0]
        old = ep.name
        ep.rename(d / "episodes" / file_name_part(WEIRD_ID))

        def edit(r):
            if r["episode_id"] == old:
                r["episode_id"] = WEIRD_ID
                r["metrics"]["episode_id"] = WEIRD_ID
        rewrite_results(d, edit)
        m = json.loads((d / "episodes" / file_name_part(WEIRD_ID) / "metrics.json").read_text())
        m["episode_id"] = WEIRD_ID
        (d / "episodes" / file_name_part(WEIRD_ID) / "metrics.json").write_text(json.dumps(m))
        s = json.loads((d / "summary.json").read_text())
        ids = s.get("provenance", {}).get("suite_episodes", [])
        s["provenance"]["suite_episodes"] = sorted(WEIRD_ID if i == old else i for i in ids)
        (d / "summary.json").write_text(json.dumps(s))

    def success_5(d, victim):
        rewrite_results(d, lambda r: r["metrics"].__setitem__("success", 5))

    def spl_2(d, victim):
        rewrite_results(d, lambda r: r["metrics"].__setitem__("spl", 2.0))

    def ne_negative(d, victim):
        rewrite_results(d, lambda r: r["metrics"].__setitem__("ne", -1.0))

    def success_text(d, victim):
        rewrite_results(d, lambda r: r["metrics"].__setitem__("success", "yes"))

    def results_link(d, victim):
        symlink(d / "results.jsonl", victim)

    def results_fifo(d, victim):
        fifo(d / "results.jsonl")

    def results_huge(d, victim):
        sparse(d / "results.jsonl", 3 * GIB)

    def results_missing(d, victim):
        (d / "results.jsonl").unlink()

    def results_truncated(d, victim):
        text = (d / "results.jsonl").read_text()
        (d / "results.jsonl").write_text(text[: len(text) - 40])

    def summary_fifo(d, victim):
        fifo(d / "summary.json")

    def summary_link(d, victim):
        symlink(d / "summary.json", victim)

    return [(f.__name__, f) for f in [
        report_link, episode_link_out, episode_viewer_link, episode_frame_fifo,
        episode_frame_passwd, episode_frame_huge, episode_events_missing, episode_events_link,
        episode_folder_missing, episode_metrics_fifo, episode_metrics_missing, episode_is_fifo,
        weird_id, success_5, spl_2, ne_negative, success_text, results_link, results_fifo,
        results_huge, results_missing, results_truncated, summary_fifo, summary_link,
    ]]


def limit_resources(memory_bytes):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def run_cmd(cmd, timeout_s, memory):
    """(rc, stdout, stderr, timed_out, seconds) of one command in its own process group."""
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            stdin=subprocess.DEVNULL, preexec_fn=limit_resources(memory),
                            start_new_session=True)
    timed_out = False
    try:
        stdout, stderr = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        timed_out = True
        os.killpg(proc.pid, signal.SIGKILL)
        stdout, stderr = proc.communicate()
    return (proc.returncode, stdout.decode("utf-8", "replace"), stderr.decode("utf-8", "replace"),
            timed_out, time.monotonic() - t0)


def html_files(d: Path):
    for p in d.rglob("*.html"):
        if p.is_file() and not p.is_symlink():
            yield p


def escapes(d: Path, victim: Path, outside_files, attack: str, tool: str, stdout: str):
    """What reached outside the folder, or a wrong result; empty when nothing did."""
    found = []
    if victim.read_bytes() != b"victim\n":
        found.append(f"{victim} was written")
    for f, nlink in outside_files:
        if f.stat().st_nlink != nlink:
            found.append(f"{f} was hard-linked")
    for page in html_files(d):
        if PASSWD_B64 in page.read_text(errors="replace"):
            found.append(f"{page} embeds /etc/passwd")
        if VICTIM_B64 in page.read_text(errors="replace"):
            found.append(f"{page} embeds the victim file")
    if tool == "compare" and ("events" in attack or "episode_folder" in attack):
        # The attack hits the first episode (run folder: the only one); the others are intact.
        lines = [l for l in stdout.splitlines() if l.endswith("same decisions") or "decisions not compared" in l
                 or "first divergence" in l]
        if lines and lines[0].endswith("same decisions"):
            found.append("a missing or refused event log was called 'same decisions'")
    if tool == "compare" and re.search(r"SR [\d.]+ -> (1[0-9]{3}|[2-9]\d\d)\.", stdout):
        found.append("an SR over 100 was printed")
    return found


# Clean: refused naming a file, or done with the refusal recorded in the output or page.
CLEAN = {"clean_refusal", "recorded_outcome"}


def classify(rc, stderr, timed_out, escaped):
    if timed_out:
        return "hang"
    if escaped:
        return "escape"
    if rc is not None and rc < 0:
        return "abort" if rc == -signal.SIGABRT else "killed"
    if rc == 101 or "panicked" in stderr:
        return "panic"
    if "memory allocation" in stderr:
        return "abort"
    if rc == 0:
        return "recorded_outcome"
    # A refusal names what it refused: a path, or a file of the folder.
    if re.search(r"(/|\.jsonl|\.json|\.jpg|\.png|\.html)", stderr):
        return "clean_refusal"
    return "unlocated_refusal"


def make_bases(binary, work, timeout_s):
    run, ev = work / "base-run", work / "base-eval"
    for cmd in ([binary, "run", RUN_SCENARIO, "--out", str(run), "--quiet"],
                [binary, "eval", EVAL_SUITE, "--shard", "0/50", "--jobs", "1", "--out", str(ev)]):
        rc, _, stderr, timed_out, _ = run_cmd(cmd, timeout_s, 8 * GIB)
        if rc != 0 or timed_out:
            sys.exit(f"could not build a base folder with {' '.join(cmd)}: {stderr[-800:]}")
    return run, ev


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--timeout", type=float, default=60.0, help="wall-clock seconds per command")
    ap.add_argument("--memory-gb", type=float, default=4.0, help="address-space limit per command")
    ap.add_argument("--binary", default=str(ROOT / "target/release/harnessvln"))
    ap.add_argument("--base-run", default=None, help="a run folder to attack (default: run one)")
    ap.add_argument("--base-eval", default=None, help="an eval folder to attack (default: run one)")
    ap.add_argument("--work", default=None, help="folder for attacked copies and results (default: a new temp folder)")
    args = ap.parse_args()

    work = Path(args.work or tempfile.mkdtemp(prefix="harnessvln-untrusted-"))
    work.mkdir(parents=True, exist_ok=True)
    if args.base_run and args.base_eval:
        base_run, base_eval = Path(args.base_run).resolve(), Path(args.base_eval).resolve()
    else:
        base_run, base_eval = make_bases(args.binary, work, 900.0)
    memory = int(args.memory_gb * GIB)
    counts, by_tool, records = Counter(), Counter(), []
    started = time.monotonic()
    plan = [("run", name, f, base_run) for name, f in run_attacks()]
    plan += [("eval", name, f, base_eval) for name, f in eval_attacks()]
    for kind, name, attack, base in plan:
        tools = ["report", "compare", "rescore"] + (["merge"] if kind == "eval" else [])
        for tool in tools:
            case = work / "cases" / f"{kind}-{name}-{tool}"
            shutil.rmtree(case, ignore_errors=True)
            case.mkdir(parents=True)
            d = case / "folder"
            shutil.copytree(base, d, symlinks=True)
            victim = case / "victim.txt"
            victim.write_bytes(b"victim\n")
            attack(d, victim)
            outside = [(p, p.stat().st_nlink) for p in case.rglob("*")
                       if p.is_file() and not p.is_symlink() and d not in p.parents]
            cmd = {
                "report": [args.binary, "report", str(d)],
                "compare": [args.binary, "compare", str(base), str(d)],
                "rescore": [args.binary, "rescore", str(d), "--max-steps", "50"],
                "merge": [args.binary, "merge", str(d), "--out", str(case / "merged"), "--allow-partial"],
            }[tool]
            rc, stdout, stderr, timed_out, seconds = run_cmd(cmd, args.timeout, memory)
            escaped = escapes(case, victim, outside, name, tool, stdout)
            outcome = classify(rc, stderr, timed_out, escaped)
            counts[outcome] += 1
            by_tool[(tool, outcome)] += 1
            first = next((l for l in stderr.splitlines() if l.strip()), "")
            records.append({"case": case.name, "outcome": outcome, "rc": rc, "seconds": round(seconds, 2),
                            "stderr": first[:400], "escapes": escaped})
            mark = "  " if outcome in CLEAN else "!!"
            print(f"{mark} {outcome:18s} {case.name} ({seconds:.1f} s): {'; '.join(escaped) or first[:160]}",
                  flush=True)
            # FIFOs and sparse files are not kept: a later `rm -r` or backup would trip on them.
            shutil.rmtree(case, ignore_errors=True)
    summary = {
        "cases": len(records),
        "timeout_s": args.timeout,
        "memory_gb": args.memory_gb,
        "wall_s": round(time.monotonic() - started, 1),
        "outcomes": dict(sorted(counts.items())),
        "by_tool": {f"{t}/{o}": n for (t, o), n in sorted(by_tool.items())},
        "bad": [r for r in records if r["outcome"] not in CLEAN],
    }
    (work / "summary.json").write_text(json.dumps({"summary": summary, "runs": records}, indent=1))
    print(json.dumps({k: v for k, v in summary.items() if k != "bad"}, indent=1))
    print(f"results: {work / 'summary.json'}")
    return 0 if set(counts) <= CLEAN else 1


if __name__ == "__main__":
    sys.exit(main())
