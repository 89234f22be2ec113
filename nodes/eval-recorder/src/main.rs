//! dora node: records the decision messages wired to it — inputs
//! `selection`, `match_result`, `goal`, `goal_status` — one JSON line each
//! (`eyerac_evaluation::Record`, stamped with the host clock on arrival)
//! to `EVAL_RECORD`, flushed per line so a run cut short keeps what it
//! saw. `eyerac-eval` scores the file against the scenario's truth.

use std::io::Write;

use dora_node_api::DoraNode;
use eyerac::clock::host_now;
use eyerac::telemetry::Counters;
use eyerac_evaluation::Record;
use eyerac_node::next_input;
use eyre::Context;

fn main() -> eyre::Result<()> {
    let path = std::env::var("EVAL_RECORD").wrap_err("EVAL_RECORD: the file to record to")?;
    let mut file = std::io::BufWriter::new(std::fs::File::create(&path).wrap_err_with(|| format!("EVAL_RECORD {path}"))?);
    let (_node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("eval-recorder");
    while let Some((id, array)) = next_input(&mut events, &mut counters) {
        // Stamped before decoding: the arrival is what latency measures.
        let rx = host_now();
        match Record::from_input(&id, array.as_ref(), rx) {
            Ok(Some(r)) => {
                writeln!(file, "{}", serde_json::to_string(&r)?)?;
                file.flush()?;
            }
            Ok(None) => counters.dropped("unknown-input", &id),
            Err(e) => counters.dropped("bad-message", &e),
        }
    }
    println!("{}", counters.summary_line());
    Ok(())
}
