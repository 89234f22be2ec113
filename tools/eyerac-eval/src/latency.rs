//! `eyerac-eval latency`: the chain's time from decision to goal at camera
//! rate, and what it costs. Each scenario runs through the embedded
//! dataflow (`run_case`), with the trained detectors in the loop and both
//! simulators out of the measurement: the Capture simulator casts the
//! frames of whole passes of the gaze script ahead and serves them in a
//! loop (`SIM_PRERENDER_PASSES`), the robot camera develops its frames
//! ahead (`ROBOT_PRERENDER_FRAMES`). Figures, over every sent selection:
//! decision (dwell complete) → goal and its stages, the age of the robot
//! frame the match used, CPU cores per node in the steady window (first
//! selection to stop) and peak memory; into OUT/summary.json, OUT/report.md
//! and OUT/latency.png.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use eyerac_evaluation::{Record, Spread};
use eyre::WrapErr;
use serde::Serialize;

use crate::{Detectors, RunCase, commit_of, plot, run_case};

/// Stand-ins for the hardware, and the evaluation's recorder: not the chain.
/// (MuJoCo is the arm's digital twin here; a real arm's driver takes its place.)
const NOT_CHAIN: [&str; 4] = ["pupil-capture-sim", "robot-camera-sim", "openarm-mujoco", "eval-recorder"];
/// The paper's selection → message time, ms (its own system and hardware).
const PAPER_MS: f64 = 260.0;
/// A decision needed a newer robot frame than the one matched on where that
/// one was taken this many frame periods before the dwell completed: the
/// frames after it had time to be detected but were not used.
const STALE_PERIODS: f64 = 3.0;

pub struct Plan<'a> {
    pub root: &'a Path,
    pub scenarios: Vec<PathBuf>,
    pub selections: usize,
    pub fps: f64,
    pub passes: u32,
    pub robot_frames: u64,
    pub detectors: Detectors,
    pub robot_task_s: f64,
    pub extra: Vec<(String, String, String)>,
    pub out: &'a Path,
}

/// One node's cost: CPU cores in the steady window (mean over the cases)
/// and its peak resident memory (the largest), MB.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct NodeCost {
    pub node: String,
    pub cores: f64,
    pub peak_rss_mb: f64,
    pub in_chain: bool,
}

#[derive(Debug, Clone, Serialize)]
pub struct CaseLatency {
    pub case: String,
    pub selections: usize,
    pub sent: usize,
    pub false_sends: usize,
    pub decision_to_goal_ms: Spread,
}

#[derive(Debug, Serialize)]
pub struct Summary {
    /// Dwell complete → goal at the arm, over every sent selection.
    pub decision_to_goal_ms: Spread,
    pub dwell_to_selection_ms: Spread,
    pub selection_to_match_ms: Spread,
    pub match_to_goal_ms: Spread,
    /// How old the robot frame the primary match used was when the dwell
    /// completed (negative: taken after it).
    pub robot_frame_age_ms: Spread,
    /// Sent selections measured, and selections made.
    pub selections: usize,
    pub selections_made: usize,
    pub false_sends: usize,
    pub fps: f64,
    pub detector: String,
    /// The chain's nodes (all but the simulators and the recorder) in the
    /// steady window, summed.
    pub cpu_cores_used: f64,
    /// The chain's peak resident memory plus the dora daemon's, MB.
    pub rss_mb_total: f64,
    /// Decisions whose robot frame was older than `STALE_PERIODS` frame
    /// periods: a newer frame was needed and not there.
    pub dropped_needed_frames: usize,
    pub nodes: Vec<NodeCost>,
    /// Every node's counted drops and skipped frames (its `EYERAC_SUMMARY`
    /// line's `dropped` and `events`), summed over the cases, by dora node id.
    pub counted: BTreeMap<String, BTreeMap<String, u64>>,
    /// Each node input's queue as its node took from it (the nodes that
    /// can see it: `EYERAC_QUEUES` lines), summed over the cases: events
    /// taken, taken with others waiting behind, dropped by dora on overflow.
    pub queues: BTreeMap<String, BTreeMap<String, eyerac::telemetry::QueueStats>>,
    pub cases: Vec<CaseLatency>,
    pub paper_selection_to_message_ms: f64,
    pub command: String,
    pub commit: String,
}

