//! `eyerac-detect`: the detector library on the command line.
//!   run    detections of one image, as the operator would send them
//!   bench  per-frame latency (letterbox + inference + decoding + NMS)

use std::path::PathBuf;
use std::time::Instant;

use clap::{Parser, Subcommand};
use eyerac::detector::{Detector, DetectorConfig};
use eyerac::schema::{Image, encoding};
use eyre::eyre;
use opencv::prelude::*;

#[derive(Parser)]
#[command(version, about = "EyeRAC YOLO detector")]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
    #[arg(long, global = true, default_value_t = 0.5)]
    confidence: f32,
    #[arg(long, global = true, default_value_t = 2)]
    threads: usize,
}

#[derive(Subcommand)]
enum Cmd {
    Run { model: PathBuf, image: PathBuf },
    Bench {
        model: PathBuf,
        image: PathBuf,
        #[arg(long, default_value_t = 50)]
        frames: usize,
    },
}

fn read(path: &PathBuf) -> eyre::Result<Image> {
    let m = opencv::imgcodecs::imread(path.to_str().ok_or_else(|| eyre!("path not UTF-8"))?, opencv::imgcodecs::IMREAD_COLOR)?;
    if m.empty() {
        return Err(eyre!("{}: cannot read image", path.display()));
    }
    Ok(Image {
        width: m.cols() as u32,
        height: m.rows() as u32,
        encoding: encoding::BGR8.into(),
        data: arrow_buffer::Buffer::from_vec(m.data_bytes()?.to_vec()),
        ..Image::default()
    })
}

fn main() -> eyre::Result<()> {
    let cli = Cli::parse();
    let cfg = |model: PathBuf| DetectorConfig { model, confidence: cli.confidence, threads: cli.threads, ..DetectorConfig::default() };
    match cli.cmd {
        Cmd::Run { model, image } => {
            let mut d = Detector::load(cfg(model)).map_err(|e| eyre!(e))?;
            for (b, c) in d.detect(&read(&image)?).map_err(|e| eyre!(e))? {
                println!("{c} {} {:.3} x={:.1} y={:.1} w={:.1} h={:.1}", b.label, b.confidence, b.x, b.y, b.width, b.height);
            }
        }
        Cmd::Bench { model, image, frames } => {
            let mut d = Detector::load(cfg(model.clone())).map_err(|e| eyre!(e))?;
            let img = read(&image)?;
            d.detect(&img).map_err(|e| eyre!(e))?; // warm-up
            let mut ms: Vec<f64> = (0..frames.max(1))
                .map(|_| {
                    let t0 = Instant::now();
                    d.detect(&img).map(|_| t0.elapsed().as_secs_f64() * 1e3)
                })
                .collect::<Result<_, _>>()
                .map_err(|e| eyre!(e))?;
            ms.sort_by(f64::total_cmp);
            println!(
                "rust {} input {}x{} on {}x{}, {} threads: p50 {:.1} ms, p95 {:.1} ms ({} frames)",
                model.display(),
                d.input_w,
                d.input_h,
                img.width,
                img.height,
                cli.threads,
                ms[ms.len() / 2],
                ms[((ms.len() - 1) as f64 * 0.95) as usize],
                ms.len()
            );
        }
    }
    Ok(())
}
