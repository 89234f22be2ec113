//! The soak run: the embedded default on one scenario for a long time at
//! camera rate. Memory of every node over time (a leak is a slope), and
//! each stream's rate and age on arrival per monitor period (with
//! drop-oldest queues of 2–4 a backlog cannot pile up; it shows as age
//! growing, or as the rate falling below what was asked), and each node's
//! input queues per period: taken, taken behind others, dropped by dora.

use std::path::Path;
use std::time::{Duration, Instant};

use eyerac_evaluation::Record;
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyre::{bail, eyre};

use crate::{case_slug, dataflow_for, plot, read_records, start_dora};

/// Least-squares slope of `points` (x, y), per unit of x.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    if points.len() < 2 {
        return f64::NAN;
    }
    let (mx, my) = (points.iter().map(|p| p.0).sum::<f64>() / n, points.iter().map(|p| p.1).sum::<f64>() / n);
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    if sxx > 0.0 { sxy / sxx } else { f64::NAN }
}

/// The monitor's `monitor-window:` lines in a dora log: (host time, window).
fn windows(log: &str) -> Vec<(f64, serde_json::Value)> {
    log.lines().filter_map(|l| serde_json::from_str::<serde_json::Value>(l.split("monitor-window: ").nth(1)?.trim()).ok()).filter_map(|w| Some((w["at"].as_f64()?, w))).collect()
}

/// The nodes' `EYERAC_QUEUES` lines in a dora log, tabled per node and
/// input (run totals, the worst period), each period to `csv`.
fn queues_section(log: &str, csv_path: &Path) -> eyre::Result<String> {
    #[derive(Default)]
    struct Row {
        periods: u64,
        taken: u64,
        behind: u64,
        dropped: u64,
        worst_dropped: u64,
        worst_behind_share: f64,
    }
    let mut rows: std::collections::BTreeMap<(String, String), Row> = Default::default();
    let mut csv = String::from("at,node,input,taken,behind,dropped\n");
    for p in log.lines().filter_map(eyerac::telemetry::parse_queues) {
        let (Some(node), Some(at), Some(inputs)) = (p["node"].as_str(), p["at"].as_f64(), p["inputs"].as_object()) else { continue };
        for (input, q) in inputs {
            let n = |k: &str| q[k].as_u64().unwrap_or(0);
            let (taken, behind, dropped) = (n("taken"), n("behind"), n("dropped"));
            csv += &format!("{at:.1},{node},{input},{taken},{behind},{dropped}\n");
            let r = rows.entry((node.to_string(), input.clone())).or_default();
            r.periods += 1;
            r.taken += taken;
            r.behind += behind;
            r.dropped += dropped;
            r.worst_dropped = r.worst_dropped.max(dropped);
            if taken > 0 {
                r.worst_behind_share = r.worst_behind_share.max(behind as f64 / taken as f64);
            }
        }
    }
    std::fs::write(csv_path, csv)?;
    let mut md = String::from("\n## Input queues at the nodes (`EYERAC_QUEUES` lines, one per node's progress period)\n\n");
    md += "Taken: inputs the node was handed; behind: taken while other events already waited in its queues; dropped: what dora's queue discarded on overflow before the node saw it (drop-oldest inputs drop by design when a node is slower than its source). Operators (object detector, gaze cursor, matcher) run inside dora's runtime and report no queues.\n\n";
    if rows.is_empty() {
        return Ok(md + "No queue lines in the log.\n");
    }
    md += "| node | input | periods | taken | behind % | dropped | dropped, worst period | behind %, worst period |\n|---|---|---|---|---|---|---|---|\n";
    for ((node, input), r) in &rows {
        let share = if r.taken > 0 { 100.0 * r.behind as f64 / r.taken as f64 } else { 0.0 };
        md += &format!("| {node} | {input} | {} | {} | {share:.1} | {} | {} | {:.0} |\n", r.periods, r.taken, r.dropped, r.worst_dropped, 100.0 * r.worst_behind_share);
    }
    Ok(md)
}

/// What a soak must hold to pass.
pub struct Limits {
    /// Memory growth per process after `settle_s`, MB per hour.
    pub max_growth_mb_h: f64,
    pub settle_s: f64,
    /// Of what each stream's source sent, the share that must arrive.
    pub min_delivered: f64,
}

