//! The dora operator around any [`Component`]: the operator-runtime twin of
//! `eyerac_node::run`. Each input is handed to the component with the host
//! time, its messages sent, its log lines printed under its name, its drops
//! and events counted; the summary line printed at the end. An operator
//! crate is then only its registration, its build from settings and its
//! load line (docs/adding-a-task.md).

use dora_operator_api::{DoraOutputSender, DoraStatus, Event};
use eyerac::component::{Component, deliver};
use eyerac::telemetry::Counters;

pub struct Operator<C> {
    name: &'static str,
    /// The component, or why it could not be built from its settings.
    component: Result<C, String>,
    counters: Counters,
}

impl<C: Component> Operator<C> {
    /// `name`: the component's (its log lines and telemetry), also where it
    /// could not be built. A component that could not be built fails the
    /// operator on its first event, with the reason: an operator that
    /// cannot do its job must not look as if it ran.
    pub fn new<E: std::fmt::Display>(name: &'static str, component: Result<C, E>) -> Self {
        let component = component.map_err(|e| e.to_string());
        if let Err(e) = &component {
            eprintln!("{name}: cannot start: {e}");
        }
        Self { name, component, counters: Counters::new(name) }
    }

    /// A component built whatever its settings (it reports what it lacks
    /// through its own drops).
    pub fn built(name: &'static str, component: C) -> Self {
        Self { name, component: Ok(component), counters: Counters::new(name) }
    }

    /// The component, where it was built.
    pub fn component(&self) -> Option<&C> {
        self.component.as_ref().ok()
    }

    /// Its telemetry, for what the operator does around the component
    /// (a thread setting that failed).
    pub fn counters(&mut self) -> &mut Counters {
        &mut self.counters
    }

    pub fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        let name = self.name;
        let component = self.component.as_mut().map_err(|e| format!("{name}: {e}"))?;
        match event {
            Event::Input { id, data, .. } => {
                self.counters.received(id);
                let outcome = component.on_input(id, data.as_array().as_ref(), eyerac::clock::host_now());
                deliver(name, &mut self.counters, outcome, |output, data| sender.send(output, data))?;
            }
            Event::InputParseError { id, error } => self.counters.dropped("unparsable-input", &format!("{id}: {error}")),
            Event::Stop => {
                let last = component.finish().map_err(|e| format!("{name}: {e}"))?;
                deliver(name, &mut self.counters, Ok(last), |output, data| sender.send(output, data))?;
                println!("{}", self.counters.summary_line());
                return Ok(DoraStatus::Stop);
            }
            _ => {}
        }
        Ok(DoraStatus::Continue)
    }
}
