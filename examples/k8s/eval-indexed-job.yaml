# One shard of an evaluation per completion index. Apply with examples/k8s/submit.sh, which
# starts merge-job.yaml once this Job has completed. The image holds the built project at
# /project (target/release/harnessvln, scripts/, python_tools/, .venv/, scenarios/); the
# results go to a ReadWriteMany volume shared with the merge Job. Keep completions,
# parallelism and SHARDS equal.
apiVersion: batch/v1
kind: Job
metadata:
  name: harnessvln-eval
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: eval
          image: harnessvln:latest
          env:
            - {name: HARNESSVLN_PROJECT, value: /project}
            - {name: RESULTS, value: /results}
            - {name: SUITE, value: scenarios/suites/val}
            - {name: SHARDS, value: "8"}
            - {name: HARNESSVLN_EVAL_FLAGS, value: ""}
          resources:
            requests: {cpu: "2", memory: 8Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
          command: ["/bin/bash", "-c"]
          args:
            - |
              set -euo pipefail
              # JOB_COMPLETION_INDEX is set by Kubernetes for an Indexed Job.
              bin="${HARNESSVLN_BIN:-$HARNESSVLN_PROJECT/target/release/harnessvln}"
              cd "$HARNESSVLN_PROJECT"
              # --resume always: a retried pod keeps the shard's finished episodes.
              # shellcheck disable=SC2086
              exec "$bin" eval "$SUITE" --shard "$JOB_COMPLETION_INDEX/$SHARDS" \
                --out "$RESULTS/shard-$JOB_COMPLETION_INDEX" --resume --jobs 2 \
                ${HARNESSVLN_EVAL_FLAGS:-}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: harnessvln-results}
