#!/bin/bash
# Joins the shards of examples/slurm/eval-array.sbatch into OUT/merged. Queue it after the
# array with --dependency=afterok:<array job id> (examples/slurm/submit.sh does).
#SBATCH --job-name=harnessvln-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=harnessvln-merge-%j.out
set -euo pipefail

PROJECT="${HARNESSVLN_PROJECT:-${SLURM_SUBMIT_DIR:?set HARNESSVLN_PROJECT to the checkout}}"
BIN="${HARNESSVLN_BIN:-$PROJECT/target/release/harnessvln}"
OUT="${OUT:-runs/val}"

cd "$PROJECT"
# The merged folder is derived from the shards alone: rebuilt from scratch on every run.
rm -rf "$OUT/merged"
# merge fails (listing them) when episodes of the suite are in no shard.
exec "$BIN" merge "$OUT"/shard-* --out "$OUT/merged"
