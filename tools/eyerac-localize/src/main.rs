//! `eyerac-localize bench`: the localizer on random simulated tabletops,
//! objects 0.4–1.2 m from the robot's camera, against ground truth.
//! `eyerac-localize board` and `hand-eye`: the ChArUco board to print, and
//! the hand-eye calibration from views of it (`LOCALIZER_HAND_EYE`).

use std::path::PathBuf;

use clap::{Parser, Subcommand};
use eyerac::catalog::Catalog;
use eyerac::localizer::LocalizerConfig;
use eyerac_evaluation::localizer::{EvalOptions, evaluate, report};
use eyerac_sim::scene::scenario::repo_root_of;
use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
use eyre::eyre;
use opencv::prelude::*;

#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Position error of the localizer's target against the objects' true
    /// centres (LOCALIZER_* settings from the environment apply).
    Bench {
        #[arg(long, default_value_t = 40)]
        views: usize,
        #[arg(long, default_value_t = 7)]
        seed: u64,
        /// Each box side moves by up to this share of its size (detector noise).
        #[arg(long, default_value_t = 0.03)]
        box_jitter: f64,
        /// Scenes without pictogram cards (what the cards cost in accuracy).
        #[arg(long)]
        without_cards: bool,
        /// Do not tell the localizer where the cards are (no homography).
        #[arg(long)]
        hide_card_quads: bool,
        /// Leave out objects seen less than this share (lower: objects
        /// behind others are cases too).
        #[arg(long, default_value_t = eyerac_evaluation::localizer::MIN_VISIBLE)]
        min_visible: f64,
        #[arg(long = "template", default_values = ["scenes/kitchen-a.yml", "scenes/kitchen-b.yml"])]
        templates: Vec<PathBuf>,
        #[arg(long, default_value = "scenes/objects.yml")]
        objects: PathBuf,
        #[arg(long, default_value = "config/tasks.yml")]
        catalog: PathBuf,
    },
    /// Write the ChArUco board to print for `hand-eye` (PNG at `--dpi`;
    /// print it at 100 %, then measure a square: `--square-mm` must say
    /// what the print shows).
    Board {
        #[command(flatten)]
        board: BoardArgs,
        #[arg(long, default_value_t = 300.0)]
        dpi: f64,
        #[arg(long, default_value = "charuco-board.png")]
        out: PathBuf,
    },
    /// Hand-eye calibration of the robot's camera on the arm: a views folder
    /// (camera_info.json, views.jsonl with each view's image and the end
    /// effector's pose from the arm's ArmState; docs/localizer.md) of the
    /// board lying still, seen from 6 or more arm poses turned about
    /// different axes. Prints end effector ← camera as LOCALIZER_HAND_EYE
    /// and how well the views agree; fails where they disagree by more
    /// than --max-spread-mm / --max-spread-deg.
    HandEye {
        views: PathBuf,
        #[command(flatten)]
        board: BoardArgs,
        #[arg(long, default_value_t = 5.0)]
        max_spread_mm: f64,
        #[arg(long, default_value_t = 1.0)]
        max_spread_deg: f64,
        /// Set it in this dataflow's localizer `env:` (one line changes).
        #[arg(long)]
        write: Option<PathBuf>,
    },
}

/// The printed board (eyerac::hand_eye::BoardSpec; the defaults: 7 × 5
/// squares of 40 mm, 30 mm markers, 280 × 200 mm on A4).
#[derive(clap::Args)]
struct BoardArgs {
    #[arg(long, default_value_t = 7)]
    squares_x: i32,
    #[arg(long, default_value_t = 5)]
    squares_y: i32,
    #[arg(long, default_value_t = 40.0)]
    square_mm: f64,
    #[arg(long, default_value_t = 30.0)]
    marker_mm: f64,
}

impl BoardArgs {
    fn spec(&self) -> eyerac::hand_eye::BoardSpec {
        eyerac::hand_eye::BoardSpec { squares_x: self.squares_x, squares_y: self.squares_y, square_m: self.square_mm / 1e3, marker_m: self.marker_mm / 1e3 }
    }
}

