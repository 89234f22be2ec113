//! The seed registry (`config/seeds.yml`): named, non-overlapping seed
//! ranges and what scenes made from each may be used for. A data set or
//! benchmark asks for a range by name, so a report seed can never slip
//! into training or tuning.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;

/// What scenes from a range may be used for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SeedUse {
    /// Fits model weights.
    Train,
    /// Picks a model's checkpoint and operating threshold.
    Val,
    /// Fits a component's thresholds and design choices.
    Tune,
    /// Published figures: nothing is fitted to them.
    Report,
}

/// An inclusive range of seeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeedRange {
    pub first: u64,
    pub last: u64,
    #[serde(rename = "use")]
    pub purpose: SeedUse,
}

impl SeedRange {
    pub fn len(&self) -> u64 {
        self.last - self.first + 1
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    /// The `i`-th seed of the range; an error when the range is too short.
    pub fn seed(&self, name: &str, i: u64) -> Result<u64, SeedError> {
        if i < self.len() { Ok(self.first + i) } else { Err(SeedError::Exhausted { name: name.into(), len: self.len(), asked: i + 1 }) }
    }

    fn overlaps(&self, o: &SeedRange) -> bool {
        self.first <= o.last && o.first <= self.last
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SeedError {
    #[error("{path}: {reason}")]
    File { path: String, reason: String },
    #[error("seed range {name:?} is not in the registry (known: {known})")]
    Unknown { name: String, known: String },
    #[error("seed ranges {a:?} and {b:?} overlap")]
    Overlap { a: String, b: String },
    #[error("seed range {name:?}: first > last")]
    Reversed { name: String },
    #[error("seed range {name:?} holds {len} seeds, {asked} asked")]
    Exhausted { name: String, len: u64, asked: u64 },
    #[error("photo {photo:?} is both in fit_photos and in report_photos")]
    SharedPhoto { photo: String },
}

/// `config/seeds.yml`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeedRegistry {
    pub ranges: BTreeMap<String, SeedRange>,
    /// Photographs for the surfaces of train, val and tune scenes.
    pub fit_photos: Vec<String>,
    /// Photographs only report scenes show.
    pub report_photos: Vec<String>,
}

impl SeedRegistry {
    /// Loads and checks the registry: ranges well-formed, disjoint, photo
    /// pools disjoint.
    pub fn load(path: &Path) -> Result<Self, SeedError> {
        let file = |reason: String| SeedError::File { path: path.display().to_string(), reason };
        let text = std::fs::read_to_string(path).map_err(|e| file(e.to_string()))?;
        let r: Self = serde_yaml::from_str(&text).map_err(|e| file(e.to_string()))?;
        r.check()?;
        Ok(r)
    }

    pub fn check(&self) -> Result<(), SeedError> {
        for (name, r) in &self.ranges {
            if r.first > r.last {
                return Err(SeedError::Reversed { name: name.clone() });
            }
        }
        let all: Vec<_> = self.ranges.iter().collect();
        for (i, (a, ra)) in all.iter().enumerate() {
            for (b, rb) in &all[i + 1..] {
                if ra.overlaps(rb) {
                    return Err(SeedError::Overlap { a: (*a).clone(), b: (*b).clone() });
                }
            }
        }
        if let Some(p) = self.fit_photos.iter().find(|p| self.report_photos.contains(p)) {
            return Err(SeedError::SharedPhoto { photo: p.clone() });
        }
        Ok(())
    }

    pub fn range(&self, name: &str) -> Result<SeedRange, SeedError> {
        self.ranges.get(name).copied().ok_or_else(|| SeedError::Unknown { name: name.into(), known: self.ranges.keys().cloned().collect::<Vec<_>>().join(", ") })
    }

    /// The photographs scenes from `range` may show on their surfaces.
    pub fn photos_for(&self, range: &SeedRange) -> &[String] {
        if range.purpose == SeedUse::Report { &self.report_photos } else { &self.fit_photos }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn registry() -> SeedRegistry {
        SeedRegistry::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/seeds.yml")).expect("config/seeds.yml loads")
    }

    #[test]
    fn the_shipped_registry_has_disjoint_ranges_and_photo_pools() {
        let r = registry();
        r.check().unwrap();
        for name in ["detector-train", "detector-val", "detector-test", "random-scenes-tune", "random-scenes-report", "natural-viewing-tune", "natural-viewing-report"] {
            r.range(name).unwrap();
        }
        assert_eq!(r.range("detector-test").unwrap().purpose, SeedUse::Report);
        assert_eq!(r.range("detector-train").unwrap().purpose, SeedUse::Train);
    }

    #[test]
    fn every_report_range_is_apart_from_every_fitted_range() {
        let r = registry();
        for (a, ra) in r.ranges.iter().filter(|(_, x)| x.purpose == SeedUse::Report) {
            for (b, rb) in r.ranges.iter().filter(|(_, x)| x.purpose != SeedUse::Report) {
                assert!(!ra.overlaps(rb), "{a} overlaps {b}");
            }
        }
        assert!(r.photos_for(&r.range("detector-test").unwrap()).iter().all(|p| !r.fit_photos.contains(p)));
    }

    #[test]
    fn overlapping_ranges_and_shared_photos_are_refused() {
        let mut r = registry();
        let t = r.range("detector-train").unwrap();
        r.ranges.insert("sneaky".into(), SeedRange { first: t.last, last: t.last + 5, purpose: SeedUse::Report });
        assert!(matches!(r.check(), Err(SeedError::Overlap { .. })));
        let mut r = registry();
        let p = r.fit_photos[0].clone();
        r.report_photos.push(p);
        assert!(matches!(r.check(), Err(SeedError::SharedPhoto { .. })));
    }

    #[test]
    fn a_range_gives_its_seeds_in_order_and_says_when_it_runs_out() {
        let r = SeedRange { first: 10, last: 12, purpose: SeedUse::Tune };
        assert_eq!(r.seed("x", 0), Ok(10));
        assert_eq!(r.seed("x", 2), Ok(12));
        assert!(matches!(r.seed("x", 3), Err(SeedError::Exhausted { len: 3, asked: 4, .. })));
        assert!(registry().range("nope").unwrap_err().to_string().contains("detector-train"));
    }
}