/// Host time each selection's dwell completed, by selection id.
fn dwell_ends(records: &[Record]) -> BTreeMap<u64, f64> {
    records.iter().filter_map(|r| if let Record::Selection { selection_id, dwell_end_host, .. } = r { Some((*selection_id, *dwell_end_host)) } else { None }).collect()
}

/// The age at the decision of the robot frame each primary match used, ms.
pub fn robot_frame_ages_ms(records: &[Record]) -> Vec<f64> {
    let ends = dwell_ends(records);
    records
        .iter()
        .filter_map(|r| match r {
            Record::Match { selection_id, role, robot_frame_host, .. } if role == "primary" && *robot_frame_host > 0.0 => ends.get(selection_id).map(|end| (end - robot_frame_host) * 1e3),
            _ => None,
        })
        .collect()
}

/// Per node over the cases: mean steady cores, largest peak memory.
pub fn node_costs(cases: &[Vec<crate::procs::NodeUsage>]) -> Vec<NodeCost> {
    let mut by: BTreeMap<String, (Vec<f64>, f64)> = BTreeMap::new();
    for usage in cases {
        for u in usage {
            let e = by.entry(u.node.clone()).or_default();
            if let Some(c) = u.cores_steady {
                e.0.push(c);
            }
            e.1 = e.1.max(u.peak_rss_mb);
        }
    }
    by.into_iter()
        .map(|(node, (cores, rss))| NodeCost {
            in_chain: !NOT_CHAIN.contains(&node.as_str()) && node != "dora",
            cores: if cores.is_empty() { f64::NAN } else { cores.iter().sum::<f64>() / cores.len() as f64 },
            peak_rss_mb: rss,
            node,
        })
        .collect()
}

/// The drops and events of each node's `EYERAC_SUMMARY` line in a `dora
/// run` log, by the dora node id that printed it (`… stdout <id>: EYERAC_SUMMARY {…}`).
pub fn counted_in_log(log: &str) -> BTreeMap<String, BTreeMap<String, u64>> {
    let mut out: BTreeMap<String, BTreeMap<String, u64>> = BTreeMap::new();
    for line in log.lines() {
        let Some(v) = eyerac::telemetry::parse_summary(line) else { continue };
        let Some(id) = line.split(eyerac::telemetry::SUMMARY_PREFIX).next().and_then(|head| head.trim_end().strip_suffix(':')).and_then(|head| head.split_whitespace().last()) else { continue };
        let e = out.entry(id.to_string()).or_default();
        for key in ["dropped", "events"] {
            for (reason, n) in v[key].as_object().into_iter().flatten() {
                *e.entry(reason.clone()).or_default() += n.as_u64().unwrap_or(0);
            }
        }
    }
    out.retain(|_, m| !m.is_empty());
    out
}

/// Each node input's queue totals over the `EYERAC_QUEUES` lines of a log
/// (one line a period), by the node's own name.
pub fn queues_in_log(log: &str) -> BTreeMap<String, BTreeMap<String, eyerac::telemetry::QueueStats>> {
    let mut out: BTreeMap<String, BTreeMap<String, eyerac::telemetry::QueueStats>> = BTreeMap::new();
    for v in log.lines().filter_map(eyerac::telemetry::parse_queues) {
        let Some(node) = v["node"].as_str() else { continue };
        for (input, q) in v["inputs"].as_object().into_iter().flatten() {
            let n = |k: &str| q[k].as_u64().unwrap_or(0);
            out.entry(node.to_string()).or_default().entry(input.clone()).or_default().add(&eyerac::telemetry::QueueStats { taken: n("taken"), behind: n("behind"), dropped: n("dropped") });
        }
    }
    out
}