/// `hand-eye`: detect the board in every view, solve, check, print (and write).
fn hand_eye(dir: &std::path::Path, board: &eyerac::hand_eye::BoardSpec, max_spread: (f64, f64), write: Option<&std::path::Path>) -> eyre::Result<()> {
    use eyerac::hand_eye::{View, read_views, solve};
    let (camera, records) = read_views(dir)?;
    let mut views = Vec::new();
    for r in &records {
        let path = dir.join(&r.image);
        let gray = opencv::imgcodecs::imread(&path, opencv::imgcodecs::IMREAD_GRAYSCALE)?;
        if gray.empty() {
            eyre::bail!("{}: not an image", path.display());
        }
        match board.detect(&gray, &camera.color)? {
            Some(v) => {
                println!("  {}: {} corners, {:.2} px rms, board {:.3} m away", r.image, v.corners, v.rms_px, v.camera_from_board.translation.vector.norm());
                views.push(View { base_from_ee: r.base_from_ee, camera_from_board: v.camera_from_board });
            }
            None => println!("  {}: board not found (left out)", r.image),
        }
    }
    let c = solve(&views)?;
    let setting = eyerac::transforms::format_pose6(&c.ee_from_camera);
    println!("{} of {} views; the board's pose in the base through each view within {:.1} mm and {:.2}° of one pose", c.views, records.len(), c.spread_mm, c.spread_deg);
    if c.spread_mm > max_spread.0 || c.spread_deg > max_spread.1 {
        eyre::bail!(
            "the views disagree by more than {} mm / {}°: not a calibration (the board moved, the arm poses were not those of the images, or --square-mm is not the print's)",
            max_spread.0,
            max_spread.1
        );
    }
    println!("LOCALIZER_HAND_EYE={setting}");
    if let Some(path) = write {
        let text = std::fs::read_to_string(path)?;
        std::fs::write(path, eyerac::settings::with_node_env(&text, "localizer", "LOCALIZER_HAND_EYE", &setting).map_err(|e| eyre!("{}: {e}", path.display()))?)?;
        println!("set in {}'s localizer env", path.display());
    }
    Ok(())
}

fn main() -> eyre::Result<()> {
    match Cli::parse().cmd {
        Cmd::Bench { views, seed, box_jitter, without_cards, hide_card_quads, min_visible, templates, objects, catalog } => {
            let lib = ObjectLibrary::load(&objects).map_err(|e| eyre!(e))?;
            let cat = Catalog::load(&catalog).map_err(|e| eyre!(e))?;
            let temps: Vec<SceneSpec> = templates.iter().map(|p| SceneSpec::load(p)).collect::<Result<_, _>>().map_err(|e| eyre!(e))?;
            let icons = repo_root_of(&catalog).join("assets/icons");
            let cfg = LocalizerConfig::from_settings(eyerac::settings::env).map_err(|e| eyre!(e))?;
            let cases = evaluate(&temps, &lib, &cat, &icons, &EvalOptions { views, seed, box_jitter, without_cards, hide_card_quads, min_visible }, &cfg).map_err(|e| eyre!(e))?;
            println!(
                "localizer accuracy: {views} random views (seed {seed}), box jitter ±{:.0}%, objects {}–{} m, ≥{:.0}% visible, not cut by the image edge",
                box_jitter * 100.0,
                eyerac_evaluation::localizer::MIN_DEPTH_M,
                eyerac_evaluation::localizer::MAX_DEPTH_M,
                min_visible * 100.0
            );
            print!("{}", report(&cases));
            println!("goal: p50 ≤ 10 mm, p95 ≤ 20 mm (error of the target against the object's true centre; centroid50: the visible surface's centroid, for comparison)");
        }
        Cmd::Board { board, dpi, out } => {
            let spec = board.spec();
            let img = spec.image(dpi / 0.0254)?;
            if !opencv::imgcodecs::imwrite_def(&out, &img)? {
                eyre::bail!("{}: not written", out.display());
            }
            let (w, h) = spec.size_m();
            println!("{}: {} × {} squares of {} mm, markers {} mm ({:.0} × {:.0} mm at {dpi} dpi)", out.display(), spec.squares_x, spec.squares_y, board.square_mm, board.marker_mm, w * 1e3, h * 1e3);
        }
        Cmd::HandEye { views, board, max_spread_mm, max_spread_deg, write } => hand_eye(&views, &board.spec(), (max_spread_mm, max_spread_deg), write.as_deref())?,
    }
    Ok(())
}
