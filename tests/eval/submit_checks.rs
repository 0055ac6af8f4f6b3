//! The cluster submit scripts check before they queue: a missing suite, an unwritable output
//! folder, a wrong argument count or a missing binary is refused before `sbatch` (or
//! `kubectl`) is called; extra scheduler options, memory and CPUs reach the calls. The
//! scheduler here is a stub on PATH that records its calls and queues nothing.

use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::common::scenario_run::{root, temp_dir};

const BIN: &str = env!("CARGO_BIN_EXE_harnessvln");

/// A scheduler command that appends its arguments (one call per line) to `$STUB_LOG` and
/// prints a job id like `sbatch --parsable`.
const RECORDING_STUB: &str = r#"#!/bin/bash
echo "$*" >> "$STUB_LOG"
echo 5001
"#;

struct Stub {
    dir: PathBuf,
    log: PathBuf,
}

impl Stub {
    fn new(tmp: &Path, name: &str) -> Self {
        let dir = tmp.join("bin");
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, RECORDING_STUB).unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
        Self {
            dir,
            log: tmp.join(format!("{name}.calls")),
        }
    }

    fn calls(&self) -> Vec<String> {
        std::fs::read_to_string(&self.log)
            .unwrap_or_default()
            .lines()
            .map(str::to_string)
            .collect()
    }

    fn path_env(&self) -> String {
        format!(
            "{}:{}",
            self.dir.display(),
            std::env::var("PATH").unwrap_or_default()
        )
    }
}

fn slurm_submit(stub: &Stub, bin: &str, args: &[&str]) -> Output {
    Command::new("bash")
        .arg(root().join("examples/slurm/submit.sh"))
        .args(args)
        .env("PATH", stub.path_env())
        .env("STUB_LOG", &stub.log)
        .env("HARNESSVLN_BIN", bin)
        .env_remove("SBATCH")
        .env_remove("HARNESSVLN_MEM")
        .env_remove("HARNESSVLN_CPUS")
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn refused_before_queueing(stub: &Stub, o: &Output, says: &str) {
    assert!(!o.status.success(), "accepted: {}", stderr(o));
    assert!(stderr(o).contains(says), "{:?} not in: {}", says, stderr(o));
    assert!(
        stub.calls().is_empty(),
        "sbatch was called: {:?}",
        stub.calls()
    );
}

#[test]
fn slurm_submit_refuses_bad_arguments_before_sbatch_is_called() {
    let tmp = temp_dir("submit-refuse");
    let stub = Stub::new(&tmp, "sbatch");
    let out = tmp.join("out");
    let out_s = out.to_str().unwrap();
    // The suite left out by mistake: `submit.sh OUT 4` takes OUT for the suite.
    let o = slurm_submit(&stub, BIN, &[out_s, "4"]);
    refused_before_queueing(&stub, &o, "suite");
    refused_before_queueing(&stub, &o, out_s);
    let suite = root().join("scenarios/smoke");
    let suite_s = suite.to_str().unwrap();
    let o = slurm_submit(&stub, BIN, &[suite_s, out_s, "zero"]);
    refused_before_queueing(&stub, &o, "SHARDS must be a positive number");
    let o = slurm_submit(&stub, BIN, &[suite_s, out_s, "2", "extra"]);
    refused_before_queueing(&stub, &o, "at most SUITE OUT SHARDS");
    let o = slurm_submit(&stub, BIN, &["--mem", "lots", suite_s, out_s, "2"]);
    refused_before_queueing(&stub, &o, "--mem must be a size");
    // An output path that is a file, and one under a read-only folder.
    std::fs::write(tmp.join("a-file"), "x").unwrap();
    let o = slurm_submit(&stub, BIN, &[suite_s, tmp.join("a-file").to_str().unwrap()]);
    refused_before_queueing(&stub, &o, "is not a folder");
    let locked = tmp.join("locked");
    std::fs::create_dir_all(&locked).unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o500)).unwrap();
    let blocked = locked.join("out");
    let o = slurm_submit(&stub, BIN, &[suite_s, blocked.to_str().unwrap()]);
    // Root writes through permission bits; then the folder is made and writable, and the
    // call goes through: only assert the refusal where the bits hold.
    if !o.status.success() {
        refused_before_queueing(&stub, &o, "output folder");
    }
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    let _ = std::fs::remove_file(&stub.log);
    let o = slurm_submit(&stub, "/nonexistent/harnessvln", &[suite_s, out_s, "2"]);
    refused_before_queueing(&stub, &o, "is not built");
}

