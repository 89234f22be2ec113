//! Helpers for the system tests: where the repository and its binaries are,
//! the edges a dataflow declares, and running one with `dora run`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("tests/ is in the repo").to_path_buf()
}

/// A release binary of the workspace (built by `cargo build --release --workspace`).
pub fn binary(name: &str) -> PathBuf {
    let p = repo_root().join("target/release").join(name);
    assert!(p.exists(), "{} missing: run `scripts/test` (it builds the workspace first)", p.display());
    p
}

/// Every input of a dataflow: `(target, input id, source, spec)`, where
/// target is a node id or `node/operator` for the operators of a runtime
/// node, source the full `node[/operator]/output` (or `dora/…` timer) and
/// spec the input's own YAML (a string or `{source, queue_size, …}`).
pub fn inputs(dataflow: &serde_yaml::Value) -> Vec<(String, String, String, serde_yaml::Value)> {
    let mut out = Vec::new();
    let mut add = |target: String, inputs: &serde_yaml::Value| {
        for (input, spec) in inputs.as_mapping().cloned().unwrap_or_default() {
            let source = spec.as_str().or_else(|| spec["source"].as_str()).unwrap_or_default().to_string();
            out.push((target.clone(), input.as_str().unwrap_or_default().to_string(), source, spec));
        }
    };
    for node in dataflow["nodes"].as_sequence().into_iter().flatten() {
        let id = node["id"].as_str().unwrap_or_default();
        add(id.to_string(), &node["inputs"]);
        for op in node["operators"].as_sequence().into_iter().flatten() {
            add(format!("{id}/{}", op["id"].as_str().unwrap_or_default()), &op["inputs"]);
        }
    }
    out
}

/// `(target, input id, source, source output)` for every input, where a
/// target or source is a node id, or an operator's id for the operators of
/// a runtime node (`node/operator/output`): the names their
/// `EYERAC_SUMMARY` lines carry.
pub fn edges(dataflow: &serde_yaml::Value) -> Vec<(String, String, String, String)> {
    inputs(dataflow)
        .into_iter()
        // Timers are not edges between components.
        .filter(|(_, _, source, _)| !source.starts_with("dora/"))
        .map(|(target, input, source, _)| {
            let operator = |name: &str| name.rsplit('/').next().unwrap_or(name).to_string(); // node/operator → operator
            let (src, src_out) = source.rsplit_once('/').unwrap_or((source.as_str(), ""));
            (operator(&target), input, operator(src), src_out.to_string())
        })
        .collect()
}

pub struct DataflowRun {
    pub output: String,
    pub success: bool,
    /// `EYERAC_SUMMARY` of each node that printed one, by node id.
    pub summaries: BTreeMap<String, serde_json::Value>,
}

impl DataflowRun {
    /// What follows `tag` (e.g. `"CURSOR_DRIVER_CUES "`) on every output
    /// line that has it: the scripted peers' reports.
    pub fn tagged(&self, tag: &str) -> Vec<&str> {
        self.output.lines().filter_map(|l| l.split(tag).nth(1)).collect()
    }

    /// The run's decisions, for a failure's message: the gaze cursor's cues
    /// and drops, the matcher's verdicts, the localizer's goals and
    /// refusals (a CI log keeps only the head of a long output, which is
    /// the nodes starting).
    pub fn decisions(&self) -> String {
        const SAID: [&str; 5] = ["gaze-cursor: cue ", "gaze-cursor] dropped", "matcher: selection ", "localizer: goal", "localizer] dropped"];
        let lines: Vec<&str> = self.output.lines().filter(|l| SAID.iter().any(|s| l.contains(s))).collect();
        let skipped = lines.len().saturating_sub(80);
        format!("{} decision lines{}:\n{}", lines.len(), if skipped > 0 { format!(" (the first {skipped} left out)") } else { String::new() }, lines[skipped..].join("\n"))
    }

    /// The host start time of each load of `operator`, from its
    /// `<operator>: loaded … started <t>` line (one per hot swap, plus the first).
    pub fn loads(&self, operator: &str) -> Vec<f64> {
        self.tagged(&format!("{operator}: loaded ")).iter().filter_map(|l| l.rsplit("started ").next()?.trim().parse().ok()).collect()
    }
}

