#!/usr/bin/env python3
"""Mutant fuzz run of the release binary on hostile edits of the real scenarios.

Writes N mutants of scenarios/{smoke,faults,instruction}/*.yaml (extreme, non-finite, negative
and huge numbers, wrong types, config overrides, tags, aliases, deep nesting, long strings and
lists, raw byte edits, removed and repeated lines) and runs

    target/release/harnessvln run MUTANT.yaml --out DIR --quiet

on each, one at a time, under a wall-clock limit and an address-space limit, then counts the
outcomes. Goal: no panics, hangs or kills, and every rejection names a field.

    cargo build --release
    nice -n 10 .venv/bin/python tests/fuzz/mutate_scenarios.py --count 520 --seed 1

Mutants, outputs and `summary.json` go to --work (a fresh temp folder by default); run folders
are deleted after each run. Exit status 1 when any outcome is not a clean one.
"""

from __future__ import annotations

import argparse
import json
import os
import random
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
SOURCES = ["scenarios/smoke", "scenarios/faults", "scenarios/instruction"]

# Numbers that break things: extremes, non-finite, zero, negative, past integer widths.
HOSTILE_NUMBERS = [
    "1e308", "-1e308", ".nan", ".inf", "-.inf", "0", "-1", "1e-300", "4294967296",
    "18446744073709551616", "-0.0", "1e9", "99999999", "0x7fffffff", "1e6", "2e6", "0.0001",
]
# Values of the wrong type or shape.
HOSTILE_VALUES = [
    "[]", "{}", "[1, 2, 3]", "{a: 1}", "true", "null", "~", '""', "''", '"text"', "[[[[[[1]]]]]]",
    "[.nan, .inf]", "!foo 1", "!!python/object:os.system x", "!!binary aGk=", "*undefined",
    '"\\u001b[2J\\u0007"', '"' + "x" * 300 + '"', "x" * 20000, "-", "? a", "|\n  block",
]
TAGS = ["!foo ", "!!python/object:os.system ", "!!python/name:os.system ", "!<tag:evil> ", "!!binary ",
        "! ", "!!set "]

KEY_VALUE = re.compile(r"(?P<key>[A-Za-z_][A-Za-z0-9_]*): (?P<val>[^,{}\[\]\n#]+|\[[^\[\]\n]*\])")
NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?![\w.])")
# `file:line:col: field: message`, the loader's form; a field has no ': ' in it (a key may
# have a ':', as in `des:cription`).
LOCATED = r"{name}:(\d+):(\d+): (?P<field>\S.*?): "
FIELD_PATH = re.compile(
    r"\b(?:world|agent|task|config|limits|planner|perception|faults|tools|expect|harness|name|description|seed)"
    r"(?:\.[A-Za-z_][A-Za-z0-9_]*|\[\d+\])*: "
)


def config_fields():
    """`(section, key)` of every harness config value, from the committed JSON Schema."""
    schema = json.loads((ROOT / "scenarios/scenario.schema.json").read_text())
    defs = schema.get("$defs") or schema["definitions"]
    out = []
    for section, prop in defs["HarnessConfig"]["properties"].items():
        ref = prop.get("$ref") or prop["allOf"][0]["$ref"]
        for key in defs[ref.rsplit("/", 1)[-1]]["properties"]:
            out.append((section, key))
    return out


def outside_comments(pattern, text):
    """Matches of `pattern` that are YAML, not comment text (edits there change nothing)."""
    comments = [m.span() for m in re.finditer(r"(?m)(?:^|\s)#.*$", text)]
    return [m for m in pattern.finditer(text) if not any(a <= m.start() < b for a, b in comments)]


def replace_value(text, rng, values):
    matches = outside_comments(KEY_VALUE, text)
    if not matches:
        return text
    m = rng.choice(matches)
    return text[: m.start("val")] + rng.choice(values) + text[m.end("val"):]


