//! Per-node counters of what was received, sent and dropped (and why).
//!
//! Every node and operator keeps one and prints it as a single
//! `EYERAC_SUMMARY {json}` line when it stops, and a shorter progress line
//! now and then: researchers see where data is lost, and the dataflow test
//! checks from these lines that data crossed every edge.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

pub const SUMMARY_PREFIX: &str = "EYERAC_SUMMARY ";
/// A node's input queues over one progress period, as one JSON line.
pub const QUEUES_PREFIX: &str = "EYERAC_QUEUES ";

/// One input's queue as its node took from it: dora's queue (`queue_size`,
/// drop-oldest or backpressure) is not observable from outside, so the node
/// counts what it was handed, how often more was waiting behind it, and
/// what dora reports it dropped on overflow (`EventStream::drain_drop_counts`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct QueueStats {
    pub taken: u64,
    /// Taken while other events were already waiting (the node is behind).
    pub behind: u64,
    /// Dropped by dora on overflow, before the node saw them.
    pub dropped: u64,
}

impl QueueStats {
    /// Adds another period's (or run's) counts to these.
    pub fn add(&mut self, o: &QueueStats) {
        self.taken += o.taken;
        self.behind += o.behind;
        self.dropped += o.dropped;
    }
}

#[derive(Debug, Clone)]
pub struct Counters {
    node: String,
    pub received: BTreeMap<String, u64>,
    pub sent: BTreeMap<String, u64>,
    pub dropped: BTreeMap<String, u64>,
    /// Things that happened that are not messages (connects, disconnects).
    pub events: BTreeMap<String, u64>,
    /// Input queues: the periods closed so far (`total_queues` adds the
    /// open one), and the period since the last progress line.
    queues: BTreeMap<String, QueueStats>,
    period_queues: BTreeMap<String, QueueStats>,
    last_report: Instant,
    every: Duration,
}

impl Counters {
    pub fn new(node: &str) -> Self {
        Self {
            node: node.into(),
            received: BTreeMap::new(),
            sent: BTreeMap::new(),
            dropped: BTreeMap::new(),
            events: BTreeMap::new(),
            queues: BTreeMap::new(),
            period_queues: BTreeMap::new(),
            last_report: Instant::now(),
            every: Duration::from_secs(5),
        }
    }

