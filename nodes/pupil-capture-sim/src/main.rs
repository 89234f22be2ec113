//! Pupil Capture simulator. Runs standalone (`eyerac-pupil-capture-sim
//! --help`) or as a node of the embedded-default dataflow, where it serves
//! Pupil Remote on loopback and stops with the dataflow. Like the real
//! Capture, its frames and fixations are reached over ZMQ; its one dora
//! output, with `--pictogram-detector` on a scenario, is `pictograms`
//! (Detections of each world frame from the scene's ground truth, in place
//! of a trained pictogram model). Logic and settings in
//! `eyerac_sim::capture` and `eyerac_sim::capture_node`.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use eyerac_sim::capture::SimServer;
use eyerac_sim::capture_node::{CaptureSettings, PictogramTruth};
use eyre::{bail, eyre};

fn main() -> eyre::Result<()> {
    let about = "Pupil Capture simulator (wire-exact Pupil Remote, frames, fixations)";
    let settings = CaptureSettings::from_settings(eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &CaptureSettings::settings()))?;
    let under_dora = std::env::var_os("DORA_NODE_CONFIG").is_some();
    if settings.detector.is_some() && !under_dora {
        bail!("--pictogram-detector sends a dora output: run this as a dataflow node");
    }
    let (cfg, truth, lines) = settings.build().map_err(|e| eyre!(e))?;
    for line in lines {
        println!("pupil-capture-sim: {line}");
    }
    let mut server = SimServer::bind(cfg).map_err(|e| eyre!(e))?;
    println!("pupil-capture-sim: Pupil Remote on port {} (SUB_PORT {}, PUB_PORT {})", server.remote_port(), server.sub_port(), server.pub_port());
    let stopped = Arc::new(AtomicBool::new(false));
    // Under dora: the dataflow's stop stops the simulator; its truth becomes `pictograms`.
    let dora = under_dora.then(|| {
        let source = PictogramTruth { truth: truth.zip(settings.detector), camera_id: settings.camera_id.clone(), stopped: stopped.clone() };
        let stop = stopped.clone();
        std::thread::spawn(move || {
            let r = eyerac_node::run_source(source, Duration::from_millis(10));
            stop.store(true, Ordering::Relaxed);
            r
        })
    });
    let stats = server.run(&stopped);
    stopped.store(true, Ordering::Relaxed);
    let stats = stats.map_err(|e| eyre!(e))?;
    println!("pupil-capture-sim: stopped after {stats:?}");
    if let Some(t) = dora {
        t.join().map_err(|_| eyre!("dora thread panicked"))??;
    }
    Ok(())
}