/// A copy of `dataflow` (next to it, so relative paths and `types/` resolve
/// the same) without its `build:` steps — the test command builds first —
/// and with `deploy: {machine}` set for the nodes in `placement`.
fn test_copy(dataflow: &str, placement: &[(&str, &str)]) -> PathBuf {
    let root = repo_root();
    let original = root.join(dataflow);
    let text = std::fs::read_to_string(&original).unwrap_or_else(|e| panic!("{dataflow}: {e}"));
    let mut yaml: serde_yaml::Value = serde_yaml::from_str(&text).expect("dataflow YAML");
    for node in yaml["nodes"].as_sequence_mut().into_iter().flatten() {
        let id = node["id"].as_str().unwrap_or_default().to_string();
        if let Some(m) = node.as_mapping_mut() {
            m.remove("build");
            // Operators of a runtime node carry their own `build:`.
            for op in m.get_mut("operators").and_then(|o| o.as_sequence_mut()).into_iter().flatten() {
                if let Some(op) = op.as_mapping_mut() {
                    op.remove("build");
                }
            }
            if let Some((_, machine)) = placement.iter().find(|(n, _)| *n == id) {
                let mut deploy = serde_yaml::Mapping::new();
                deploy.insert("machine".into(), (*machine).into());
                m.insert("deploy".into(), serde_yaml::Value::Mapping(deploy));
            }
        }
    }
    // Its own Capture port where it simulates one: the last run's
    // simulator may still hold the default's for a moment.
    if yaml["nodes"].as_sequence().into_iter().flatten().any(|n| n["id"].as_str() == Some("pupil-capture-sim")) {
        eyerac_sim::capture::use_free_capture_port(&mut yaml).unwrap_or_else(|e| panic!("{dataflow}: {e}"));
    }
    let name = original.file_name().expect("a file").to_string_lossy().to_string();
    // Unique per run: dora remembers how a dataflow file was last started
    // (a local `dora run` build is refused by a coordinator).
    static RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = RUNS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let copy = original.with_file_name(format!(".test-{}-{n}-{name}", std::process::id()));
    std::fs::write(&copy, serde_yaml::to_string(&yaml).unwrap()).unwrap();
    copy
}

fn finish_run(output: String, success: bool) -> DataflowRun {
    let mut summaries = BTreeMap::new();
    for line in output.lines() {
        if let Some(v) = eyerac::telemetry::parse_summary(line)
            && let Some(node) = v["node"].as_str()
        {
            summaries.insert(node.to_string(), v.clone());
        }
    }
    DataflowRun { output, success, summaries }
}

/// Waits for `child` with a watchdog: killed `grace` after `duration`.
fn wait_bounded(child: std::process::Child, deadline: Duration) -> std::process::Output {
    let pid = child.id();
    let watchdog = std::thread::spawn(move || {
        let start = Instant::now();
        while start.elapsed() < deadline {
            std::thread::sleep(Duration::from_millis(200));
            if !Path::new(&format!("/proc/{pid}")).exists() {
                return;
            }
        }
        let _ = Command::new("kill").arg("-9").arg(pid.to_string()).status();
    });
    let out = child.wait_with_output().expect("dora");
    let _ = watchdog.join();
    out
}

fn text_of(out: &std::process::Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr))
}

/// Runs `dataflow` (a path relative to the repo root) with `dora run`
/// for `duration`, with extra `env`.
pub fn run_dataflow(dataflow: &str, duration: Duration, env: &[(&str, &str)]) -> DataflowRun {
    let copy = test_copy(dataflow, &[]);
    let mut cmd = Command::new("dora");
    cmd.current_dir(repo_root()).arg("run").arg(&copy).arg("--stop-after").arg(format!("{}s", duration.as_secs())).stdout(Stdio::piped()).stderr(Stdio::piped());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let child = cmd.spawn().expect("`dora` on PATH (scripts/setup puts it there)");
    let out = wait_bounded(child, duration + Duration::from_secs(60));
    let _ = std::fs::remove_file(&copy);
    finish_run(text_of(&out), out.status.success())
}

fn free_port() -> u16 {
    eyerac_sim::capture::free_loopback_port().expect("a free port")
}

/// Runs `dataflow` across a coordinator and one daemon per machine id of
/// `placement` (node id → machine id), all on loopback with their own
/// ports, for `duration`; then stops it and tears the daemons down.
pub fn run_distributed(dataflow: &str, placement: &[(&str, &str)], duration: Duration, env: &[(&str, &str)]) -> DataflowRun {
    run_on_daemons(dataflow, placement, duration, env, &[]).0
}

/// A dora CLI command run at some point of a dataflow's run (after `at`),
/// with `--dataflow NAME --coordinator-port PORT` appended, e.g.
/// `["node", "restart", "gaze-cursor"]`.
pub struct Action<'a> {
    pub at: Duration,
    /// Done first (e.g. put a new model file in place).
    pub prepare: Option<&'a dyn Fn()>,
    pub args: &'a [&'a str],
}