/// The figures of the cases run (`logs`: each case's `dora run` log).
pub fn summarize(runs: &[RunCase], logs: &[String], fps: f64, command: String, commit: String) -> Summary {
    let mut counted: BTreeMap<String, BTreeMap<String, u64>> = BTreeMap::new();
    let mut queues: BTreeMap<String, BTreeMap<String, eyerac::telemetry::QueueStats>> = BTreeMap::new();
    for log in logs {
        for (node, inputs) in queues_in_log(log) {
            for (input, q) in inputs {
                queues.entry(node.clone()).or_default().entry(input).or_default().add(&q);
            }
        }
        for (node, m) in counted_in_log(log) {
            let e = counted.entry(node).or_default();
            for (reason, n) in m {
                *e.entry(reason).or_default() += n;
            }
        }
    }
    let sent: Vec<&eyerac_evaluation::Outcome> = runs.iter().flat_map(|r| r.outcomes.iter()).filter(|o| o.sent).collect();
    let col = |f: &dyn Fn(&eyerac_evaluation::Outcome) -> Option<f64>| Spread::of(&sent.iter().filter_map(|o| f(o)).collect::<Vec<_>>());
    let ages: Vec<f64> = runs.iter().flat_map(|r| robot_frame_ages_ms(&r.records)).collect();
    let nodes = node_costs(&runs.iter().map(|r| r.saved.nodes.clone()).collect::<Vec<_>>());
    let chain = nodes.iter().filter(|n| n.in_chain);
    let cpu_cores_used = chain.clone().map(|n| n.cores).filter(|c| c.is_finite()).sum();
    let rss_mb_total = chain.map(|n| n.peak_rss_mb).sum::<f64>() + nodes.iter().find(|n| n.node == "dora").map_or(0.0, |n| n.peak_rss_mb);
    let stale_ms = STALE_PERIODS * 1e3 / fps;
    let detectors: std::collections::BTreeSet<&str> = runs.iter().map(|r| r.saved.detector.as_str()).collect();
    Summary {
        decision_to_goal_ms: col(&|o| o.total_ms),
        dwell_to_selection_ms: col(&|o| Some(o.selection_ms)),
        selection_to_match_ms: col(&|o| o.match_ms),
        match_to_goal_ms: col(&|o| o.goal_ms),
        robot_frame_age_ms: Spread::of(&ages),
        selections: sent.len(),
        selections_made: runs.iter().map(|r| r.outcomes.len()).sum(),
        false_sends: runs.iter().flat_map(|r| r.outcomes.iter()).filter(|o| o.sent && !o.correct).count(),
        fps,
        detector: detectors.into_iter().collect::<Vec<_>>().join("; "),
        cpu_cores_used,
        rss_mb_total,
        dropped_needed_frames: ages.iter().filter(|a| **a > stale_ms).count(),
        nodes,
        counted,
        queues,
        cases: runs
            .iter()
            .map(|r| CaseLatency {
                case: r.saved.summary["case"].as_str().unwrap_or_default().to_string(),
                selections: r.outcomes.len(),
                sent: r.outcomes.iter().filter(|o| o.sent).count(),
                false_sends: r.outcomes.iter().filter(|o| o.sent && !o.correct).count(),
                decision_to_goal_ms: Spread::of(&r.outcomes.iter().filter_map(|o| o.total_ms).collect::<Vec<_>>()),
            })
            .collect(),
        paper_selection_to_message_ms: PAPER_MS,
        command,
        commit,
    }
}

fn ms(s: &Spread) -> String {
    let f = |v: f64| if v.is_finite() { format!("{v:.0}") } else { "—".into() };
    format!("{} | {} | {} | {}", s.n, f(s.p50), f(s.p95), f(s.p99))
}

