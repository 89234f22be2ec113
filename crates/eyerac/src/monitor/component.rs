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
