//! The cluster recipes of examples/ run as written: the Slurm array + merge job (submitted by
//! `examples/slurm/submit.sh` through a one-node stand-in for `sbatch` that runs each array
//! index of the script with bash and honours `afterok`) and the Kubernetes Indexed Job +
//! merge Job (the containers' commands run with bash for each completion index). Each gives
//! exactly the results of a direct `eval` of the same suite.

use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::Command;

use harnessvln::eval::{EpisodeRecord, read_results};
use serde_yaml::Value as Yaml;

use crate::common::scenario_run::{root, temp_dir};

const BIN: &str = env!("CARGO_BIN_EXE_harnessvln");
/// Keeps the episodes short; the recipes pass it to every shard.
const EVAL_FLAGS: &str = "--max-steps 40";

/// `sbatch` on one node: runs the script right away with the variables Slurm sets (an
/// `--array=a-b` job once per index), prints the job id like `--parsable`, and runs a job
/// with `--dependency=afterok:ID` only if every task of job ID exited 0.
const SBATCH_STAND_IN: &str = r#"#!/bin/bash
set -u
state="$SBATCH_STATE"
array=""; dep=""; chdir="$PWD"; script=""
for a in "$@"; do
  case "$a" in
    --parsable|--export=ALL|--mem=*|--cpus-per-task=*) ;;
    --array=*) array="${a#--array=}" ;;
    --dependency=afterok:*) dep="${a#--dependency=afterok:}" ;;
    --chdir=*) chdir="${a#--chdir=}" ;;
    -*) echo "sbatch stand-in: unsupported option $a" >&2; exit 2 ;;
    *) script="$a" ;;
  esac
done
id=$(( $(cat "$state/next" 2>/dev/null || echo 4000) + 1 ))
echo "$id" > "$state/next"
echo "$script" > "$state/$id.script"
if [ -n "$dep" ] && [ "$(cat "$state/$dep.status" 2>/dev/null)" != ok ]; then
  echo never > "$state/$id.status"; echo "$id"; exit 0
fi
status=ok
submit_dir="$PWD"
if [ -n "$array" ]; then
  first="${array%-*}"; last="${array#*-}"
  for ((i = first; i <= last; i++)); do
    (cd "$chdir" && SLURM_JOB_ID="$id" SLURM_ARRAY_JOB_ID="$id" SLURM_ARRAY_TASK_ID="$i" \
      SLURM_ARRAY_TASK_COUNT=$((last - first + 1)) SLURM_SUBMIT_DIR="$submit_dir" \
      bash "$script") >> "$state/$id.log" 2>&1 || status=failed
  done
else
  (cd "$chdir" && SLURM_JOB_ID="$id" SLURM_SUBMIT_DIR="$submit_dir" bash "$script") \
    >> "$state/$id.log" 2>&1 || status=failed
fi
echo "$status" > "$state/$id.status"
echo "$id"
"#;

/// This process's PATH minus any folder holding a `harnessvln` (the recipes must not need it).
fn path_without_harnessvln() -> String {
    let path = std::env::var("PATH").unwrap_or_default();
    let kept: Vec<&str> = path
        .split(':')
        .filter(|d| !Path::new(d).join("harnessvln").exists())
        .collect();
    kept.join(":")
}

fn comparable(records: &[EpisodeRecord]) -> Vec<serde_json::Value> {
    records.iter().map(EpisodeRecord::comparable).collect()
}

/// Three episodes of a generated house, listed in a suite file.
fn tiny_suite(tmp: &Path) -> PathBuf {
    let generated = tmp.join("gen");
    let out = Command::new(BIN)
        .args(["generate", "--seed", "0", "--houses", "1", "--out"])
        .arg(&generated)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut files: Vec<String> = std::fs::read_dir(&generated)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".yaml") && n != "suite.yaml")
        .collect();
    files.sort();
    let listed: Vec<String> = files
        .iter()
        .take(3)
        .map(|f| format!("  - gen/{f}\n"))
        .collect();
    let suite = tmp.join("tiny-suite.yaml");
    std::fs::write(
        &suite,
        format!("name: tiny\nepisodes:\n{}", listed.concat()),
    )
    .unwrap();
    suite
}