/// The report's text.
pub fn markdown(s: &Summary) -> String {
    let mut md = String::from("# Latency: decision → goal at camera rate\n\n");
    md += &format!("Produced by `{}`{}.\n\n", s.command, if s.commit.is_empty() { String::new() } else { format!(", at commit {}", s.commit) });
    md += &format!(
        "Both cameras at {} fps; detectors: {}. The simulators are out of the measurement: the Capture simulator casts the frames of whole passes of the gaze script before the run and serves them in a loop, the robot camera develops its frames ahead. ",
        s.fps, s.detector
    );
    md += "Decision = the dwell completes (the gaze cursor's `dwell_end_host`); goal = the task goal reaches the arm (the recorder's arrival time). The live view is left out of these dataflows; the chain is every node but the simulators (the two cameras' and the arm's MuJoCo twin) and the recorder.\n\n";
    md += "| stage, sent selections | n | p50 ms | p95 ms | p99 ms |\n|---|---|---|---|---|\n";
    for (name, sp) in [
        ("decision → goal", &s.decision_to_goal_ms),
        ("dwell complete → selection", &s.dwell_to_selection_ms),
        ("selection → match", &s.selection_to_match_ms),
        ("match → goal", &s.match_to_goal_ms),
        ("robot frame's age at the decision", &s.robot_frame_age_ms),
    ] {
        md += &format!("| {name} | {} |\n", ms(sp));
    }
    md += &format!("\nThe paper's system: {PAPER_MS:.0} ms from selection to message (SD 88.5). Sent {} of {} selections, {} false. ", s.selections, s.selections_made, s.false_sends);
    md += &format!("Decisions on a robot frame older than {STALE_PERIODS} frame periods: {}.\n\n", s.dropped_needed_frames);
    md += "| case | selections | sent | false | decision → goal n / p50 / p95 / p99 ms |\n|---|---|---|---|---|\n";
    for c in &s.cases {
        md += &format!("| {} | {} | {} | {} | {} |\n", c.case, c.selections, c.sent, c.false_sends, ms(&c.decision_to_goal_ms).replace(" | ", " / "));
    }
    md += &format!(
        "\nCost per node (CPU cores from the first selection to the stop, mean over the cases; peak resident memory): the chain {:.2} cores, {:.0} MB with the dora daemon.\n\n",
        s.cpu_cores_used, s.rss_mb_total
    );
    md += "| node | in the chain | cores | peak RSS MB | counted drops and skipped frames |\n|---|---|---|---|---|\n";
    for n in &s.nodes {
        let counted = s.counted.get(&n.node).map_or(String::new(), |m| m.iter().map(|(k, v)| format!("{k} {v}")).collect::<Vec<_>>().join(", "));
        md += &format!("| {} | {} | {:.2} | {:.0} | {counted} |\n", n.node, if n.in_chain { "yes" } else { "no" }, n.cores, n.peak_rss_mb);
    }
    md += "\nInputs whose node took a tenth or more of their events with others waiting, or that dora dropped on overflow (the nodes that see their queues; the operators do not):\n\n";
    md += "| node | input | taken | taken behind others | dropped by dora |\n|---|---|---|---|---|\n";
    for (node, inputs) in &s.queues {
        for (input, q) in inputs.iter().filter(|(_, q)| q.dropped > 0 || q.behind * 10 >= q.taken.max(1)) {
            md += &format!("| {node} | {input} | {} | {} | {} |\n", q.taken, q.behind, q.dropped);
        }
    }
    md
}