def replace_number(text, rng):
    matches = outside_comments(NUMBER, text)
    if not matches:
        return text
    m = rng.choice(matches)
    return text[: m.start()] + rng.choice(HOSTILE_NUMBERS) + text[m.end():]


def config_override(text, rng, fields):
    section, key = rng.choice(fields)
    value = rng.choice(HOSTILE_NUMBERS + HOSTILE_VALUES[:12])
    return text + f"\nconfig: {{{section}: {{{key}: {value}}}}}\n"


def insert_tag(text, rng):
    matches = outside_comments(KEY_VALUE, text)
    if not matches:
        return text
    m = rng.choice(matches)
    return text[: m.start("val")] + rng.choice(TAGS) + text[m.start("val"):]


def alias_bomb(text, rng):
    kind = rng.randrange(3)
    if kind == 0:  # many aliases of one long anchor, inside the file-size cap
        anchor = "x" * 4096
        n = rng.choice([2000, 20000, 100000])
        return f"description: &a {anchor}\n" + text.replace("task:\n", "task:\n  aliases: [" + ", ".join(["*a"] * n) + "]\n", 1)
    if kind == 1:  # the billion laughs
        lines = ["l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
        for k in range(1, 10):
            lines.append(f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * 9) + "]")
        return "\n".join(lines) + "\n" + text
    # an alias of the node that contains it
    return text + "\nseed: &s [*s]\n"


def deep_nesting(text, rng):
    depth = rng.choice([40, 200, 5000])
    return replace_value(text, rng, ["[" * depth + "1" + "]" * depth])


def long_strings(text, rng):
    n = rng.choice([129, 300, 600, 9000, 200000])
    return replace_value(text, rng, ["y" * n])


def long_lists(text, rng):
    kind = rng.randrange(3)
    if kind == 0:  # thousands of objects
        obj = "    - {category: cup, shape: box, size: [0.1, 0.1, 0.1], at: [1.5, 1.5]}\n"
        return text.replace("  objects:\n", "  objects:\n" + obj * rng.choice([100, 2100, 12000]), 1)
    if kind == 1:  # a very long reference route
        pts = ", ".join(["[1, 1]"] * rng.choice([12000, 60000]))
        return text.replace("task:\n", f"task:\n  reference_path: [{pts}]\n", 1)
    rooms = "".join(f"    - {{name: r{i}, type: t, min: [{100 + i}, 0], max: [{101 + i}, 1]}}\n" for i in range(rng.choice([50, 250])))
    return text.replace("  rooms:\n", "  rooms:\n" + rooms, 1)


def byte_edits(data: bytes, rng):
    out = bytearray(data)
    for _ in range(rng.randint(1, 6)):
        at = rng.randrange(len(out) + 1)
        b = rng.choice([0, 7, 9, 0x1B, 0x7F, 0xFF, 0xC3, 0xE2, ord(":"), ord("["), ord("{"), ord("&"), ord("*"), ord("!"), ord("'"), ord('"'), ord("\n"), ord("-"), ord("%")])
        if rng.random() < 0.5 and at < len(out):
            out[at] = b
        else:
            out.insert(at, b)
    return bytes(out)


def line_edits(text, rng):
    lines = text.splitlines()
    if not lines:
        return text
    i = rng.randrange(len(lines))
    kind = rng.randrange(3)
    if kind == 0:
        del lines[i]
    elif kind == 1:
        lines.insert(i, lines[i])  # a duplicate key
    else:
        lines[i] = "\t" + lines[i]
    return "\n".join(lines) + "\n"


def whole_document(rng):
    return rng.choice([
        "", "---\n", "- a\n- b\n", "just a scalar\n", "{}\n", "[]\n", "---\na: 1\n---\nb: 2\n",
        "%YAML 1.1\n%TAG ! tag:evil.com,2000:\n--- !x\nname: a\n", "\ufeffname: x\n", "\x00\x01\x02",
    ]).encode()