fn direct_eval(suite: &Path, out: &Path) -> Vec<EpisodeRecord> {
    let o = Command::new(BIN)
        .arg("eval")
        .arg(suite)
        .arg("--out")
        .arg(out)
        .args(EVAL_FLAGS.split(' '))
        .args(["--jobs", "2", "--quiet"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    read_results(out).unwrap()
}

/// sbatch takes `#SBATCH` lines only before the first command, and needs a `#!` line.
fn assert_sbatch_header(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        text.starts_with("#!/bin/bash\n"),
        "{}: no #! line",
        path.display()
    );
    let first_command = text
        .lines()
        .position(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .unwrap();
    let late: Vec<&str> = text
        .lines()
        .skip(first_command)
        .filter(|l| l.starts_with("#SBATCH"))
        .collect();
    assert!(
        late.is_empty(),
        "{}: ignored by sbatch: {late:?}",
        path.display()
    );
}

fn slurm_recipe(suite: &Path, tmp: &Path) -> PathBuf {
    let slurm = root().join("examples/slurm");
    for f in ["eval-array.sbatch", "merge.sbatch"] {
        assert_sbatch_header(&slurm.join(f));
    }
    let text = std::fs::read_to_string(slurm.join("eval-array.sbatch")).unwrap();
    assert!(text.contains("#SBATCH --array="), "no default --array");
    let state = tmp.join("slurm-state");
    std::fs::create_dir_all(&state).unwrap();
    let sbatch = tmp.join("sbatch");
    std::fs::write(&sbatch, SBATCH_STAND_IN).unwrap();
    std::fs::set_permissions(&sbatch, std::fs::Permissions::from_mode(0o755)).unwrap();
    let out = tmp.join("slurm-out");
    // From another folder, with no harnessvln on PATH.
    let elsewhere = tmp.join("elsewhere");
    std::fs::create_dir_all(&elsewhere).unwrap();
    let o = Command::new("bash")
        .arg(slurm.join("submit.sh"))
        .arg(suite)
        .arg(&out)
        .arg("2")
        .current_dir(&elsewhere)
        .env("PATH", path_without_harnessvln())
        .env("SBATCH", &sbatch)
        .env("SBATCH_STATE", &state)
        .env("HARNESSVLN_BIN", BIN)
        .env("HARNESSVLN_EVAL_FLAGS", EVAL_FLAGS)
        .output()
        .unwrap();
    let log =
        |id: &str| std::fs::read_to_string(state.join(format!("{id}.log"))).unwrap_or_default();
    assert!(
        o.status.success(),
        "submit.sh failed: {}\n{}",
        String::from_utf8_lossy(&o.stderr),
        log("4001")
    );
    let status = |id: &str| std::fs::read_to_string(state.join(format!("{id}.status"))).unwrap();
    assert_eq!(status("4001").trim(), "ok", "array job:\n{}", log("4001"));
    assert_eq!(status("4002").trim(), "ok", "merge job:\n{}", log("4002"));
    assert!(
        std::fs::read_to_string(state.join("4002.script"))
            .unwrap()
            .contains("merge.sbatch"),
        "the second job is the merge"
    );
    for i in 0..2 {
        assert!(
            out.join(format!("shard-{i}/results.jsonl")).is_file(),
            "shard {i}"
        );
    }
    out.join("merged")
}

/// The containers' `bash -c` scripts and environment of a Job manifest.
fn container(manifest: &Yaml) -> (String, Vec<(String, String)>) {
    let c = &manifest["spec"]["template"]["spec"]["containers"][0];
    assert_eq!(c["command"][0].as_str(), Some("/bin/bash"));
    let script = c["args"][0].as_str().expect("args[0] script").to_string();
    let env = c["env"]
        .as_sequence()
        .into_iter()
        .flatten()
        .map(|e| {
            (
                e["name"].as_str().unwrap().to_string(),
                e["value"].as_str().unwrap_or("").to_string(),
            )
        })
        .collect();
    (script, env)
}

fn read_manifest(name: &str) -> Yaml {
    let path = root().join("examples/k8s").join(name);
    serde_yaml::from_str(&std::fs::read_to_string(&path).unwrap())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn run_container(script: &str, env: &[(String, String)], extra: &[(&str, String)]) {
    let mut c = Command::new("bash");
    c.arg("-c")
        .arg(script)
        .current_dir(std::env::temp_dir())
        .env("PATH", path_without_harnessvln());
    for (k, v) in env {
        c.env(k, v);
    }
    for (k, v) in extra {
        c.env(k, v);
    }
    let o = c.output().unwrap();
    assert!(
        o.status.success(),
        "container failed:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn k8s_recipe(suite: &Path, tmp: &Path) -> PathBuf {
    let eval = read_manifest("eval-indexed-job.yaml");
    assert_eq!(eval["kind"].as_str(), Some("Job"));
    assert_eq!(eval["spec"]["completionMode"].as_str(), Some("Indexed"));
    let (script, env) = container(&eval);
    let shards_in_manifest: u64 = env
        .iter()
        .find(|(k, _)| k == "SHARDS")
        .map(|(_, v)| v.parse().unwrap())
        .expect("SHARDS");
    assert_eq!(
        eval["spec"]["completions"].as_u64(),
        Some(shards_in_manifest)
    );
    assert_eq!(
        eval["spec"]["parallelism"].as_u64(),
        Some(shards_in_manifest)
    );
    let results = tmp.join("k8s-results");
    let shards = 2;
    let project = root().display().to_string();
    for index in 0..shards {
        run_container(
            &script,
            &env,
            &[
                ("JOB_COMPLETION_INDEX", index.to_string()),
                ("SHARDS", shards.to_string()),
                ("HARNESSVLN_PROJECT", project.clone()),
                ("HARNESSVLN_BIN", BIN.to_string()),
                ("RESULTS", results.display().to_string()),
                ("SUITE", suite.display().to_string()),
                ("HARNESSVLN_EVAL_FLAGS", EVAL_FLAGS.to_string()),
            ],
        );
    }
    let merge = read_manifest("merge-job.yaml");
    let (script, env) = container(&merge);
    run_container(
        &script,
        &env,
        &[
            ("HARNESSVLN_PROJECT", project),
            ("HARNESSVLN_BIN", BIN.to_string()),
            ("RESULTS", results.display().to_string()),
        ],
    );
    results.join("merged")
}

#[test]
fn slurm_and_kubernetes_recipes_give_the_results_of_a_direct_eval() {
    let tmp = temp_dir("cluster");
    let suite = tiny_suite(&tmp);
    let direct = direct_eval(&suite, &tmp.join("direct"));
    assert_eq!(direct.len(), 3);

    let slurm = slurm_recipe(&suite, &tmp);
    assert_eq!(
        comparable(&read_results(&slurm).unwrap()),
        comparable(&direct)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(slurm.join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(
        summary["provenance"]["suite_episodes"]
            .as_array()
            .map(Vec::len),
        Some(3)
    );

    let k8s = k8s_recipe(&suite, &tmp);
    assert_eq!(
        comparable(&read_results(&k8s).unwrap()),
        comparable(&direct)
    );
}