/// The saved case of `scenario` in `out` again, as `run_case` left it: its
/// records rescored against the scene as it was replayed.
fn saved_case(root: &Path, scenario: &Path, out: &Path) -> eyre::Result<RunCase> {
    use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
    let mut s = Scenario::load(scenario, &repo_root_of(scenario)).map_err(|e| eyre::eyre!(e))?;
    let slug = crate::case_slug(&s.spec.name);
    let path = out.join(format!("{slug}.json"));
    let saved: crate::SavedCase = serde_json::from_str(&std::fs::read_to_string(&path).wrap_err_with(|| format!("{}", path.display()))?)?;
    let embedded: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(root.join("dataflow.embedded.yml"))?)?;
    s.render_scale = crate::render_scale_of(&embedded).unwrap_or(1.0);
    if let Some(p) = saved.replay_passes {
        s.replay_every(p, saved.fps).map_err(|e| eyre::eyre!(e))?;
    }
    let records = eyerac_evaluation::first_selections(&crate::read_records(&out.join(format!("{slug}.records.jsonl")))?, saved.asked);
    let outcomes = crate::score_case(&s, &records, saved.fps)?;
    Ok(RunCase { outcomes, records, saved })
}

/// Writes the summary, report and plot of `runs` into `out`.
fn write(plan: &Plan, runs: &[RunCase], logs: &[String], command: String, commit: String) -> eyre::Result<Summary> {
    let fps = runs.first().map_or(plan.fps, |r| r.saved.fps);
    let summary = summarize(runs, logs, fps, command, commit);
    std::fs::write(plan.out.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    std::fs::write(plan.out.join("report.md"), markdown(&summary))?;
    let series: Vec<(String, Vec<f64>)> = runs.iter().map(|r| (r.saved.summary["case"].as_str().unwrap_or_default().to_string(), r.outcomes.iter().filter_map(|o| o.total_ms).collect())).collect();
    plot::latency_histogram(&plan.out.join("latency.png"), &series)?;
    println!("{}", markdown(&summary));
    Ok(summary)
}

/// The summary again from the cases saved in `plan.out` (after a change to
/// what it reports): nothing is run; the command that ran them is kept.
pub fn from_saved(plan: &Plan) -> eyre::Result<Summary> {
    let (mut runs, mut logs) = (Vec::new(), Vec::new());
    for sc in &plan.scenarios {
        let run = saved_case(plan.root, &sc.canonicalize().wrap_err_with(|| format!("{}", sc.display()))?, plan.out)?;
        let slug = crate::case_slug(run.saved.summary["case"].as_str().unwrap_or_default());
        logs.push(std::fs::read_to_string(plan.out.join(format!("{slug}.log"))).unwrap_or_default());
        runs.push(run);
    }
    // The figures are those of the run: its command and commit, not this one's.
    let (command, commit) = runs.first().map(|r| (r.saved.command.clone(), r.saved.commit.clone())).unwrap_or_default();
    write(plan, &runs, &logs, command, commit)
}

pub fn run(plan: &Plan) -> eyre::Result<Summary> {
    let mut extra = plan.extra.clone();
    extra.push(("pupil-capture-sim".into(), "SIM_PRERENDER_PASSES".into(), plan.passes.to_string()));
    extra.push(("robot-camera-sim".into(), "ROBOT_PRERENDER_FRAMES".into(), plan.robot_frames.to_string()));
    let (mut runs, mut logs) = (Vec::new(), Vec::new());
    for sc in &plan.scenarios {
        let path = sc.canonicalize().wrap_err_with(|| format!("{}", sc.display()))?;
        let run = run_case(plan.root, &path, Some(plan.selections), plan.out, plan.fps, plan.robot_task_s, &extra, plan.detectors)?;
        let slug = crate::case_slug(run.saved.summary["case"].as_str().unwrap_or_default());
        logs.push(std::fs::read_to_string(plan.out.join(format!("{slug}.log"))).unwrap_or_default());
        runs.push(run);
    }
    write(plan, &runs, &logs, std::env::args().collect::<Vec<_>>().join(" "), commit_of(plan.root))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::procs::NodeUsage;

    fn selection(id: u64, dwell_end: f64) -> Record {
        Record::Selection { rx: dwell_end + 0.02, selection_id: id, task: "drink".into(), frame_index: 1, pictogram: [0.0; 4], dwell_end_host: dwell_end }
    }

    fn primary(id: u64, frame_host: f64) -> Record {
        Record::Match { rx: 0.0, selection_id: id, role: "primary".into(), object: None, reason: String::new(), robot_frame_index: 3, robot_frame_host: frame_host, inliers: 9, method: String::new() }
    }

    #[test]
    fn the_robot_frames_age_is_taken_at_the_dwells_end_and_old_records_count_for_nothing() {
        let records = vec![selection(1, 100.0), primary(1, 99.95), selection(2, 200.0), primary(2, 200.01), selection(3, 300.0), primary(3, 0.0)];
        let ages = robot_frame_ages_ms(&records);
        assert_eq!(ages.len(), 2, "the record written before the frame's time was kept is left out");
        assert!((ages[0] - 50.0).abs() < 1e-6 && (ages[1] + 10.0).abs() < 1e-6, "{ages:?}");
    }

    #[test]
    fn drops_are_read_from_each_nodes_summary_line_by_its_dora_id() {
        let log = "08:44:18 stdout yolo-objects: EYERAC_SUMMARY {\"node\":\"yolo\",\"dropped\":{\"rejected-image\":2},\"events\":{\"frame-not-needed\":142}}\n\
                   08:44:18 stdout yolo-pictograms: EYERAC_SUMMARY {\"node\":\"yolo\",\"dropped\":{},\"events\":{}}\n\
                   08:44:18 stdout matcher: matcher: selection 7 drink primary: cup box\n";
        let c = counted_in_log(log);
        assert_eq!(c.len(), 1, "{c:?}");
        assert_eq!(c["yolo-objects"]["frame-not-needed"], 142);
        assert_eq!(c["yolo-objects"]["rejected-image"], 2);
    }

    #[test]
    fn queue_periods_add_up_per_node_and_input() {
        let log = "09:13:46 stdout localizer: EYERAC_QUEUES {\"node\":\"localizer\",\"at\":1.0,\"inputs\":{\"depth\":{\"taken\":133,\"behind\":43,\"dropped\":0}}}\n\
                   09:13:51 stdout localizer: EYERAC_QUEUES {\"node\":\"localizer\",\"at\":6.0,\"inputs\":{\"depth\":{\"taken\":150,\"behind\":7,\"dropped\":2}}}\n";
        let q = queues_in_log(log);
        assert_eq!(q["localizer"]["depth"], eyerac::telemetry::QueueStats { taken: 283, behind: 50, dropped: 2 });
    }

    #[test]
    fn the_chain_is_every_node_but_the_stand_ins_and_its_cores_are_the_steady_windows_mean() {
        let usage = |node: &str, cores: Option<f64>, rss: f64| NodeUsage { node: node.into(), cpu_s: 99.0, wall_s: 99.0, peak_rss_mb: rss, cores_steady: cores };
        let cases = vec![
            vec![usage("matcher", Some(0.2), 50.0), usage("pupil-capture-sim", Some(0.9), 900.0), usage("dora", Some(0.1), 80.0), usage("eval-recorder", Some(0.0), 10.0)],
            vec![usage("matcher", Some(0.4), 70.0), usage("pupil-capture-sim", Some(0.7), 800.0), usage("dora", None, 90.0)],
        ];
        let costs = node_costs(&cases);
        let matcher = costs.iter().find(|c| c.node == "matcher").unwrap();
        assert!((matcher.cores - 0.3).abs() < 1e-9 && matcher.peak_rss_mb == 70.0 && matcher.in_chain);
        assert!(costs.iter().filter(|c| c.in_chain).map(|c| c.node.as_str()).eq(["matcher"]), "{costs:?}");
        let dora = costs.iter().find(|c| c.node == "dora").unwrap();
        assert!((dora.cores - 0.1).abs() < 1e-9 && !dora.in_chain, "a case without a steady window adds nothing to the mean");
    }
}