def mutate(text, rng, fields):
    """One mutant's bytes and the name of the mutation."""
    kind = rng.choices(
        ["number", "value", "config", "tag", "alias", "nesting", "string", "list", "bytes", "lines", "document", "stack"],
        weights=[16, 12, 16, 8, 6, 4, 5, 5, 10, 6, 3, 9],
    )[0]
    if kind == "number":
        return replace_number(text, rng).encode(), kind
    if kind == "value":
        return replace_value(text, rng, HOSTILE_VALUES + HOSTILE_NUMBERS).encode(), kind
    if kind == "config":
        return config_override(text, rng, fields).encode(), kind
    if kind == "tag":
        return insert_tag(text, rng).encode(), kind
    if kind == "alias":
        return alias_bomb(text, rng).encode(), kind
    if kind == "nesting":
        return deep_nesting(text, rng).encode(), kind
    if kind == "string":
        return long_strings(text, rng).encode(), kind
    if kind == "list":
        return long_lists(text, rng).encode(), kind
    if kind == "bytes":
        return byte_edits(text.encode(), rng), kind
    if kind == "lines":
        return line_edits(text, rng).encode(), kind
    if kind == "document":
        return whole_document(rng), kind
    # several edits stacked
    for _ in range(rng.randint(2, 4)):
        text = rng.choice([replace_number, insert_tag, line_edits])(text, rng)
    return text.encode(), kind


