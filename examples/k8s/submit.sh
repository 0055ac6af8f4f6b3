#!/bin/bash
# Run an evaluation on Kubernetes: the Indexed Job of eval-indexed-job.yaml, then, once it
# has completed, the merge Job. Kubernetes has no job dependencies, so this script is the
# dependency: it waits for the eval Job to complete and stops if it fails.
#   examples/k8s/submit.sh            (kubectl's current context and namespace)
# The PersistentVolumeClaim `harnessvln-results` (ReadWriteMany) must exist.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
KUBECTL="${KUBECTL:-kubectl}"

# A Job's pod template cannot be changed; start from fresh Jobs (results stay on the volume,
# and every shard resumes from them).
"$KUBECTL" delete job harnessvln-eval harnessvln-merge --ignore-not-found
"$KUBECTL" apply -f "$HERE/eval-indexed-job.yaml"
while :; do
  state=$("$KUBECTL" get job harnessvln-eval \
    -o 'jsonpath={range .status.conditions[?(@.status=="True")]}{.type} {end}')
  case " $state " in
    *" Complete "*) break ;;
    *" Failed "*) echo "submit.sh: job harnessvln-eval failed; fix and run this again (shards resume)" >&2; exit 1 ;;
  esac
  sleep 30
done
"$KUBECTL" apply -f "$HERE/merge-job.yaml"
"$KUBECTL" wait --for=condition=complete job/harnessvln-merge --timeout=1h
