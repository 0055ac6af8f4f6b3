#!/bin/bash
# Submit an evaluation to Slurm: a job array of SHARDS shards, then a merge job that starts
# only when every array task succeeded.
#   examples/slurm/submit.sh [SUITE] [OUT] [SHARDS]
# SUITE and OUT are relative to the project (or absolute); defaults scenarios/suites/val,
# runs/val, 8. Results: OUT/shard-<i>/ per task, OUT/merged/ at the end. After a failed
# task, run this again with the same arguments: every shard resumes where it stopped.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export HARNESSVLN_PROJECT="${HARNESSVLN_PROJECT:-$(cd "$HERE/../.." && pwd)}"
export HARNESSVLN_BIN="${HARNESSVLN_BIN:-$HARNESSVLN_PROJECT/target/release/harnessvln}"
export SUITE="${1:-scenarios/suites/val}"
export OUT="${2:-runs/val}"
export SHARDS="${3:-8}"
SBATCH="${SBATCH:-sbatch}"

if [ ! -x "$HARNESSVLN_BIN" ]; then
  echo "submit.sh: $HARNESSVLN_BIN is not built; run: cargo build --release" >&2
  exit 1
fi
# Logs go to the project folder, next to runs/.
array=$("$SBATCH" --parsable --export=ALL --chdir="$HARNESSVLN_PROJECT" \
  --array="0-$((SHARDS - 1))" "$HERE/eval-array.sbatch")
array="${array%%;*}"  # --parsable prints "jobid" or "jobid;cluster"
merge=$("$SBATCH" --parsable --export=ALL --chdir="$HARNESSVLN_PROJECT" \
  --dependency="afterok:$array" "$HERE/merge.sbatch")
echo "eval array job $array ($SHARDS shards of $SUITE), merge job ${merge%%;*} -> $OUT/merged"
