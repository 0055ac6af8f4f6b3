# Joins the shards of eval-indexed-job.yaml into /results/merged. Start it only after that
# Job completed (examples/k8s/submit.sh waits for it); it fails, listing them, when
# episodes of the suite are in no shard.
apiVersion: batch/v1
kind: Job
metadata:
  name: harnessvln-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: harnessvln:latest
          env:
            - {name: HARNESSVLN_PROJECT, value: /project}
            - {name: RESULTS, value: /results}
          volumeMounts:
            - {name: results, mountPath: /results}
          command: ["/bin/bash", "-c"]
          args:
            - |
              set -euo pipefail
              bin="${HARNESSVLN_BIN:-$HARNESSVLN_PROJECT/target/release/harnessvln}"
              cd "$HARNESSVLN_PROJECT"
              # Derived from the shards alone: rebuilt from scratch on every run.
              rm -rf "$RESULTS/merged"
              exec "$bin" merge "$RESULTS"/shard-* --out "$RESULTS/merged"
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: harnessvln-results}
