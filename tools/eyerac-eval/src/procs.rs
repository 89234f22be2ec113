//! CPU time and peak memory of every node of a `dora run`, sampled from
//! /proc: the node processes are the children of the `dora run` process
//! (which is itself the coordinator and daemon, reported as `dora`).

use std::collections::BTreeMap;
use std::time::Instant;

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct NodeUsage {
    pub node: String,
    /// User + system CPU time, s.
    pub cpu_s: f64,
    /// How long it was seen running, s.
    pub wall_s: f64,
    /// The kernel's high-water mark of resident memory (VmHWM), MB.
    pub peak_rss_mb: f64,
    /// CPU cores used in the run's steady window (`Sampler::mark_start` to
    /// `mark_end`: the first selection to the stop), not its start-up.
    #[serde(default)]
    pub cores_steady: Option<f64>,
}

struct Seen {
    node: String,
    cpu_s: f64,
    hwm_kb: u64,
    rss_kb: u64,
    first: Instant,
    last: Instant,
}

pub struct Sampler {
    dora: u32,
    /// (node id, its `path:`): executables are known by file name, runtime
    /// nodes (operators) by the `# <node id>` dora puts on their command line.
    nodes: Vec<(String, String)>,
    by_pid: BTreeMap<u32, Seen>,
    ticks_per_s: f64,
    /// CPU seconds per process at the steady window's start and end, and when.
    window: [Option<(Instant, BTreeMap<u32, f64>)>; 2],
}

fn read(path: String) -> Option<String> {
    std::fs::read_to_string(path).ok()
}

