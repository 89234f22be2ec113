//! Natural viewing: the gaze script of a person who just looks around the
//! table — glances at cards, looks at the objects themselves (their centres,
//! their cards, near their cards), reading-like scan paths across the table,
//! rest — with intended selections at known times. Looking is not
//! commanding: the benchmark of a selection rule against the "Midas touch"
//! counts what natural looks select and send.
//!
//! The mix is fixed, so that no rule can be judged on an easy script: of the
//! natural looks, [`CARDED_SHARE`] fall on objects that carry a card, half
//! of those inside the card's box, each for 0.3–2.5 s.

use crate::SimError;
use rand::seq::IndexedRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, LogNormal};

use super::spec::Look;

/// Share of natural looks on objects that carry a card (half of them inside
/// the card's box, half on the object or beside its card).
pub const CARDED_SHARE: f64 = 0.4;
/// Their duration, s.
pub const CARDED_LOOK_S: (f64, f64) = (0.3, 2.5);
/// Glances at a card, s (their own share below).
pub const GLANCE_S: (f64, f64) = (0.25, 0.75);
/// An intended selection counts when its task is sent within this of the
/// look's start, s.
pub const INTENDED_WITHIN_S: f64 = 5.0;

/// What a viewer can look at on the table, in the user scene's frame (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Objects carrying a card the user sees whole: (object id, card centre).
    pub carded: Vec<(String, [f64; 3])>,
    /// Objects without a card (or whose card the user does not see).
    pub plain: Vec<String>,
    pub centre: [f64; 2],
    pub size: [f64; 2],
}

/// One step of the act a person makes to select on purpose (the rule
/// under test defines it: the paper's rule, a single dwell on the card).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ActStep {
    /// Look at the card for this long, s.
    Card(f64),
    /// Look off the card for this long, s: up, 12 cm above it (a look
    /// "away" in a random direction may land on another card, or this one).
    Away(f64),
}

/// An intended selection: the act's first step starts at `start_s`.
#[derive(Debug, Clone, PartialEq)]
pub struct Intended {
    pub start_s: f64,
    pub object_id: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ViewingScript {
    pub looks: Vec<Look>,
    pub intended: Vec<Intended>,
    pub seconds: f64,
}

fn look(target: impl Into<String>, hold_s: f64) -> Look {
    Look { target: target.into(), hold_s }
}

fn point(p: [f64; 3]) -> String {
    format!("point:{:.4},{:.4},{:.4}", p[0], p[1], p[2])
}

/// A natural look (or a short run of them), appended to `out`.
fn natural(rng: &mut ChaCha8Rng, t: &Table, out: &mut Vec<Look>) {
    // Fixations of free viewing: most 150–600 ms, a tail to seconds.
    let free = LogNormal::new(0.35f64.ln(), 0.55).expect("σ > 0");
    let free_s = |rng: &mut ChaCha8Rng| free.sample(rng).clamp(0.15, 4.0);
    let on_table = |rng: &mut ChaCha8Rng| [t.centre[0] + rng.random_range(-0.4..0.4) * t.size[0], t.centre[1] + rng.random_range(-0.4..0.4) * t.size[1], 0.0];
    let u: f64 = rng.random();
    let carded = t.carded.choose(rng);
    match (u, carded) {
        // On an object that carries a card: inside the card's box …
        (u, Some((id, _))) if u < CARDED_SHARE / 2.0 => out.push(look(format!("pictogram:{id}"), rng.random_range(CARDED_LOOK_S.0..CARDED_LOOK_S.1))),
        // … or on the object itself, or just beside its card.
        (u, Some((id, card))) if u < CARDED_SHARE => {
            let hold = rng.random_range(CARDED_LOOK_S.0..CARDED_LOOK_S.1);
            if rng.random_bool(0.5) {
                out.push(look(format!("object:{id}"), hold));
            } else {
                let side = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
                let near = [card[0], card[1] + side * rng.random_range(0.045..0.08), card[2] + rng.random_range(-0.03..0.04)];
                out.push(look(point(near), hold));
            }
        }
        // A glance at a card.
        (u, Some((id, _))) if u < CARDED_SHARE + 0.15 => out.push(look(format!("pictogram:{id}"), rng.random_range(GLANCE_S.0..GLANCE_S.1))),
        // An object without a card.
        (u, _) if u < CARDED_SHARE + 0.25 && !t.plain.is_empty() => {
            let id = t.plain.choose(rng).expect("not empty");
            out.push(look(format!("object:{id}"), free_s(rng)));
        }
        // Reading-like: short fixations along a line across the table.
        (u, _) if u < CARDED_SHARE + 0.45 => {
            let (a, b) = (on_table(rng), on_table(rng));
            let n = rng.random_range(3..=7);
            for k in 0..n {
                let f = k as f64 / (n - 1) as f64;
                out.push(look(point([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), 0.0]), rng.random_range(0.18..0.4)));
            }
        }
        // Rest: eyes off the table.
        _ => out.push(look("away", rng.random_range(0.4..3.0))),
    }
}

/// A script of `seconds` of viewing `table`: natural looks, and every
/// `intended_every_s` (±15 %) the act `act` at a card chosen at random,
/// preceded by a short look just above it (the person turns to the card) and
/// followed by a rest while the robot works. Same seed, same script.
pub fn natural_viewing(seed: u64, table: &Table, seconds: f64, intended_every_s: f64, act: &[ActStep]) -> Result<ViewingScript, SimError> {
    if table.carded.is_empty() {
        return Err(SimError::invalid("natural viewing", "needs a card the user sees"));
    }
    if !(seconds > 0.0 && intended_every_s > 0.0) || act.is_empty() {
        return Err(SimError::invalid("natural viewing", "needs a duration, an interval and an act"));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x4E41_5455_5241_4C00);
    let (mut looks, mut intended) = (Vec::new(), Vec::new());
    let mut t = 0.0;
    let mut next_act = intended_every_s * rng.random_range(0.5..1.0);
    while t < seconds {
        if t >= next_act {
            let (id, card) = table.carded.choose(&mut rng).expect("not empty").clone();
            looks.push(look(point([card[0], card[1], card[2] + 0.12]), 0.4));
            intended.push(Intended { start_s: t + 0.4, object_id: id.clone() });
            for step in act {
                looks.push(match step {
                    ActStep::Card(s) => look(format!("pictogram:{id}"), *s),
                    ActStep::Away(s) => look(point([card[0], card[1], card[2] + 0.12]), *s),
                });
            }
            looks.push(look("away", 1.5));
            next_act = t + intended_every_s * rng.random_range(0.85..1.15);
        } else {
            natural(&mut rng, table, &mut looks);
        }
        t = looks.iter().map(|l| l.hold_s).sum();
    }
    // The last act has its 5 s to be sent within (a rest), or its
    // selection would count as just looking.
    if let Some(rest) = intended.last().map(|i| i.start_s + INTENDED_WITHIN_S - t).filter(|r| *r > 0.0) {
        looks.push(look("away", rest));
        t += rest;
    }
    Ok(ViewingScript { looks, intended, seconds: t })
}
