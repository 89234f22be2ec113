//! The one shape of a dataflow component: named inputs in; messages on
//! named outputs, log lines, counted drops and events out. A production
//! library implements [`Component`] (or [`Source`], where it runs on its own
//! clock) over its pure logic; `eyerac_node::run` / `run_source` are the
//! dora node around any of them and `eyerac_operator::Operator` the dora
//! operator, so a node's `main.rs` or an operator's `lib.rs` only reads its
//! settings, builds the component and runs it (docs/adding-a-task.md).

use arrow_array::{Array, ArrayRef};

use crate::schema::Message;
use crate::telemetry::Counters;

/// An input the component could not use, or one it set aside: counted
/// under `kind` in the node's telemetry, logged with `why`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{why}")]
pub struct Dropped {
    pub kind: &'static str,
    pub why: String,
}

/// Why a component could not finish its work when the dataflow stopped
/// (a recording not written): its own error, boxed.
pub type FinishError = Box<dyn std::error::Error + Send + Sync>;

/// Why a component cannot start: a setting, or the catalog it names.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    #[error(transparent)]
    Setting(#[from] crate::settings::SettingError),
    #[error(transparent)]
    Catalog(#[from] crate::catalog::CatalogError),
}

impl Dropped {
    /// A malformed message on `input` (the schema's or the component's own
    /// validation said why).
    pub fn bad_input(input: &str, why: impl std::fmt::Display) -> Self {
        Self { kind: "bad-input", why: format!("{input}: {why}") }
    }
}

/// What one input made the component do.
#[derive(Debug, Default)]
pub struct Reaction {
    /// Messages, each on its output id, in the order they go out.
    pub sent: Vec<(&'static str, ArrayRef)>,
    /// Lines for the node's log (`<name>: ` is put in front).
    pub log: Vec<String>,
    /// What it set aside on its own (a stale frame, a duplicate result).
    pub dropped: Vec<Dropped>,
    /// Named occurrences counted in the telemetry (a goal planned, one
    /// refused), each with how many.
    pub events: Vec<(String, u64)>,
}

impl Reaction {
    pub fn send<M: Message>(&mut self, output: &'static str, msg: &M) {
        self.sent.push((output, msg.to_arrow()));
    }

    pub fn event(&mut self, name: impl Into<String>) {
        self.events.push((name.into(), 1));
    }
}

/// What a node or an operator does with one input's outcome, whichever
/// runtime carries it: a drop counted; else each message handed to `send`
/// and counted (the first failing send ends it), the log lines printed under
/// `name`, the drops and events counted.
pub fn deliver<E>(name: &str, counters: &mut Counters, outcome: Result<Reaction, Dropped>, mut send: impl FnMut(&'static str, ArrayRef) -> Result<(), E>) -> Result<(), E> {
    let r = match outcome {
        Err(d) => {
            counters.dropped(d.kind, &d.why);
            return Ok(());
        }
        Ok(r) => r,
    };
    for line in &r.log {
        eprintln!("{name}: {line}");
    }
    for (output, data) in r.sent {
        send(output, data)?;
        counters.sent(output);
    }
    for d in &r.dropped {
        counters.dropped(d.kind, &d.why);
    }
    for (e, n) in r.events {
        counters.add_event(&e, n);
    }
    Ok(())
}

/// A component that runs on its own clock rather than on inputs (the
/// Pupil connection, a camera): each poll hands over what came, waiting up
/// to `wait` for it. `eyerac_node::run_source` is its dora node.
pub trait Source {
    fn name(&self) -> &'static str;
    fn poll(&mut self, wait: std::time::Duration) -> Reaction;
    /// Whether it has nothing more to give (a replay at its end): its
    /// node then ends as if stopped.
    fn is_done(&self) -> bool {
        false
    }
    /// When the dataflow stops, as [`Component::finish`].
    fn finish(&mut self) -> Result<Reaction, FinishError> {
        Ok(Reaction::default())
    }
}

pub trait Component {
    /// Its name: the log lines' prefix and the telemetry's node.
    fn name(&self) -> &'static str;
    /// Input `input` with `data`, arrived at host time `now` (seconds).
    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped>;
    /// When the dataflow stops, before the summary line: its last log lines
    /// and counts (messages sent here may find no one to take them), or
    /// why it could not finish its work (a recording not written): the
    /// node then fails.
    fn finish(&mut self) -> Result<Reaction, FinishError> {
        Ok(Reaction::default())
    }
}