/// (ppid, utime + stime in ticks) from /proc/<pid>/stat.
fn stat(pid: u32) -> Option<(u32, u64)> {
    let s = read(format!("/proc/{pid}/stat"))?;
    // The command name may hold spaces and parentheses: fields start after the last ')'.
    let rest = &s[s.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    // rest[0] is field 3 (state): ppid is field 4, utime 14, stime 15.
    Some((f.get(1)?.parse().ok()?, f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?))
}

/// A `Vm…:` line of /proc/<pid>/status, kB.
fn status_kb(pid: u32, key: &str) -> Option<u64> {
    read(format!("/proc/{pid}/status"))?.lines().find_map(|l| l.strip_prefix(key)?.trim().trim_end_matches("kB").trim().parse().ok())
}

impl Sampler {
    pub fn new(dora: u32, nodes: Vec<(String, String)>) -> Self {
        let ticks_per_s = std::process::Command::new("getconf").arg("CLK_TCK").output().ok().and_then(|o| String::from_utf8_lossy(&o.stdout).trim().parse().ok()).unwrap_or(100.0);
        Self { dora, nodes, by_pid: BTreeMap::new(), ticks_per_s, window: [None, None] }
    }

    fn node_of(&self, pid: u32) -> Option<String> {
        if pid == self.dora {
            return Some("dora".into());
        }
        let cmd = read(format!("/proc/{pid}/cmdline"))?.replace('\0', " ");
        if let Some((_, id)) = cmd.rsplit_once("# ") {
            return Some(id.trim().to_string());
        }
        // The executable, or the script a Python interpreter runs (dora-hub's
        // nodes, the live view).
        cmd.split_whitespace().take(3).filter(|t| !t.starts_with('-')).find_map(|token| {
            let exe = token.rsplit('/').next()?;
            self.nodes.iter().find(|(_, path)| path.rsplit('/').next() == Some(exe)).map(|(id, _)| id.clone())
        })
    }

    /// One look at the dora process and its children.
    pub fn sample(&mut self) {
        let now = Instant::now();
        let Ok(dir) = std::fs::read_dir("/proc") else { return };
        let pids: Vec<u32> = dir.flatten().filter_map(|e| e.file_name().to_str()?.parse().ok()).collect();
        for pid in pids {
            let Some((ppid, ticks)) = stat(pid) else { continue };
            if pid != self.dora && ppid != self.dora {
                continue;
            }
            if !self.by_pid.contains_key(&pid) {
                let Some(node) = self.node_of(pid) else { continue };
                self.by_pid.insert(pid, Seen { node, cpu_s: 0.0, hwm_kb: 0, rss_kb: 0, first: now, last: now });
            }
            let tps = self.ticks_per_s;
            let seen = self.by_pid.get_mut(&pid).expect("inserted above");
            seen.cpu_s = ticks as f64 / tps;
            seen.hwm_kb = seen.hwm_kb.max(status_kb(pid, "VmHWM:").unwrap_or(0));
            seen.rss_kb = status_kb(pid, "VmRSS:").unwrap_or(0);
            seen.last = now;
        }
    }

    /// Starts the steady window (once) at the last sample.
    pub fn mark_start(&mut self) {
        if self.window[0].is_none() {
            self.window[0] = Some(self.cpu_now());
        }
    }

    /// Ends the steady window (once, after its start) at the last sample.
    pub fn mark_end(&mut self) {
        if self.window[0].is_some() && self.window[1].is_none() {
            self.window[1] = Some(self.cpu_now());
        }
    }

    fn cpu_now(&self) -> (Instant, BTreeMap<u32, f64>) {
        let at = self.by_pid.values().map(|s| s.last).max().unwrap_or_else(Instant::now);
        (at, self.by_pid.iter().map(|(pid, s)| (*pid, s.cpu_s)).collect())
    }

    /// CPU cores `node`'s processes used over the steady window (to the
    /// last sample where it was not ended); None without a window.
    fn cores_steady(&self, node: &str) -> Option<f64> {
        let (t0, start) = self.window[0].as_ref()?;
        let (t1, end) = self.window[1].clone().unwrap_or_else(|| self.cpu_now());
        let span = (t1 - *t0).as_secs_f64();
        if span <= 0.0 {
            return None;
        }
        let cpu: f64 = self.by_pid.iter().filter(|(_, s)| s.node == node).map(|(pid, _)| end.get(pid).copied().unwrap_or(0.0) - start.get(pid).copied().unwrap_or(0.0)).sum();
        Some(cpu / span)
    }

    /// The live processes of `node` (seen in the last sample).
    pub fn pids_of(&self, node: &str) -> Vec<u32> {
        let newest = self.by_pid.values().map(|s| s.last).max();
        self.by_pid.iter().filter(|(_, s)| s.node == node && Some(s.last) == newest).map(|(pid, _)| *pid).collect()
    }

    /// Per node now: resident memory (MB) and CPU time so far (s) of the
    /// processes seen in the last sample.
    pub fn snapshot(&self) -> Vec<(String, f64, f64)> {
        let newest = self.by_pid.values().map(|s| s.last).max();
        let mut out: BTreeMap<String, (f64, f64)> = BTreeMap::new();
        for s in self.by_pid.values().filter(|s| Some(s.last) == newest) {
            let e = out.entry(s.node.clone()).or_default();
            e.0 += s.rss_kb as f64 / 1024.0;
            e.1 += s.cpu_s;
        }
        out.into_iter().map(|(k, (r, c))| (k, r, c)).collect()
    }

    /// Per node (a restarted node's processes summed, its peak the larger).
    pub fn usage(&self) -> Vec<NodeUsage> {
        let mut out: BTreeMap<String, NodeUsage> = BTreeMap::new();
        for s in self.by_pid.values() {
            let u = out.entry(s.node.clone()).or_insert_with(|| NodeUsage { node: s.node.clone(), cpu_s: 0.0, wall_s: 0.0, peak_rss_mb: 0.0, cores_steady: self.cores_steady(&s.node) });
            u.cpu_s += s.cpu_s;
            u.wall_s = u.wall_s.max((s.last - s.first).as_secs_f64());
            u.peak_rss_mb = u.peak_rss_mb.max(s.hwm_kb as f64 / 1024.0);
        }
        out.into_values().collect()
    }
}
