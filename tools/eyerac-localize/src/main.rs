//! `eyerac-localize bench`: the localizer on random simulated tabletops,
//! objects 0.4–1.2 m from the robot's camera, against ground truth.

use std::path::PathBuf;

use clap::{Parser, Subcommand};
use eyerac::catalog::Catalog;
use eyerac::localizer::LocalizerConfig;
use eyerac_evaluation::localizer::{EvalOptions, evaluate, report};
use eyerac_sim::scene::scenario::repo_root_of;
use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
use eyre::eyre;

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
    }
    Ok(())
}
