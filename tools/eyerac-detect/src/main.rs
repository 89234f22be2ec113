//! `eyerac-detect`: the detector library on the command line.
//!   run    detections of one image, as the operator would send them
//!   bench  per-frame latency (letterbox + inference + decoding + NMS)
//!   eval   the model card's figures: precision, recall, confusion and swap
//!          rate on unseen rendered views (and, for pictograms, on real
//!          photographs), the operating threshold chosen on validation
//!          views, Rust vs Python onnxruntime latency; written into
//!          models/<kind>.json

mod eval;

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Parser, Subcommand};
use eyerac::catalog::Catalog;
use eyerac::detector::{Detector, DetectorConfig};
use eyerac::schema::{Image, encoding};
use eyerac_sim::scene::export::DatasetKind;
use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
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
    Run {
        model: PathBuf,
        image: PathBuf,
    },
    Bench {
        model: PathBuf,
        image: PathBuf,
        #[arg(long, default_value_t = 50)]
        frames: usize,
    },
    /// Pictogram detection time against the cards in view: squares of
    /// `--roi` px from report photographs with each count of catalog cards
    /// pasted on a grid; p50 / p95 per count and the share found.
    Crowd {
        #[arg(long, default_value = "models/pictograms.onnx")]
        model: PathBuf,
        #[arg(long, value_delimiter = ',', default_value = "1,4,8")]
        counts: Vec<usize>,
        #[arg(long, default_value_t = 60)]
        repeats: usize,
        #[arg(long, default_value_t = 192)]
        roi: u32,
        #[arg(long, default_value = "config/seeds.yml")]
        registry: PathBuf,
        #[arg(long, default_value = "config/tasks.yml")]
        catalog: PathBuf,
        #[arg(long, default_value = "scenes/objects.yml")]
        objects: PathBuf,
    },
    Eval {
        #[arg(long, value_enum)]
        kind: Kind,
        #[arg(long)]
        model: PathBuf,
        /// True boxes per class to reach on the report seeds (half that on
        /// the validation seeds, for the threshold).
        #[arg(long, default_value_t = 200)]
        instances: u64,
        /// Frames rendered at most per split.
        #[arg(long, default_value_t = 3000)]
        max_frames: u64,
        /// Pictograms: real-photograph crops.
        #[arg(long, default_value_t = 1000)]
        real_photos: u64,
        /// Pictograms: side of the region of interest around gaze, pixels
        /// (the model's input size when absent).
        #[arg(long)]
        roi: Option<u32>,
        /// The card to update (the figures replace its test, real_photo,
        /// threshold and latency sections; the training record stays).
        #[arg(long)]
        card: Option<PathBuf>,
        #[arg(long, default_value = "config/seeds.yml")]
        registry: PathBuf,
        #[arg(long, num_args = 1.., default_values = ["scenes/kitchen-a.yml", "scenes/kitchen-b.yml"])]
        templates: Vec<PathBuf>,
        #[arg(long, default_value = "scenes/objects.yml")]
        objects: PathBuf,
        #[arg(long, default_value = "config/tasks.yml")]
        catalog: PathBuf,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Kind {
    Pictograms,
    Objects,
}

fn read(path: &Path) -> eyre::Result<Image> {
    let m = opencv::imgcodecs::imread(path.to_str().ok_or_else(|| eyre!("path not UTF-8"))?, opencv::imgcodecs::IMREAD_COLOR)?;
    if m.empty() {
        return Err(eyre!("{}: cannot read image", path.display()));
    }
    Ok(Image { width: m.cols() as u32, height: m.rows() as u32, encoding: encoding::BGR8.into(), data: arrow_buffer::Buffer::from_vec(m.data_bytes()?.to_vec()), ..Image::default() })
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
        Cmd::Crowd { model, counts, repeats, roi, registry, catalog, objects } => {
            let cat = Catalog::load(&catalog).map_err(|e| eyre!(e))?;
            let mut det = Detector::load(cfg(model.clone())).map_err(|e| eyre!(e))?;
            eyerac::detector::check_names(&model, &det.names, &cat.pictogram_classes()).map_err(|e| eyre!(e))?;
            let setup = eval::EvalSetup {
                kind: DatasetKind::Pictograms,
                roi_px: roi,
                templates: Vec::new(),
                lib: ObjectLibrary::load(&objects).map_err(|e| eyre!(e))?,
                icons: eyerac_sim::scene::scenario::repo_root_of(&catalog).join("assets/icons"),
                catalog: cat,
                registry: eyerac_sim::seeds::SeedRegistry::load(&registry)?,
                bias_deg: eyerac_sim::capture::default_bias(),
                jitter_deg: eyerac_sim::capture::default_jitter(),
            };
            println!("{} on {roi} px squares of report photographs, cards of 44 px, confidence {}, {} threads, {repeats} squares a count", model.display(), cli.confidence, cli.threads);
            println!("{:>6} {:>9} {:>9} {:>8}", "cards", "p50 ms", "p95 ms", "found");
            for (n, p50, p95, found) in eval::crowd(&setup, &mut det, &counts, repeats)? {
                println!("{n:>6} {p50:>9.1} {p95:>9.1} {:>7.0} %", 100.0 * found);
            }
        }
        Cmd::Eval { kind, model, instances, max_frames, real_photos, roi, card, registry, templates, objects, catalog } => {
            let kind = match kind {
                Kind::Pictograms => DatasetKind::Pictograms,
                Kind::Objects => DatasetKind::Objects,
            };
            let cat = Catalog::load(&catalog).map_err(|e| eyre!(e))?;
            let lib = ObjectLibrary::load(&objects).map_err(|e| eyre!(e))?;
            let expected = match kind {
                DatasetKind::Pictograms => cat.pictogram_classes(),
                DatasetKind::Objects => lib.classes.clone(),
            };
            // Every detection down to 0.05: thresholds are applied afterwards.
            let mut det = Detector::load(DetectorConfig { confidence: 0.05, ..cfg(model.clone()) }).map_err(|e| eyre!(e))?;
            eyerac::detector::check_names(&model, &det.names, &expected).map_err(|e| eyre!(e))?;
            let setup = eval::EvalSetup {
                kind,
                roi_px: roi.unwrap_or(det.input_w),
                templates: templates.iter().map(|p| SceneSpec::load(p)).collect::<Result<_, _>>().map_err(|e| eyre!(e))?,
                lib,
                icons: eyerac_sim::scene::scenario::repo_root_of(&catalog).join("assets/icons"),
                catalog: cat,
                registry: eyerac_sim::seeds::SeedRegistry::load(&registry)?,
                bias_deg: eyerac_sim::capture::default_bias(),
                jitter_deg: eyerac_sim::capture::default_jitter(),
            };
            let t0 = Instant::now();
            let mut times = Vec::new();
            let e = eval::run(&setup, &mut det, instances, max_frames, real_photos, &mut times)?;
            let names = det.names.clone();
            println!(
                "{} on {} ({} validation frames, {} test frames, {:.0} s)",
                model.display(),
                if kind == DatasetKind::Pictograms { format!("{} px regions of interest around simulated gaze", setup.roi_px) } else { "whole robot frames".into() },
                e.val_frames,
                e.test_frames,
                t0.elapsed().as_secs_f64()
            );
            println!("threshold {:.2} (chosen on detector-val)", e.threshold);
            for (n, t) in &e.per_class {
                println!("  {n}: {t:.2} (its own: as low as its precision {:.2} and the swap bar allow, on detector-val)", eval::SAFE_CLASS_MIN_PRECISION);
            }
            let test = e.test.report(&names, e.threshold);
            println!("test (detector-test): precision {:.3} recall {:.3} swap rate {:.4}", test.precision, test.recall, test.swap_rate);
            for (n, c) in &test.per_class {
                println!("  {n:>14}: {:>4} boxes, precision {}, recall {}", c.instances, fmt(c.precision), fmt(c.recall));
            }
            print!("{}", e.test.table(&names));
            let real = e.real_photo.as_ref().map(|c| c.report(&names, e.threshold));
            if let Some(r) = &real {
                println!("real photographs: precision {:.3} recall {:.3} swap rate {:.4}", r.precision, r.recall, r.swap_rate);
            }
            let latency = latency(&mut det, &model, setup.roi_px, kind, cli.threads)?;
            println!("latency: {latency}");
            if let Some(card) = card {
                let mut doc: serde_json::Value = std::fs::read_to_string(&card).ok().and_then(|t| serde_json::from_str(&t).ok()).unwrap_or_else(|| serde_json::json!({}));
                let per_class: serde_json::Map<String, serde_json::Value> = e.per_class.iter().map(|(n, t)| (n.clone(), serde_json::json!(t))).collect();
                // `per_class` is what YOLO_CLASS_CONFIDENCE takes (`stop=0.40`).
                doc["threshold"] = serde_json::json!({ "confidence": e.threshold, "per_class": per_class, "per_class_min_precision": eval::SAFE_CLASS_MIN_PRECISION, "chosen_on": "detector-val", "max_swap_rate": if kind == DatasetKind::Pictograms { 0.005 } else { 1.0 } });
                doc["test"] = serde_json::json!({ "seeds": "detector-test", "frames": e.test_frames, "roi_px": (kind == DatasetKind::Pictograms).then_some(setup.roi_px), "precision": test.precision, "recall": test.recall, "swap_rate": test.swap_rate, "per_class": test.per_class, "confusion": test.confusion, "confusion_axes": "rows: true class in model order, then spurious; columns: detected class, then missed" });
                if let Some(r) = real {
                    doc["real_photo"] = serde_json::json!({ "crops": real_photos, "precision": r.precision, "recall": r.recall, "swap_rate": r.swap_rate, "per_class": r.per_class });
                }
                doc["latency"] = latency;
                doc["eval_command"] = serde_json::json!(std::env::args().collect::<Vec<_>>().join(" "));
                std::fs::write(&card, serde_json::to_string_pretty(&doc)? + "\n")?;
                println!("wrote {}", card.display());
            }
        }
    }
    Ok(())
}

