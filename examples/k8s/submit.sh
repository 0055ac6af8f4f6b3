#!/bin/bash
# Run an evaluation on Kubernetes: the Indexed Job of eval-indexed-job.yaml, then, once it
# has completed, the merge Job. Kubernetes has no job dependencies, so this script is the
# dependency: it waits for the eval Job to complete and stops if it fails.
#   examples/k8s/submit.sh                          (kubectl's current context and namespace)
#   examples/k8s/submit.sh -- --context lab -n vln  (options for every kubectl call)
# The PersistentVolumeClaim `harnessvln-results` (ReadWriteMany) must exist. kubectl and
# both manifests are checked before anything is applied.
set -euo pipefail

die() {
  echo "submit.sh: $*" >&2
  exit 2
}

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
KUBECTL="${KUBECTL:-kubectl}"
extra=()
case "${1:-}" in
  "") ;;
  --) shift; extra=("$@") ;;
  -h|--help) sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) die "unexpected argument $1 (kubectl options go after --)" ;;
esac
command -v "$KUBECTL" >/dev/null 2>&1 || die "no $KUBECTL on PATH (set KUBECTL to its path)"
for m in eval-indexed-job.yaml merge-job.yaml; do
  [ -r "$HERE/$m" ] || die "manifest $HERE/$m is missing"
done
kube() { "$KUBECTL" ${extra[@]+"${extra[@]}"} "$@"; }

# A Job's pod template cannot be changed; start from fresh Jobs (results stay on the volume,
# and every shard resumes from them).
kube delete job harnessvln-eval harnessvln-merge --ignore-not-found
kube apply -f "$HERE/eval-indexed-job.yaml"
while :; do
  state=$(kube get job harnessvln-eval \
    -o 'jsonpath={range .status.conditions[?(@.status=="True")]}{.type} {end}')
  case " $state " in
    *" Complete "*) break ;;
    *" Failed "*) echo "submit.sh: job harnessvln-eval failed; fix and run this again (shards resume)" >&2; exit 1 ;;
  esac
  sleep 30
done
kube apply -f "$HERE/merge-job.yaml"
kube wait --for=condition=complete job/harnessvln-merge --timeout=1h
