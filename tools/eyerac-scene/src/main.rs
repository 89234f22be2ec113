//! `eyerac-scene`: the scene simulator's command line.
//!   render       a scenario to a session folder (frames, depth, ground truth)
//!   export-yolo  an Ultralytics YOLO training set (pictograms or objects)
//!   pictograms   the printable sheet and one SVG per pictogram
//!   bench        render cost per frame, per camera

use eyerac::stats::percentile;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};
use eyerac::catalog::Catalog;
use eyerac_sim::scene::export::{self, DatasetKind};
use eyerac_sim::scene::pictogram;
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
use eyre::{bail, eyre};

#[derive(Parser)]
#[command(version, about = "EyeRAC scene simulator")]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Clone, Copy, ValueEnum)]
enum Kind {
    Pictograms,
    Objects,
}

#[derive(Subcommand)]
enum Cmd {
    /// Render a scenario (scenarios/*.yml) into a session folder.
    Render {
        scenario: PathBuf,
        #[arg(long)]
        out: PathBuf,
        #[arg(long, default_value_t = 5.0)]
        seconds: f64,
        #[arg(long, default_value_t = 30.0)]
        fps: f64,
        #[arg(long, default_value_t = 15.0)]
        robot_fps: f64,
        #[arg(long, default_value_t = 120.0)]
        gaze_hz: f64,
    },
    /// Write (or extend) a YOLO data set of random tabletop scenes.
    ExportYolo {
        #[arg(long, value_enum)]
        kind: Kind,
        #[arg(long)]
        out: PathBuf,
        /// Seed range of config/seeds.yml the frames come from; its use
        /// (train, val, report) names the split folder.
        #[arg(long, default_value = "detector-train")]
        seeds: String,
        /// Frames first-frame..first-frame+frames of the range (files are
        /// named by seed: a later call extends the set).
        #[arg(long, default_value_t = 0)]
        first_frame: u64,
        #[arg(long, default_value_t = 500)]
        frames: u64,
        /// Pictograms: square crops of this many pixels around simulated
        /// gaze (the operator's region of interest) instead of whole frames.
        #[arg(long)]
        roi: Option<u32>,
        #[arg(long, default_value = "config/seeds.yml")]
        registry: PathBuf,
        /// Scene files whose rooms, tables and lighting are reused.
        #[arg(long, num_args = 1.., default_values = ["scenes/kitchen-a.yml", "scenes/kitchen-b.yml"])]
        templates: Vec<PathBuf>,
        #[arg(long, default_value = "scenes/objects.yml")]
        objects: PathBuf,
        #[arg(long, default_value = "config/tasks.yml")]
        catalog: PathBuf,
    },
    /// Write assets/pictograms: the printable A4 sheet and one SVG each.
    Pictograms {
        #[arg(long, default_value = "assets/pictograms")]
        out: PathBuf,
        #[arg(long, default_value = "config/tasks.yml")]
        catalog: PathBuf,
        #[arg(long, default_value_t = 50.0)]
        size_mm: f64,
    },
    /// Views for `eyerac-localize hand-eye`: the default ChArUco board on
    /// the scenario's table, seen by its robot camera from arm poses
    /// around it; its true camera mount in OUT/truth.json.
    HandEyeViews {
        #[arg(default_value = "scenarios/su1.yml")]
        scenario: PathBuf,
        #[arg(long, default_value_t = 12)]
        views: usize,
        #[arg(long)]
        out: PathBuf,
    },
    /// Time rendering of both cameras of a scenario.
    Bench {
        #[arg(default_value = "scenarios/su1.yml")]
        scenario: PathBuf,
        #[arg(long, default_value_t = 30)]
        frames: u64,
    },
}

fn load_scenario(p: &Path) -> eyre::Result<Scenario> {
    Scenario::load(p, &repo_root_of(p)).map_err(|e| eyre!(e))
}