/// `(monitor input, source node, source output)` of each monitored stream.
fn monitored(yaml: &serde_yaml::Value) -> Vec<(String, String, String)> {
    let monitor = yaml["nodes"].as_sequence().into_iter().flatten().find(|n| n["id"].as_str() == Some("monitor"));
    monitor
        .and_then(|m| m["inputs"].as_mapping().cloned())
        .unwrap_or_default()
        .into_iter()
        .filter_map(|(k, v)| {
            let src = v.as_str().or_else(|| v["source"].as_str())?.to_string();
            // node/output, or node/operator/output: the operator names its summary.
            let (prefix, output) = src.rsplit_once('/')?;
            let node = prefix.rsplit('/').next().unwrap_or(prefix);
            (!src.starts_with("dora/")).then(|| (k.as_str().unwrap_or_default().to_string(), node.to_string(), output.to_string()))
        })
        .collect()
}

#[derive(serde::Serialize)]
struct Verdict {
    minutes: f64,
    fps: f64,
    passed: bool,
    failures: Vec<String>,
    /// Per process, after the settling time; null where the run was too
    /// short to judge (less than settle + 5 min).
    growth_mb_h: std::collections::BTreeMap<String, Option<f64>>,
    /// Per monitored stream: arrived at the monitor / sent by its source.
    delivered: std::collections::BTreeMap<String, f64>,
    panics: usize,
    command: String,
}