#[test]
fn slurm_submit_passes_sbatch_options_memory_and_cpus_through() {
    let tmp = temp_dir("submit-pass");
    let stub = Stub::new(&tmp, "sbatch");
    let suite = root().join("scenarios/smoke");
    let out = tmp.join("out");
    let o = slurm_submit(
        &stub,
        BIN,
        &[
            "--mem",
            "4G",
            "--cpus=1",
            suite.to_str().unwrap(),
            out.to_str().unwrap(),
            "3",
            "--",
            "-p",
            "gpu",
            "--account",
            "lab42",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let calls = stub.calls();
    assert_eq!(calls.len(), 2, "{calls:?}");
    let (array, merge) = (&calls[0], &calls[1]);
    for want in [
        "--array=0-2",
        "--mem=4G",
        "--cpus-per-task=1",
        "-p gpu --account lab42",
    ] {
        assert!(array.contains(want), "{want} not in {array}");
    }
    assert!(array.ends_with("eval-array.sbatch"), "{array}");
    assert!(merge.contains("--dependency=afterok:5001"), "{merge}");
    assert!(merge.contains("-p gpu --account lab42"), "{merge}");
    assert!(merge.ends_with("merge.sbatch"), "{merge}");
    assert!(out.is_dir(), "the output folder is made before queueing");

    // Today's values stay the defaults.
    let _ = std::fs::remove_file(&stub.log);
    let o = slurm_submit(
        &stub,
        BIN,
        &[suite.to_str().unwrap(), out.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let calls = stub.calls();
    assert!(calls[0].contains("--array=0-7"), "{calls:?}");
    assert!(
        calls[0].contains("--mem=8G") && calls[0].contains("--cpus-per-task=2"),
        "{calls:?}"
    );
}

#[test]
fn kubernetes_submit_checks_kubectl_and_passes_its_options() {
    let tmp = temp_dir("submit-k8s");
    let script = root().join("examples/k8s/submit.sh");
    // No kubectl anywhere: refused before anything is applied.
    let o = Command::new("bash")
        .arg(&script)
        .env("KUBECTL", tmp.join("no-such-kubectl"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no-such-kubectl"), "{}", stderr(&o));
    let o = Command::new("bash")
        .arg(&script)
        .arg("--context")
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(stderr(&o).contains("after --"), "{}", stderr(&o));

    // A kubectl that says every Job completed: the options reach each call.
    let stub = Stub::new(&tmp, "kubectl");
    let kubectl = stub.dir.join("kubectl");
    std::fs::write(
        &kubectl,
        "#!/bin/bash\necho \"$*\" >> \"$STUB_LOG\"\ncase \"$*\" in *' get job '*) echo 'Complete ' ;; esac\n",
    )
    .unwrap();
    let o = Command::new("bash")
        .arg(&script)
        .args(["--", "--context", "lab", "-n", "vln"])
        .env("PATH", stub.path_env())
        .env("STUB_LOG", &stub.log)
        .env_remove("KUBECTL")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let calls = stub.calls();
    assert!(calls.len() >= 4, "{calls:?}");
    for c in &calls {
        assert!(c.starts_with("--context lab -n vln "), "{c}");
    }
    assert!(
        calls
            .iter()
            .any(|c| c.contains("apply -f") && c.ends_with("merge-job.yaml"))
    );
}
