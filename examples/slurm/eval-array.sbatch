#!/bin/bash
# One shard of an evaluation per array task. Submit it with examples/slurm/submit.sh, which
# also queues the merge job to start once every task has succeeded (afterok); by hand:
#   sbatch --export=ALL,HARNESSVLN_PROJECT=$PWD --array=0-7 examples/slurm/eval-array.sbatch
# sbatch reads #SBATCH lines only above the first command, so they all stay up here.
#SBATCH --job-name=harnessvln-eval
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=harnessvln-eval-%A_%a.out
set -euo pipefail

# sbatch runs a spooled copy of this file, so the project is named, not found from $0.
PROJECT="${HARNESSVLN_PROJECT:-${SLURM_SUBMIT_DIR:?set HARNESSVLN_PROJECT to the checkout}}"
# An absolute path: batch shells do not see the PATH of an interactive login.
BIN="${HARNESSVLN_BIN:-$PROJECT/target/release/harnessvln}"
SUITE="${SUITE:-scenarios/suites/val}"  # relative paths are relative to the project
OUT="${OUT:-runs/val}"
SHARDS="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?run as an array job (sbatch --array=0-N)}}"
INDEX="${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=0-N)}"

cd "$PROJECT"
# --resume always: a requeued or resubmitted task keeps its finished episodes and re-runs
# the rest (errors included). Extra flags for every episode (e.g. "--profile noisy") come
# in HARNESSVLN_EVAL_FLAGS, split on spaces. eval exits non-zero when an episode ended in
# error, so the task is FAILED and the merge does not start on incomplete results.
# shellcheck disable=SC2086
exec "$BIN" eval "$SUITE" --shard "$INDEX/$SHARDS" --out "$OUT/shard-$INDEX" --resume \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" ${HARNESSVLN_EVAL_FLAGS:-}