fn main() -> eyre::Result<()> {
    match Cli::parse().cmd {
        Cmd::HandEyeViews { scenario, views, out } => {
            let s = load_scenario(&scenario)?;
            let truth = eyerac_sim::scene::hand_eye_views::render_hand_eye_views(&s, &eyerac::hand_eye::BoardSpec::default(), views, &out).map_err(|e| eyre!(e))?;
            println!("{views} views of the board → {}; true LOCALIZER_HAND_EYE={}", out.display(), eyerac::transforms::format_pose6(&truth));
        }
        Cmd::Render { scenario, out, seconds, fps, robot_fps, gaze_hz } => {
            if !(fps > 0.0 && robot_fps > 0.0 && gaze_hz > 0.0 && seconds > 0.0) {
                bail!("--seconds, --fps, --robot-fps and --gaze-hz must be > 0");
            }
            let s = load_scenario(&scenario)?;
            let t0 = Instant::now();
            let (w, r) = export::render_session(&s, &out, seconds, fps, robot_fps, gaze_hz).map_err(|e| eyre!(e))?;
            std::fs::copy(&scenario, out.join("scenario.yml"))?;
            println!("{}: {w} world frames, {r} robot frames → {} in {:.1} s", s.spec.name, out.display(), t0.elapsed().as_secs_f64());
        }
        Cmd::ExportYolo { kind, out, seeds, first_frame, frames, roi, registry, templates, objects, catalog } => {
            use eyerac_sim::seeds::{SeedRegistry, SeedUse};
            let lib = ObjectLibrary::load(&objects).map_err(|e| eyre!(e))?;
            let cat = Catalog::load(&catalog).map_err(|e| eyre!(e))?;
            let temps: Vec<SceneSpec> = templates.iter().map(|p| SceneSpec::load(p)).collect::<Result<_, _>>().map_err(|e| eyre!(e))?;
            let icons = repo_root_of(&catalog).join("assets/icons");
            let reg = SeedRegistry::load(&registry)?;
            let range = reg.range(&seeds)?;
            let split = match range.purpose {
                SeedUse::Train => "train",
                SeedUse::Val => "val",
                SeedUse::Report => "test",
                SeedUse::Tune => bail!("seed range {seeds:?} is for tuning, not for a detector's data set"),
            };
            let kind = match kind {
                Kind::Pictograms => DatasetKind::Pictograms,
                Kind::Objects => DatasetKind::Objects,
            };
            let plan = export::ExportPlan { kind, split: split.into(), range_name: seeds, range, first_frame, frames, roi_px: roi, photos: reg.photos_for(&range).to_vec() };
            let t0 = Instant::now();
            let (images, boxes) = export::export_yolo(&out, &plan, &temps, &lib, &cat, &icons).map_err(|e| eyre!(e))?;
            println!("{frames} frames → {images} images, {boxes} boxes in {}/{split} in {:.1} s", out.display(), t0.elapsed().as_secs_f64());
        }
        Cmd::Pictograms { out, catalog, size_mm } => {
            let cat = Catalog::load(&catalog).map_err(|e| eyre!(e))?;
            let icons = repo_root_of(&catalog).join("assets/icons");
            std::fs::create_dir_all(&out)?;
            let sheet = pictogram::sheet(&cat, &icons, size_mm).map_err(|e| eyre!(e))?;
            std::fs::write(out.join(format!("sheet-a4-{size_mm}mm.svg")), sheet)?;
            for t in &cat.tasks {
                std::fs::write(out.join(format!("{}.svg", t.name)), pictogram::svg(t, &icons, size_mm).map_err(|e| eyre!(e))?)?;
            }
            println!("{} pictograms → {}", cat.tasks.len(), out.display());
        }
        Cmd::Bench { scenario, frames } => {
            use eyerac_sim::scene::render::{ColorEffects, develop, raycast};
            use eyerac_sim::scene::truth::frame_truth;
            let t_load = Instant::now();
            let s = load_scenario(&scenario)?;
            let load_s = t_load.elapsed().as_secs_f64();
            let (mut user, mut cast, mut dev, mut truth, mut robot) = (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let ms = |t: Instant| t.elapsed().as_secs_f64() * 1e3;
            for i in 0..frames.max(1) {
                let t = i as f64 / 30.0;
                let t0 = Instant::now();
                let _ = s.render_user(i, t).map_err(|e| eyre!(e))?;
                user.push(ms(t0));
                // The same frame's stages, timed apart.
                let cam = s.head_camera(t);
                let t0 = Instant::now();
                let r = raycast(&s.user_world, &cam, true);
                cast.push(ms(t0));
                let t0 = Instant::now();
                develop(&r, &ColorEffects { optics_sigma: 0.7, motion_px: [2.0, 1.0], noise: 3.0 }, i).map_err(|e| eyre!(e))?;
                dev.push(ms(t0));
                let t0 = Instant::now();
                let _ = frame_truth(&s.user_world, &cam, &r, "world", i, t);
                truth.push(ms(t0));
                let t0 = Instant::now();
                let _ = s.render_robot(i, t).map_err(|e| eyre!(e))?;
                robot.push(ms(t0));
            }
            let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
            println!("scene render cost, {} ({frames} frames, {cores} threads; scenario load incl. robot ray casts {:.0} ms)", s.spec.name, load_s * 1e3);
            let row = |name: &str, v: &mut Vec<f64>| println!("  {name:<58} p50 {:>7.1} ms  p95 {:>7.1} ms", percentile(v, 0.5), percentile(v, 0.95));
            row(&format!("user world camera {}x{}, whole frame", s.head.width, s.head.height), &mut user);
            row("  ray cast (colour, ids, depth)", &mut cast);
            row("  camera effects (blur, noise, 8-bit)", &mut dev);
            row("  ground truth (boxes, visibility)", &mut truth);
            row(&format!("robot RGB-D colour {}x{} + depth {}x{}, whole frame", s.rgbd.color.width, s.rgbd.color.height, s.rgbd.depth.width, s.rgbd.depth.height), &mut robot);
        }
    }
    Ok(())
}