fn fmt(v: Option<f64>) -> String {
    v.map_or("—".into(), |v| format!("{v:.3}"))
}

/// Per-frame latency of the Rust detector on a region of interest (or the
/// robot frame) and, where the training environment has onnxruntime,
/// Python onnxruntime on the same model and image in the same run.
fn latency(det: &mut Detector, model: &Path, roi: u32, kind: DatasetKind, threads: usize) -> eyre::Result<serde_json::Value> {
    let (w, h) = if kind == DatasetKind::Pictograms { (roi, roi) } else { (640, 480) };
    // u64: 640 × 480 × 3 × 7919 does not fit a u32.
    let px: Vec<u8> = (0..u64::from(w * h * 3)).map(|i| ((i * 7919) % 251) as u8).collect();
    let img = Image { width: w, height: h, encoding: encoding::BGR8.into(), data: arrow_buffer::Buffer::from_vec(px.clone()), ..Image::default() };
    det.detect(&img).map_err(|e| eyre!(e))?;
    let mut ms: Vec<f64> = (0..100)
        .map(|_| {
            let t0 = Instant::now();
            det.detect(&img).map(|_| t0.elapsed().as_secs_f64() * 1e3)
        })
        .collect::<Result<_, _>>()
        .map_err(|e| eyre!(e))?;
    ms.sort_by(f64::total_cmp);
    let (p50, p95) = (ms[50], ms[95]);
    let mut out = serde_json::json!({ "image": format!("{w}x{h}"), "threads": threads, "rust_ms_p50": p50, "rust_ms_p95": p95 });
    let py = Path::new(".deps/train/bin/python");
    if py.is_file() {
        let file = std::env::temp_dir().join(format!("eyerac-latency-{}.png", std::process::id()));
        eyerac_sim::scene::export::write_png_bgr(&file, w, h, &px).map_err(|e| eyre!(e))?;
        let o = std::process::Command::new(py).args(["models/train/bench_ort.py"]).arg(model).arg(&file).args(["100", &threads.to_string()]).output()?;
        let text = String::from_utf8_lossy(&o.stdout).to_string();
        let num = |key: &str| text.split(key).nth(1).and_then(|r| r.trim().split(' ').next()).and_then(|v| v.parse::<f64>().ok());
        if let (Some(a), Some(b)) = (num("p50"), num("p95")) {
            out["python_ms_p50"] = serde_json::json!(a);
            out["python_ms_p95"] = serde_json::json!(b);
            out["rust_over_python_p50"] = serde_json::json!(p50 / a);
        } else {
            eprintln!("latency: Python onnxruntime did not run: {}{}", text, String::from_utf8_lossy(&o.stderr));
        }
        let _ = std::fs::remove_file(&file);
    }
    Ok(out)
}