/// [`run_distributed`] with `actions` during the run (an empty `placement`:
/// one daemon). Also the host time (Unix s) at which each action returned
/// and its output.
pub fn run_on_daemons(dataflow: &str, placement: &[(&str, &str)], duration: Duration, env: &[(&str, &str)], actions: &[Action]) -> (DataflowRun, Vec<(f64, String)>) {
    let copy = test_copy(dataflow, placement);
    let port = free_port().to_string();
    let zenoh = format!("tcp/127.0.0.1:{}", free_port());
    let mut machines: Vec<&str> = placement.iter().map(|(_, m)| *m).collect();
    machines.sort();
    machines.dedup();
    let spawn_with = |args: &[&str], out: fn() -> Stdio| -> std::process::Child {
        let mut cmd = Command::new("dora");
        cmd.current_dir(repo_root()).args(args).stdout(out()).stderr(out());
        for (k, v) in env {
            cmd.env(k, v);
        }
        cmd.spawn().expect("`dora` on PATH (scripts/setup puts it there)")
    };
    let spawn = |args: &[&str]| spawn_with(args, Stdio::piped);
    // Coordinator and daemons log on their own: not read, so not piped (a
    // full pipe would stall them).
    let spawn_quiet = |args: &[&str]| spawn_with(args, Stdio::null);
    // Its own state in memory: the default store (~/.dora/coordinator.redb)
    // is locked by any other coordinator, e.g. a test running alongside.
    let coordinator = spawn_quiet(&["coordinator", "--interface", "127.0.0.1", "--port", &port, "--store", "memory"]);
    // Up when it accepts connections (a loaded machine takes seconds).
    let up = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port.parse::<u16>().expect("a port"))).is_err() && up.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(100));
    }
    let daemon_ids: Vec<Option<&str>> = if machines.is_empty() { vec![None] } else { machines.iter().map(|m| Some(*m)).collect() };
    let daemons: Vec<std::process::Child> = daemon_ids
        .iter()
        .map(|m| {
            let listen = free_port().to_string();
            let mut args = vec!["daemon", "--coordinator-port", &port, "--local-listen-port", &listen, "--zenoh-peer", &zenoh];
            if let Some(m) = m {
                args.extend(["--machine-id", m]);
            }
            spawn_quiet(&args)
        })
        .collect();
    // Started when every daemon has registered with the coordinator.
    let registered = || -> bool {
        let Ok(out) = Command::new("dora").args(["cluster", "status", "--coordinator-port", &port]).output() else { return false };
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        let rows: Vec<&str> = text.lines().filter(|l| l.contains(" ago")).collect();
        rows.len() >= daemon_ids.len() && daemon_ids.iter().flatten().all(|m| rows.iter().any(|r| r.starts_with(&format!("{m}-"))))
    };
    let since = Instant::now();
    while !registered() && since.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(200));
    }
    let name = format!("test-{}", std::process::id());
    let mut start = vec!["start".to_string(), copy.to_string_lossy().into_owned(), "--name".into(), name.clone(), "--coordinator-port".into(), port.clone(), "--attach".into()];
    for (k, v) in env {
        start.push("--env".into());
        start.push(format!("{k}={v}"));
    }
    let started = spawn(&start.iter().map(String::as_str).collect::<Vec<_>>());
    let t0 = Instant::now();
    let mut done = Vec::new();
    for a in actions {
        if let Some(wait) = a.at.checked_sub(t0.elapsed()) {
            std::thread::sleep(wait);
        }
        if let Some(prepare) = a.prepare {
            prepare();
        }
        let mut args: Vec<&str> = a.args.to_vec();
        args.extend(["--dataflow", &name, "--coordinator-port", &port]);
        let out = wait_bounded(spawn(&args), Duration::from_secs(30));
        let at = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64());
        done.push((at, text_of(&out)));
    }
    if let Some(wait) = duration.checked_sub(t0.elapsed()) {
        std::thread::sleep(wait);
    }
    let stop = spawn(&["stop", "--name", &name, "--coordinator-port", &port, "--grace-duration", "5s"]);
    let stop_out = wait_bounded(stop, Duration::from_secs(30));
    let out = wait_bounded(started, Duration::from_secs(30));
    let down = spawn(&["down", "--coordinator-port", &port]);
    let _ = wait_bounded(down, Duration::from_secs(20));
    for mut c in daemons.into_iter().chain([coordinator]) {
        let _ = c.kill();
        let _ = c.wait();
    }
    let _ = std::fs::remove_file(&copy);
    let output = text_of(&out) + &text_of(&stop_out);
    (finish_run(output, out.status.success() && stop_out.status.success()), done)
}
