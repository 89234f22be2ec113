//! The monitor as a dataflow component (`nodes/monitor`): every input
//! observed (its stream's statistics, and the looks' story where it is a
//! decision), the period's report in the log every few seconds, and at stop
//! the whole report and the looks' summary, written where its settings say.

use std::path::Path;

use arrow_array::Array;

use super::{Looks, Monitor};
use crate::component::{Component, Dropped, FinishError, Reaction};

/// Where the monitor writes at stop (`MONITOR_*`, nodes/monitor's README).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReportPaths {
    pub report: Option<std::path::PathBuf>,
    pub looks: Option<std::path::PathBuf>,
}

impl ReportPaths {
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Self {
        Self::read(&crate::settings::Settings::new(get))
    }

    /// The settings it reads.
    pub fn settings() -> Vec<crate::settings::Declared> {
        crate::settings::declared_by(Self::read)
    }

    fn read(s: &crate::settings::Settings) -> Self {
        Self {
            report: s.optional("MONITOR_REPORT", "the JSON report written at stop (per input: count, rate, age on arrival, invalid images)").map(Into::into),
            looks: s.optional("MONITOR_LOOKS", "what became of each look, in a few readable lines, written at stop (also on stderr)").map(Into::into),
        }
    }
}

pub struct MonitorComponent {
    pub monitor: Monitor,
    pub looks: Looks,
    paths: ReportPaths,
    /// Host time of the last report in the log.
    reported_at: Option<f64>,
}

/// Seconds between two reports in the log (the soak report plots them).
pub const REPORT_PERIOD_S: f64 = 5.0;

impl MonitorComponent {
    pub fn new(paths: ReportPaths) -> Self {
        Self { monitor: Monitor::default(), looks: Looks::default(), paths, reported_at: None }
    }
}

fn write(path: &Path, text: &str) -> Result<(), FinishError> {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()).into())
}

/// Any input: observed, never dropped (a malformed message is counted in
/// its stream's statistics).
impl Component for MonitorComponent {
    fn name(&self) -> &'static str {
        "monitor"
    }

    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped> {
        self.monitor.observe(input, data, now);
        self.looks.observe(input, data, now);
        let mut r = Reaction::default();
        if now - *self.reported_at.get_or_insert(now) >= REPORT_PERIOD_S {
            self.reported_at = Some(now);
            r.log.push(self.monitor.report().to_string());
            // The same period on its own: what `eyerac-eval soak` plots over time.
            r.log.push(format!("monitor-window: {}", self.monitor.window(now)));
        }
        Ok(r)
    }

    fn finish(&mut self) -> Result<Reaction, FinishError> {
        let report = self.monitor.report();
        if let Some(path) = &self.paths.report {
            write(path, &serde_json::to_string_pretty(&report)?)?;
        }
        let told = self.looks.summary();
        if let Some(path) = &self.paths.looks {
            write(path, &told)?;
        }
        let mut r = Reaction { log: vec![report.to_string(), "looks:".into()], ..Default::default() };
        r.log.extend(told.lines().map(String::from));
        Ok(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::{Fixation, Message};

    #[test]
    fn the_monitor_reports_every_period_and_writes_its_files_at_stop() {
        let dir = std::env::temp_dir().join(format!("eyerac-monitor-component-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let paths = ReportPaths::from_settings(|k| match k {
            "MONITOR_REPORT" => Some(dir.join("report.json").display().to_string()),
            "MONITOR_LOOKS" => Some(dir.join("looks.txt").display().to_string()),
            _ => None,
        });
        let mut m = MonitorComponent::new(paths);
        let f = Fixation { host_timestamp: 100.0, ..Default::default() };
        assert!(m.on_input("fixation", f.to_arrow().as_ref(), 100.0).unwrap().log.is_empty());
        assert!(m.on_input("fixation", f.to_arrow().as_ref(), 104.9).unwrap().log.is_empty(), "within the period: quiet");
        let r = m.on_input("fixation", f.to_arrow().as_ref(), 105.0).unwrap();
        assert_eq!(r.log.len(), 2, "{:?}", r.log);
        assert!(r.log[1].starts_with("monitor-window: "), "{:?}", r.log);
        assert!(m.on_input("fixation", f.to_arrow().as_ref(), 106.0).unwrap().log.is_empty(), "the next period starts at the report");
        // Anything it is wired, decodable or not, is observed, never dropped.
        assert!(m.on_input("anything", arrow_array::new_empty_array(&arrow_schema::DataType::Int8).as_ref(), 106.5).is_ok());
        let last = m.finish().unwrap();
        assert!(last.log.iter().any(|l| l == "looks:"), "{:?}", last.log);
        let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
        assert_eq!(report["fixation"]["count"], 4);
        assert!(std::fs::read_to_string(dir.join("looks.txt")).unwrap().contains("looks selected a task"));
        std::fs::remove_dir_all(&dir).unwrap();
        // Nowhere to write: the node fails, saying where.
        let mut unwritable = MonitorComponent::new(ReportPaths { report: Some("/nonexistent-dir/report.json".into()), looks: None });
        assert!(unwritable.finish().unwrap_err().to_string().contains("/nonexistent-dir/report.json"));
    }
}