def children_cpu_s():
    """CPU seconds of all waited-for children so far; runs are sequential, so the difference
    around one run is that run's (a timeout under a loaded machine can then be told from a
    spin)."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def limit_resources(memory_bytes):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def classify(path, proc_rc, stdout, stderr, timed_out):
    name = re.escape(path.name)
    if timed_out:
        return "hang"
    if proc_rc < 0:
        return "killed"
    if proc_rc == 101 or "panicked" in stderr:
        return "panic"
    # An episode that ran to its end in error (a script error) is recorded: `run` prints
    # the metrics, says so on stderr and exits 1.
    if proc_rc == 0 or (proc_rc == 1 and "recorded as failure_category error" in stderr):
        try:
            metrics = json.loads(stdout[: stdout.rindex("}") + 1])
        except ValueError:
            return "completed"
        return "completed_error" if metrics.get("failure_category") == "error" else "completed"
    located = re.search(LOCATED.format(name=name), stderr)
    if located:
        return "rejected_load_field"
    if re.search(name + r":\d+:\d+: ", stderr) or "cannot read scenario" in stderr:
        return "rejected_load_nofield"
    return "run_error_field" if FIELD_PATH.search(stderr) else "run_error_nofield"


# Outcomes that meet the goal; an episode that ran and ended in `error` is listed for a look.
CLEAN = {"completed", "completed_error", "rejected_load_field", "run_error_field"}
QUIET = {"completed", "rejected_load_field"}


def run_one(binary, mutant, out, timeout_s, memory):
    """Runs one mutant: (rc, stdout, stderr, timed_out, wall seconds, CPU seconds)."""
    cmd = [binary, "run", str(mutant), "--out", str(out), "--quiet"]
    t0, cpu0 = time.monotonic(), children_cpu_s()
    proc = subprocess.Popen(
        cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        preexec_fn=limit_resources(memory), start_new_session=True,
    )
    timed_out = False
    try:
        stdout, stderr = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        timed_out = True
        os.killpg(proc.pid, signal.SIGKILL)
        stdout, stderr = proc.communicate()
    seconds, cpu = time.monotonic() - t0, children_cpu_s() - cpu0
    return (proc.returncode, stdout.decode("utf-8", "replace"), stderr.decode("utf-8", "replace"),
            timed_out, seconds, cpu)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=520)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=60.0, help="wall-clock seconds per run")
    ap.add_argument("--recheck-timeout", type=float, default=600.0,
                    help="wall-clock seconds for re-running each timed-out mutant once")
    ap.add_argument("--memory-gb", type=float, default=4.0, help="address-space limit per run")
    ap.add_argument("--binary", default=str(ROOT / "target/release/harnessvln"))
    ap.add_argument("--work", default=None, help="folder for mutants and results (default: a new temp folder)")
    ap.add_argument("--keep-runs", action="store_true", help="keep each run folder")
    args = ap.parse_args()

    work = Path(args.work or tempfile.mkdtemp(prefix="harnessvln-fuzz-"))
    (work / "mutants").mkdir(parents=True, exist_ok=True)
    rng = random.Random(args.seed)
    fields = config_fields()
    bases = sorted(p for d in SOURCES for p in (ROOT / d).glob("*.yaml"))
    memory = int(args.memory_gb * (1 << 30))
    counts, by_kind, records = Counter(), Counter(), []
    started = time.monotonic()
    for i in range(args.count):
        base = rng.choice(bases)
        data, kind = mutate(base.read_text(), rng, fields)
        mutant = work / "mutants" / f"m{i:04d}-{kind}-{base.stem}.yaml"
        mutant.write_bytes(data)
        out = work / "runs" / mutant.stem
        rc, stdout, stderr, timed_out, seconds, cpu = run_one(args.binary, mutant, out, args.timeout, memory)
        outcome = classify(mutant, rc, stdout, stderr, timed_out)
        counts[outcome] += 1
        by_kind[(kind, outcome)] += 1
        first_error = next((l for l in stderr.splitlines() if "error" in l.lower() or "panicked" in l), "")
        records.append({"mutant": mutant.name, "kind": kind, "outcome": outcome, "rc": rc,
                        "seconds": round(seconds, 2), "cpu_s": round(cpu, 2), "stderr": first_error[:400]})
        if outcome not in QUIET:
            print(f"{outcome:22s} {mutant.name} ({seconds:.0f} s, {cpu:.0f} s CPU): {first_error[:200]}", flush=True)
        if not args.keep_runs:
            shutil.rmtree(out, ignore_errors=True)
    # A timeout on a loaded machine may be a slow episode, not a spin: run each again with a
    # longer limit and report both.
    rechecked = []
    for r in [r for r in records if r["outcome"] == "hang"]:
        mutant = work / "mutants" / r["mutant"]
        rc, stdout, stderr, timed_out, seconds, cpu = run_one(
            args.binary, mutant, work / "runs" / (mutant.stem + "-recheck"), args.recheck_timeout, memory)
        again = classify(mutant, rc, stdout, stderr, timed_out)
        rechecked.append({"mutant": r["mutant"], "outcome": again, "seconds": round(seconds, 1), "cpu_s": round(cpu, 1)})
        print(f"recheck {r['mutant']}: {again} after {seconds:.0f} s ({cpu:.0f} s CPU)", flush=True)
        if not args.keep_runs:
            shutil.rmtree(work / "runs" / (mutant.stem + "-recheck"), ignore_errors=True)
    summary = {
        "mutants": args.count,
        "seed": args.seed,
        "timeout_s": args.timeout,
        "memory_gb": args.memory_gb,
        "wall_s": round(time.monotonic() - started, 1),
        "outcomes": dict(sorted(counts.items())),
        "by_kind": {f"{k}/{o}": n for (k, o), n in sorted(by_kind.items())},
        "hangs_rechecked": rechecked,
        "load_average": os.getloadavg(),
        "slowest": sorted(records, key=lambda r: -r["seconds"])[:5],
    }
    (work / "summary.json").write_text(json.dumps({"summary": summary, "runs": records}, indent=1))
    print(json.dumps(summary, indent=1))
    print(f"results: {work / 'summary.json'}")
    return 0 if set(counts) <= CLEAN else 1


if __name__ == "__main__":
    sys.exit(main())