    pub fn received(&mut self, input: &str) {
        *self.received.entry(input.into()).or_default() += 1;
    }
    pub fn sent(&mut self, output: &str) {
        *self.sent.entry(output.into()).or_default() += 1;
    }
    /// Counts a drop and logs it; the first few of each reason in full, then
    /// every thousandth, so a flood of bad input cannot flood the log.
    pub fn dropped(&mut self, reason: &str, detail: &dyn std::fmt::Display) {
        let n = self.dropped.entry(reason.into()).or_default();
        *n += 1;
        if *n <= 5 || (*n).is_multiple_of(1000) {
            eprintln!("[{}] dropped ({reason}, #{n}): {detail}", self.node);
        }
    }
    /// An input taken from its queue; `behind`: other events were waiting.
    pub fn taken(&mut self, input: &str, behind: bool) {
        let q = QueueStats { taken: 1, behind: u64::from(behind), dropped: 0 };
        self.period_queues.entry(input.into()).or_default().add(&q);
    }
    /// `n` events of `input` dropped by dora's queue on overflow.
    pub fn queue_dropped(&mut self, input: &str, n: u64) {
        self.period_queues.entry(input.into()).or_default().add(&QueueStats { dropped: n, ..QueueStats::default() });
    }
    /// The queues over the period since the last call, as an
    /// `EYERAC_QUEUES {json}` line (None for a node that takes no input),
    /// added to the run's totals.
    pub fn queue_period(&mut self, now: f64) -> Option<String> {
        if self.period_queues.is_empty() && self.queues.is_empty() {
            return None;
        }
        let period = std::mem::take(&mut self.period_queues);
        for (k, q) in &period {
            self.queues.entry(k.clone()).or_default().add(q);
        }
        Some(format!("{QUEUES_PREFIX}{}", serde_json::json!({ "node": self.node, "at": now, "inputs": period })))
    }
    pub fn event(&mut self, name: &str) {
        self.add_event(name, 1);
    }
    pub fn add_event(&mut self, name: &str, n: u64) {
        *self.events.entry(name.into()).or_default() += n;
    }
    pub fn dropped_total(&self) -> u64 {
        self.dropped.values().sum()
    }

    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "node": self.node,
            "received": self.received,
            "sent": self.sent,
            "dropped": self.dropped,
            "events": self.events,
            "queues": self.total_queues(),
        })
    }

    /// The run's queues, the current period included.
    pub fn total_queues(&self) -> BTreeMap<String, QueueStats> {
        let mut all = self.queues.clone();
        for (k, q) in &self.period_queues {
            all.entry(k.clone()).or_default().add(q);
        }
        all
    }

    /// The stop-time line the dataflow test reads.
    pub fn summary_line(&self) -> String {
        format!("{SUMMARY_PREFIX}{}", self.json())
    }

    /// A progress line at most every few seconds (None otherwise); for a
    /// node that takes inputs, followed by its queues' period line.
    pub fn progress(&mut self) -> Option<String> {
        if self.last_report.elapsed() < self.every {
            return None;
        }
        self.last_report = Instant::now();
        let line = format!("[{}] received {:?} sent {:?} dropped {:?}", self.node, self.received, self.sent, self.dropped);
        Some(match self.queue_period(crate::clock::host_now()) {
            Some(q) => format!("{line}\n{q}"),
            None => line,
        })
    }
}

/// Parses an `EYERAC_QUEUES` line back (the soak report reads them).
pub fn parse_queues(line: &str) -> Option<serde_json::Value> {
    let at = line.find(QUEUES_PREFIX)?;
    serde_json::from_str(line[at + QUEUES_PREFIX.len()..].trim()).ok()
}

/// Parses an `EYERAC_SUMMARY` line back (for tests and the evaluation tools).
pub fn parse_summary(line: &str) -> Option<serde_json::Value> {
    let at = line.find(SUMMARY_PREFIX)?;
    serde_json::from_str(line[at + SUMMARY_PREFIX.len()..].trim()).ok()
}

/// The mapped file whose path contains `library`: its path, size and
/// modification time (a rebuilt or replaced library differs).
fn mapped_library(library: &str) -> Option<(String, u64, f64)> {
    let maps = std::fs::read_to_string("/proc/self/maps").unwrap_or_default();
    let path = maps.lines().filter_map(|l| l.split_whitespace().nth(5)).find(|p| p.contains(library))?.to_string();
    let meta = std::fs::metadata(&path);
    let mtime = meta.as_ref().ok().and_then(|m| m.modified().ok()).and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok()).map_or(0.0, |d| d.as_secs_f64());
    let bytes = meta.map_or(0, |m| m.len());
    Some((path, bytes, mtime))
}

/// An operator's start: prints the load line a hot swap is checked by
/// (`<operator>: loaded <package> <version> from <path> (<bytes>, modified
/// <mtime>) (pid <pid>), started <instant>`; docs/hot-swap.md) and returns
/// the identity its messages carry (`producer`), for the same instant.
/// `library` is the part of the mapped file's path that names it (e.g.
/// `eyerac_matcher`).
pub fn announce_load(operator: &str, library: &str, package: &str, version: &str) -> String {
    let mapped = mapped_library(library);
    let started = crate::clock::host_now();
    let from = match &mapped {
        Some((path, bytes, mtime)) => format!(" from {path} ({bytes} bytes, modified {mtime:.3})"),
        None => String::new(),
    };
    eprintln!("{operator}: loaded {package} {version}{from} (pid {}), started {started:.3}", std::process::id());
    producer_of(package, version, mapped.as_ref(), started)
}

