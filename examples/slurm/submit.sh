#!/bin/bash
# Submit an evaluation to Slurm: a job array of SHARDS shards, then a merge job that starts
# only when every array task succeeded.
#   examples/slurm/submit.sh [--mem SIZE] [--cpus N] [SUITE] [OUT] [SHARDS] [-- SBATCH_OPTION...]
# SUITE and OUT are relative to the project (or absolute); defaults scenarios/suites/val,
# runs/val, 8. Results: OUT/shard-<i>/ per task, OUT/merged/ at the end. After a failed
# task, run this again with the same arguments: every shard resumes where it stopped.
# Memory and CPUs per array task: --mem/--cpus, else HARNESSVLN_MEM/HARNESSVLN_CPUS, else
# 8G and 2. Everything after `--` goes to both sbatch calls (e.g. `-- -p gpu --account X`).
# The arguments, the suite, the output folder and the binary are checked before anything
# is queued.
set -euo pipefail

die() {
  echo "submit.sh: $*" >&2
  exit 2
}

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export HARNESSVLN_PROJECT="${HARNESSVLN_PROJECT:-$(cd "$HERE/../.." && pwd)}"
export HARNESSVLN_BIN="${HARNESSVLN_BIN:-$HARNESSVLN_PROJECT/target/release/harnessvln}"
SBATCH="${SBATCH:-sbatch}"
MEM="${HARNESSVLN_MEM:-8G}"
CPUS="${HARNESSVLN_CPUS:-2}"

positional=()
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --mem) [ $# -ge 2 ] || die "--mem needs a size (e.g. 8G)"; MEM="$2"; shift 2 ;;
    --mem=*) MEM="${1#--mem=}"; shift ;;
    --cpus) [ $# -ge 2 ] || die "--cpus needs a number"; CPUS="$2"; shift 2 ;;
    --cpus=*) CPUS="${1#--cpus=}"; shift ;;
    -h|--help) sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    -*) die "unknown option $1 (sbatch options go after --)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ "${#positional[@]}" -le 3 ] || die "at most SUITE OUT SHARDS, got ${#positional[@]} arguments: ${positional[*]}"
export SUITE="${positional[0]:-scenarios/suites/val}"
export OUT="${positional[1]:-runs/val}"
export SHARDS="${positional[2]:-8}"

# Relative paths are the project's, as the batch jobs will see them.
in_project() {
  case "$1" in /*) echo "$1" ;; *) echo "$HARNESSVLN_PROJECT/$1" ;; esac
}
[[ "$SHARDS" =~ ^[1-9][0-9]*$ ]] || die "SHARDS must be a positive number, got '$SHARDS'"
[[ "$CPUS" =~ ^[1-9][0-9]*$ ]] || die "--cpus must be a positive number, got '$CPUS'"
[[ "$MEM" =~ ^[1-9][0-9]*[KMGT]?$ ]] || die "--mem must be a size such as 8G or 16000M, got '$MEM'"
suite_path=$(in_project "$SUITE")
[ -e "$suite_path" ] || die "suite $SUITE not found ($suite_path); usage: submit.sh [SUITE] [OUT] [SHARDS]"
[ -r "$suite_path" ] || die "suite $SUITE is not readable ($suite_path)"
if [ -d "$suite_path" ] && ! compgen -G "$suite_path/*.yaml" >/dev/null; then
  die "suite $SUITE holds no .yaml episode ($suite_path)"
fi
out_path=$(in_project "$OUT")
[ ! -e "$out_path" ] || [ -d "$out_path" ] || die "output $OUT exists and is not a folder ($out_path)"
mkdir -p "$out_path" 2>/dev/null || die "cannot create the output folder $OUT ($out_path)"
[ -w "$out_path" ] || die "output folder $OUT is not writable ($out_path)"
[ -x "$HARNESSVLN_BIN" ] || die "$HARNESSVLN_BIN is not built; run: cargo build --release"
command -v "$SBATCH" >/dev/null 2>&1 || die "no $SBATCH on PATH (set SBATCH to its path)"

# Logs go to the project folder, next to runs/. Flags on the command line win over the
# scripts' #SBATCH lines.
array=$("$SBATCH" --parsable --export=ALL --chdir="$HARNESSVLN_PROJECT" \
  --array="0-$((SHARDS - 1))" --mem="$MEM" --cpus-per-task="$CPUS" \
  ${extra[@]+"${extra[@]}"} "$HERE/eval-array.sbatch")
array="${array%%;*}"  # --parsable prints "jobid" or "jobid;cluster"
merge=$("$SBATCH" --parsable --export=ALL --chdir="$HARNESSVLN_PROJECT" \
  --dependency="afterok:$array" ${extra[@]+"${extra[@]}"} "$HERE/merge.sbatch")
echo "eval array job $array ($SHARDS shards of $SUITE, $CPUS CPUs and $MEM each), merge job ${merge%%;*} -> $OUT/merged"