pub fn run(root: &Path, scenario: &Path, minutes: f64, fps: f64, every: f64, limits: &Limits, out: &Path) -> eyre::Result<()> {
    if !(minutes > 0.0 && fps > 0.0 && every > 0.0) {
        bail!("--minutes, --fps and --every must be positive");
    }
    let s = Scenario::load(scenario, &repo_root_of(scenario)).map_err(|e| eyre!(e))?;
    let slug = format!("soak-{}", case_slug(&s.spec.name));
    let record = out.join(format!("{slug}.records.jsonl"));
    let yaml = dataflow_for(root, scenario, fps, 0.1, &record, out, &slug, &[])?;
    let log_path = out.join(format!("{slug}.log"));
    let seconds = (minutes * 60.0).round();
    eprintln!("soak: {} at {fps} fps for {seconds:.0} s (log: {})", s.spec.name, log_path.display());
    let (mut child, file, mut sampler) = start_dora(root, &yaml, &slug, seconds, &log_path)?;
    let start = Instant::now();
    let (mut next_row, mut next_progress) = (0.0, 60.0);
    let mut memory: Vec<(f64, String, f64, f64)> = Vec::new();
    let status = loop {
        if let Some(st) = child.try_wait()? {
            break st;
        }
        sampler.sample();
        let t = start.elapsed().as_secs_f64();
        if t >= next_row {
            next_row += every;
            memory.extend(sampler.snapshot().into_iter().map(|(node, rss, cpu)| (t, node, rss, cpu)));
        }
        if t >= next_progress {
            next_progress += 60.0;
            let total: f64 = sampler.snapshot().iter().map(|x| x.1).sum();
            let sel = read_records(&record).unwrap_or_default().iter().filter(|r| matches!(r, Record::Selection { .. })).count();
            eprintln!("  soak: {t:>5.0} / {seconds:.0} s, all nodes {total:.0} MB resident, {sel} selections");
        }
        std::thread::sleep(Duration::from_millis(500));
    };
    let _ = std::fs::remove_file(&file);
    if !status.success() {
        return Err(crate::dora_failed("soak", status, &log_path));
    }
    let text = std::fs::read_to_string(&log_path)?;
    let wins = windows(&text);
    let t0 = wins.first().map(|w| w.0).unwrap_or(0.0);
    let mut md = format!(
        "# Soak: {} at {fps} fps for {:.0} min\n\nProduced by `eyerac-eval soak --scenario {} --minutes {minutes} --fps {fps}` (`scripts/eval-soak`), on this machine:\n",
        s.spec.name,
        minutes,
        scenario.strip_prefix(root).unwrap_or(scenario).display()
    );
    md += "the embedded default (live view left out, the evaluation's recorder in) under `dora run`. Memory sampled from /proc every 0.5 s,\n";
    md += "tabled every {every} s; stream rates and ages are the monitor's own periods (`monitor-window:` lines of the log).\n\n";
    md = md.replace("{every}", &format!("{every}"));
    md += "## Memory per node\n\n| node | first MB | last MB | peak MB | slope MB/h (fit after the first minute) | CPU % of one core |\n|---|---|---|---|---|---|\n";
    let mut csv = String::from("t_s,node,rss_mb,cpu_s\n");
    let mut nodes: Vec<String> = memory.iter().map(|m| m.1.clone()).collect();
    nodes.sort();
    nodes.dedup();
    let mut mem_series = Vec::new();
    let usage = sampler.usage();
    for node in &nodes {
        let pts: Vec<(f64, f64)> = memory.iter().filter(|m| &m.1 == node).map(|m| (m.0, m.2)).collect();
        let settled: Vec<(f64, f64)> = pts.iter().copied().filter(|p| p.0 >= 60.0).collect();
        let peak = usage.iter().find(|u| &u.node == node).map_or(f64::NAN, |u| u.peak_rss_mb);
        let cpu = usage.iter().find(|u| &u.node == node).map_or(f64::NAN, |u| 100.0 * u.cpu_s / u.wall_s.max(1e-9));
        md += &format!("| {node} | {:.0} | {:.0} | {peak:.0} | {:.1} | {cpu:.0} |\n", pts.first().map_or(f64::NAN, |p| p.1), pts.last().map_or(f64::NAN, |p| p.1), slope(&settled) * 3600.0);
        mem_series.push((node.clone(), pts));
    }
    for m in &memory {
        csv += &format!("{:.1},{},{:.1},{:.2}\n", m.0, m.1, m.2, m.3);
    }
    std::fs::write(out.join(format!("{slug}.memory.csv")), csv)?;
    plot::line_plot(&out.join(format!("{slug}.memory.png")), "resident memory per node (MB) over the run", "seconds", &mem_series)?;
    // Streams: rate and age per window.
    let mut streams: Vec<String> = wins.iter().flat_map(|w| w.1["streams"].as_object().map(|o| o.keys().cloned().collect::<Vec<_>>()).unwrap_or_default()).collect();
    streams.sort();
    streams.dedup();
    let mut csv = String::from("t_s,stream,count,rate_hz,age_ms_p50,age_ms_p99\n");
    md += &format!(
        "\n## Streams at the monitor ({} periods)\n\n| stream | asked Hz | rate Hz, first → last period | age p50 ms, first → last | age p99 ms, worst period |\n|---|---|---|---|---|\n",
        wins.len()
    );
    let mut age_series = Vec::new();
    for st in &streams {
        let rows: Vec<(f64, f64, f64, f64)> = wins
            .iter()
            .map(|(at, w)| {
                let x = &w["streams"][st];
                (at - t0, x["rate_hz"].as_f64().unwrap_or(f64::NAN), x["age_ms_p50"].as_f64().unwrap_or(f64::NAN), x["age_ms_p99"].as_f64().unwrap_or(f64::NAN))
            })
            .collect();
        for (w, r) in wins.iter().zip(&rows) {
            csv += &format!("{:.1},{st},{},{:.2},{:.1},{:.1}\n", r.0, w.1["streams"][st]["count"].as_u64().unwrap_or(0), r.1, r.2, r.3);
        }
        let asked = if ["world_image", "robot_color", "robot_depth", "robot_camera_info", "pictograms", "robot_detections"].contains(&st.as_str()) { format!("{fps}") } else { "—".into() };
        let (first, last) = (rows.first().copied().unwrap_or((0.0, f64::NAN, f64::NAN, f64::NAN)), rows.last().copied().unwrap_or((0.0, f64::NAN, f64::NAN, f64::NAN)));
        let worst = rows.iter().map(|r| r.3).filter(|v| v.is_finite()).fold(f64::NAN, f64::max);
        md += &format!("| {st} | {asked} | {:.1} → {:.1} | {:.0} → {:.0} | {worst:.0} |\n", first.1, last.1, first.2, last.2);
        if ["world_image", "robot_color", "robot_depth", "fixation"].contains(&st.as_str()) {
            age_series.push((st.clone(), rows.iter().filter(|r| r.2.is_finite()).map(|r| (r.0, r.2)).collect()));
        }
    }
    std::fs::write(out.join(format!("{slug}.streams.csv")), csv)?;
    plot::line_plot(&out.join(format!("{slug}.age.png")), "age on arrival at the monitor, p50 per period (ms)", "seconds", &age_series)?;
    md += &queues_section(&text, &out.join(format!("{slug}.queues.csv")))?;
    // Pass or fail.
    let mut failures = Vec::new();
    let mut growth_mb_h = std::collections::BTreeMap::new();
    for (node, pts) in &mem_series {
        let settled: Vec<(f64, f64)> = pts.iter().copied().filter(|p| p.0 >= limits.settle_s).collect();
        let judged = settled.last().is_some_and(|l| l.0 - limits.settle_s >= 300.0);
        if !judged && failures.is_empty() {
            // Too short to tell a leak from start-up: no pass.
            failures.push(format!("the run is too short to judge memory growth (needs {:.0} s + 5 min)", limits.settle_s));
        }
        let g = judged.then(|| slope(&settled) * 3600.0).filter(|g| g.is_finite());
        if let Some(g) = g.filter(|g| *g > limits.max_growth_mb_h) {
            failures.push(format!("{node}: memory grows {g:.1} MB/h after {:.0} s (limit {:.0})", limits.settle_s, limits.max_growth_mb_h));
        }
        growth_mb_h.insert(node.clone(), g);
    }
    let summaries: std::collections::BTreeMap<String, serde_json::Value> =
        text.lines().filter_map(eyerac::telemetry::parse_summary).filter_map(|v| Some((v["node"].as_str()?.to_string(), v.clone()))).collect();
    let mut delivered = std::collections::BTreeMap::new();
    for (input, node, output) in monitored(&yaml) {
        let sent = summaries.get(&node).and_then(|v| v["sent"][&output].as_u64()).unwrap_or(0);
        let got = summaries.get("monitor").and_then(|v| v["received"][&input].as_u64()).unwrap_or(0);
        if sent == 0 {
            failures.push(format!("{node}/{output}: nothing sent (or no summary)"));
            continue;
        }
        let share = got as f64 / sent as f64;
        if share < limits.min_delivered {
            failures.push(format!("{input}: {got} of {sent} sent by {node} arrived ({:.0} %, limit {:.0} %)", 100.0 * share, 100.0 * limits.min_delivered));
        }
        delivered.insert(input, share);
    }
    let panics = text.matches("panicked at").count();
    if panics > 0 {
        failures.push(format!("{panics} panics in the log"));
    }
    let verdict = Verdict { minutes, fps, passed: failures.is_empty(), failures, growth_mb_h, delivered, panics, command: std::env::args().collect::<Vec<_>>().join(" ") };
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&verdict)?)?;
    md += &format!(
        "\n## Verdict: {}\n\nLimits: memory growth ≤ {:.0} MB/h per process after the first {:.0} s (judged on runs of at least that + 5 min), ≥ {:.0} % of what each stream's source sent arriving at the monitor, no panic.\n\n",
        if verdict.passed { "passed" } else { "FAILED" },
        limits.max_growth_mb_h,
        limits.settle_s,
        100.0 * limits.min_delivered
    );
    for f in &verdict.failures {
        md += &format!("- {f}\n");
    }
    let sel = read_records(&record).unwrap_or_default().iter().filter(|r| matches!(r, Record::Selection { .. })).count();
    md += &format!(
        "\n{sel} selections were made during the run (decisions are not scored here; see reports/su).\n\nFiles: `{slug}.memory.csv`, `{slug}.memory.png`, `{slug}.streams.csv`, `{slug}.age.png`, `{slug}.queues.csv`, `{slug}.log`.\n"
    );
    std::fs::write(out.join(format!("{slug}.md")), &md)?;
    println!("{md}");
    if !verdict.passed {
        bail!("soak failed: {}", verdict.failures.join("; "));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn queue_lines_are_tabled_per_node_and_input() {
        let log = "\
localizer stderr: EYERAC_QUEUES {\"node\":\"localizer\",\"at\":10.0,\"inputs\":{\"depth\":{\"taken\":30,\"behind\":3,\"dropped\":0}}}
not a queue line
localizer stderr: EYERAC_QUEUES {\"node\":\"localizer\",\"at\":15.0,\"inputs\":{\"depth\":{\"taken\":10,\"behind\":5,\"dropped\":4}}}
monitor stderr: EYERAC_QUEUES {\"node\":\"monitor\",\"at\":15.0,\"inputs\":{}}";
        let csv = std::env::temp_dir().join(format!("eyerac-queues-{}.csv", std::process::id()));
        let md = super::queues_section(log, &csv).unwrap();
        // Totals over both periods, the worst period's drops and share behind.
        assert!(md.contains("| localizer | depth | 2 | 40 | 20.0 | 4 | 4 | 50 |"), "{md}");
        let rows = std::fs::read_to_string(&csv).unwrap();
        assert_eq!(rows.lines().count(), 3, "{rows}");
        assert!(super::queues_section("", &csv).unwrap().contains("No queue lines"));
        let _ = std::fs::remove_file(csv);
    }
}