/// The short identity an operator puts in its messages (`producer`): its
/// package and version, a build fingerprint (FNV-1a of the loaded file's
/// size and modification time) and the instant it was loaded — so data
/// made after a hot swap names the instance that made it.
pub fn producer(library: &str, package: &str, version: &str, loaded_at: f64) -> String {
    producer_of(package, version, mapped_library(library).as_ref(), loaded_at)
}

fn producer_of(package: &str, version: &str, mapped: Option<&(String, u64, f64)>, loaded_at: f64) -> String {
    let build = mapped.map_or_else(|| "unknown".to_string(), |(_, bytes, mtime)| format!("{:08x}", fnv1a(format!("{bytes}:{mtime:.3}").as_bytes()) as u32));
    format!("{package} {version} build {build} loaded {loaded_at:.3}")
}

/// FNV-1a, 64 bits: a cheap fingerprint (model files, builds; not security).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_round_trips() {
        let mut c = Counters::new("pupil-source");
        c.received("tick");
        c.sent("fixation");
        c.sent("fixation");
        c.dropped("bad-payload", &"x");
        c.event("connected");
        let v = parse_summary(&format!("some log prefix {}", c.summary_line())).unwrap();
        assert_eq!(v["node"], "pupil-source");
        assert_eq!(v["sent"]["fixation"], 2);
        assert_eq!(v["dropped"]["bad-payload"], 1);
        assert_eq!(v["events"]["connected"], 1);
        assert_eq!(c.dropped_total(), 1);
    }

    #[test]
    fn queues_are_reported_per_period_and_in_total() {
        let mut c = Counters::new("localizer");
        assert_eq!(c.queue_period(1.0), None, "no input, no queue line");
        c.taken("depth", false);
        c.taken("depth", true);
        c.queue_dropped("depth", 3);
        c.taken("match_result", false);
        let p = parse_queues(&format!("[localizer] {}", c.queue_period(2.0).unwrap())).unwrap();
        assert_eq!(p["node"], "localizer");
        assert_eq!(p["at"], 2.0);
        assert_eq!(p["inputs"]["depth"]["taken"], 2);
        assert_eq!(p["inputs"]["depth"]["behind"], 1);
        assert_eq!(p["inputs"]["depth"]["dropped"], 3);
        // The next period starts from zero; the totals keep the run.
        c.taken("depth", true);
        let p = parse_queues(&c.queue_period(3.0).unwrap()).unwrap();
        assert_eq!(p["inputs"]["depth"]["taken"], 1);
        assert!(p["inputs"]["match_result"].is_null(), "{p}");
        c.queue_dropped("depth", 1);
        let v = parse_summary(&c.summary_line()).unwrap();
        assert_eq!(v["queues"]["depth"], serde_json::json!({ "taken": 3, "behind": 2, "dropped": 4 }));
        assert_eq!(v["queues"]["match_result"]["taken"], 1);
    }

    #[test]
    fn producer_names_package_build_and_load_instant() {
        // This test binary's own executable is mapped: its build fingerprint is stable.
        let exe = std::env::current_exe().unwrap();
        let name = exe.file_name().unwrap().to_str().unwrap().to_string();
        let a = super::producer(&name, "eyerac-x", "0.1.0", 1797195437.1444);
        let b = super::producer(&name, "eyerac-x", "0.1.0", 1797195440.0);
        assert!(a.starts_with("eyerac-x 0.1.0 build ") && a.ends_with(" loaded 1797195437.144"), "{a}");
        let build = |p: &str| p.split_whitespace().nth(3).unwrap().to_string();
        assert_eq!(build(&a), build(&b), "same file, same build");
        assert_ne!(build(&a), "unknown", "{a}");
        assert_ne!(a, b, "another load instant, another producer");
        assert!(super::producer("no-such-library", "eyerac-x", "0.1.0", 1.0).contains("build unknown"));
    }
}
