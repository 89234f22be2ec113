//! The task catalog (`config/tasks.yml`): tasks, their pictograms, the object
//! classes each accepts, secondary objects and cue texts. The pictogram
//! detector's class ids are the tasks' positions in the file.

use std::path::{Path, PathBuf};

use serde::Deserialize;

#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PictogramArt {
    /// Icon paths under `assets/icons`, without `.svg`.
    pub icons: Vec<String>,
    /// `single` (one icon) or `pour` (first icon tilted above the second).
    #[serde(default)]
    pub layout: Option<String>,
    /// `task` (black square frame) or `stop` (red octagon).
    #[serde(default)]
    pub frame: Option<String>,
}

#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Secondary {
    pub objects: Vec<String>,
    pub timeout_s: f64,
    pub cue: String,
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub enum Action {
    /// Send the task to the robot (default).
    #[default]
    Task,
    /// Cancel what the robot is doing (the stop pictogram).
    Cancel,
}

#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Task {
    pub name: String,
    pub pictogram: PictogramArt,
    pub objects: Vec<String>,
    #[serde(default)]
    pub secondary: Option<Secondary>,
    #[serde(default)]
    pub action: Action,
    pub cue: String,
}

/// How big a real object of a class can look to the robot: the largest
/// side of the part its camera sees (a partial view is smaller than the
/// object; one that took in the table or the wall is far larger), metres.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SizeRange {
    pub min_m: f64,
    pub max_m: f64,
    /// How high its surface can rise over the table it lies on, metres
    /// (flat things: a plate, cutlery). A taller surface in its box is
    /// something in front of it, measured instead. None: not checked.
    #[serde(default)]
    pub max_height_m: Option<f64>,
    /// Its top face is a disc (a cup, a bottle, a plate): where the
    /// localizer took the centre from the middle of the top face, the face
    /// must measure about as deep as it is wide (within
    /// [`ROUND_TOP_MAX_ASPECT`]); else it was not seen whole — at a grazing
    /// angle the near rim alone, or half hidden — and its middle is not the
    /// object's centre.
    #[serde(default)]
    pub round_top: bool,
}

/// How far a round top seen whole may measure from as deep as wide (either
/// way). On the localizer benchmark (`eyerac-localize bench --views 40
/// --seed 7|11|23|31 --min-visible 0.2`, 678 round tops) this bound refused
/// 34, 22 of them more than 20 mm off and 12 within (bottles 10–19 mm),
/// and passed 5 over 20 mm; a lamp seen just above its top on a generated
/// table (38 mm off) measured 0.38.
pub const ROUND_TOP_MAX_ASPECT: f64 = 1.25;

/// What the localizer measured of an object, to be held against its class.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    /// The largest side of its points' extent, metres.
    pub largest_m: f64,
    /// How high its surface rises over its support, where one was found.
    pub height_m: Option<f64>,
    /// Its top face's depth over width, where the centre is the face's middle.
    pub top_aspect: Option<f64>,
}

#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Catalog {
    pub version: u32,
    pub tasks: Vec<Task>,
    /// Plausible sizes of the object detector's classes; the localizer
    /// refuses a target whose measured size is outside its class's range.
    /// A class without one is not checked.
    #[serde(default)]
    pub object_sizes: std::collections::BTreeMap<String, SizeRange>,
}

/// A catalog variant: another catalog with some tasks' object classes
/// replaced (an experiment's deliberately changed mapping), so the tasks
/// themselves stay defined in one file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct Variant {
    extends: PathBuf,
    objects: std::collections::BTreeMap<String, Vec<String>>,
}

/// The one setting that names the catalog file, for every component.
pub const SETTING: &str = "EYERAC_CATALOG";
/// Its old name for the gaze cursor, still read for a while.
pub const OLD_GAZE_SETTING: &str = "GAZE_CATALOG";
/// Where the catalog is when no setting names it (the repository root).
pub const DEFAULT_PATH: &str = "config/tasks.yml";

/// The catalog file `s` names: [`SETTING`], else the old
/// [`OLD_GAZE_SETTING`] (with a warning naming the new one, for the log),
/// else [`DEFAULT_PATH`].
pub fn path_from(s: &crate::settings::Settings) -> (String, Option<String>) {
    s.text_renamed(SETTING, OLD_GAZE_SETTING, DEFAULT_PATH, "the task catalog")
}

/// [`path_from`] a settings source.
pub fn path_from_settings(get: impl Fn(&str) -> Option<String>) -> (String, Option<String>) {
    path_from(&crate::settings::Settings::new(get))
}

/// A catalog that cannot be used: unreadable, not YAML, a rule it breaks
/// (each with the file it is in), or variants that extend each other.
#[derive(Debug, thiserror::Error)]
pub enum CatalogError {
    #[error("{}: {source}", path.display())]
    Read { path: PathBuf, source: std::io::Error },
    #[error("{0}")]
    Yaml(serde_yaml::Error),
    #[error("{0}")]
    Invalid(String),
    #[error("catalog variants extend each other in a loop: {}", .0.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(" → "))]
    Loop(Vec<PathBuf>),
    #[error("{}: {error}", path.display())]
    InFile { path: PathBuf, error: Box<CatalogError> },
}

impl CatalogError {
    /// The error as found in `path` (a read error and a loop name their files already).
    fn in_file(self, path: &Path) -> Self {
        match self {
            e @ (Self::Read { .. } | Self::Loop(_) | Self::InFile { .. }) => e,
            e => Self::InFile { path: path.to_path_buf(), error: Box::new(e) },
        }
    }
}

impl Catalog {
    pub fn load(path: &Path) -> Result<Self, CatalogError> {
        Self::load_from(path, &mut Vec::new())
    }

    /// `chain`: the files being loaded, outermost first, so a variant that
    /// extends itself (directly or through others) is an error, not an
    /// endless recursion.
    fn load_from(path: &Path, chain: &mut Vec<PathBuf>) -> Result<Self, CatalogError> {
        let key = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
        if chain.contains(&key) {
            return Err(CatalogError::Loop(chain.iter().cloned().chain([key]).collect()));
        }
        chain.push(key);
        let text = std::fs::read_to_string(path).map_err(|source| CatalogError::Read { path: path.to_path_buf(), source })?;
        let doc: serde_yaml::Value = serde_yaml::from_str(&text).map_err(|e| CatalogError::Yaml(e).in_file(path))?;
        if doc.get("extends").is_none() {
            return Self::parse(&text).map_err(|e| e.in_file(path));
        }
        let v: Variant = serde_yaml::from_value(doc).map_err(|e| CatalogError::Yaml(e).in_file(path))?;
        let base_path = path.parent().unwrap_or(Path::new(".")).join(&v.extends);
        let mut c = Self::load_from(&base_path, chain)?;
        for (task, objects) in v.objects {
            let t = c.tasks.iter_mut().find(|t| t.name == task).ok_or_else(|| CatalogError::Invalid(format!("no task {task:?} in {}", base_path.display())).in_file(path))?;
            t.objects = objects;
        }
        c.validate().map_err(|e| e.in_file(path))?;
        Ok(c)
    }

    pub fn parse(text: &str) -> Result<Self, CatalogError> {
        let c: Self = serde_yaml::from_str(text).map_err(CatalogError::Yaml)?;
        c.validate()?;
        Ok(c)
    }

    fn validate(&self) -> Result<(), CatalogError> {
        let invalid = |why: String| Err(CatalogError::Invalid(why));
        if self.version != 1 {
            return invalid(format!("catalog version {} (this build reads 1)", self.version));
        }
        if self.tasks.is_empty() {
            return invalid("catalog has no tasks".into());
        }
        for (i, t) in self.tasks.iter().enumerate() {
            if t.name.is_empty() || t.name.chars().any(|c| !(c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')) {
                return invalid(format!("task {i}: name {:?} must be lowercase letters, digits and '-'", t.name));
            }
            if self.tasks[..i].iter().any(|o| o.name == t.name) {
                return invalid(format!("task {:?} appears twice", t.name));
            }
            if t.pictogram.icons.is_empty() {
                return invalid(format!("task {:?}: pictogram has no icon", t.name));
            }
            match (t.action, t.objects.is_empty()) {
                (Action::Task, true) => return invalid(format!("task {:?}: no object classes", t.name)),
                (Action::Cancel, false) => return invalid(format!("task {:?}: a cancel acts on no object", t.name)),
                _ => {}
            }
            if let Some(s) = &t.secondary
                && (s.objects.is_empty() || !(s.timeout_s.is_finite() && s.timeout_s > 0.0))
            {
                return invalid(format!("task {:?}: secondary needs objects and timeout_s > 0", t.name));
            }
        }
        for (class, r) in &self.object_sizes {
            if !(r.min_m.is_finite() && r.max_m.is_finite() && r.min_m > 0.0 && r.max_m > r.min_m) {
                return invalid(format!("object_sizes.{class}: needs 0 < min_m < max_m"));
            }
            if r.max_height_m.is_some_and(|h| !(h.is_finite() && h > 0.0)) {
                return invalid(format!("object_sizes.{class}: max_height_m must be above 0"));
            }
        }
        Ok(())
    }

    /// Why an object of `class` measured as `m` cannot be one, or cannot
    /// have been located from what was seen of it (None: it can, or its
    /// class has no range).
    pub fn implausible(&self, class: &str, m: &Measured) -> Option<String> {
        let r = self.object_sizes.get(class)?;
        let largest_m = m.largest_m;
        if !largest_m.is_finite() {
            return Some(format!("a {class} of no measurable size"));
        }
        if largest_m < r.min_m || largest_m > r.max_m {
            return Some(format!("a {class} {:.0} mm across is not one (a {class} is {:.0}–{:.0} mm)", largest_m * 1e3, r.min_m * 1e3, r.max_m * 1e3));
        }
        if let (Some(h), Some(max)) = (m.height_m, r.max_height_m)
            && !(h <= max)
        {
            return Some(format!("a {class} whose surface rises {:.0} mm over the table is not one (at most {:.0} mm): something in front of it", h * 1e3, max * 1e3));
        }
        let a = m.top_aspect.filter(|_| r.round_top)?;
        (!(a <= ROUND_TOP_MAX_ASPECT && a * ROUND_TOP_MAX_ASPECT >= 1.0))
            .then(|| format!("a {class}'s round top measured {a:.2} times as deep as wide: not seen whole (at a grazing angle, or partly hidden), so its middle is not the {class}'s centre"))
    }

    /// The pictogram detector's class names, in class-id order.
    pub fn pictogram_classes(&self) -> Vec<String> {
        self.tasks.iter().map(|t| t.name.clone()).collect()
    }

    pub fn task(&self, name: &str) -> Option<&Task> {
        self.tasks.iter().find(|t| t.name == name)
    }

    /// Every object class any task names (primary or secondary), sorted.
    pub fn object_classes(&self) -> Vec<String> {
        let mut v: Vec<String> = self.tasks.iter().flat_map(|t| t.objects.iter().chain(t.secondary.iter().flat_map(|s| s.objects.iter()))).cloned().collect();
        v.sort();
        v.dedup();
        v
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_catalog_setting_has_one_name_and_the_old_one_still_works_with_a_warning() {
        let from = |pairs: &'static [(&'static str, &'static str)]| path_from_settings(move |k| pairs.iter().find(|p| p.0 == k).map(|p| p.1.to_string()));
        assert_eq!(from(&[]), (DEFAULT_PATH.to_string(), None));
        assert_eq!(from(&[("EYERAC_CATALOG", "a.yml"), ("GAZE_CATALOG", "b.yml")]), ("a.yml".to_string(), None));
        let (path, warning) = from(&[("GAZE_CATALOG", "b.yml")]);
        assert_eq!(path, "b.yml");
        assert!(warning.unwrap().contains("EYERAC_CATALOG"));
    }

    use super::*;

    fn shipped() -> Catalog {
        Catalog::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/tasks.yml")).unwrap()
    }

    #[test]
    fn shipped_catalog_has_the_papers_tasks_and_stop() {
        let c = shipped();
        assert_eq!(c.pictogram_classes(), ["drink", "fill-cup", "eat", "scratch", "switch-light", "brush", "pick", "place", "stop", "hand-over"]);
        let fill = c.task("fill-cup").unwrap();
        assert_eq!(fill.objects, ["bottle"]);
        assert_eq!(fill.secondary.as_ref().unwrap().objects, ["cup"]);
        assert_eq!(c.task("stop").unwrap().action, Action::Cancel);
    }

    #[test]
    fn a_variant_changes_only_the_mapping_it_names() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let v = Catalog::load(&root.join("scenarios/catalogs/su2-broken-mapping.yml")).unwrap();
        let base = shipped();
        assert_eq!(v.task("place").unwrap().objects, ["not-a-detector-class"]);
        assert_eq!(v.pictogram_classes(), base.pictogram_classes());
        for t in base.tasks.iter().filter(|t| t.name != "place") {
            assert_eq!(v.task(&t.name), Some(t));
        }
    }

    #[test]
    fn variants_that_extend_each_other_in_a_loop_are_refused() {
        let dir = std::env::temp_dir().join(format!("eyerac-catalog-loop-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("self.yml"), "extends: self.yml\nobjects: {}\n").unwrap();
        std::fs::write(dir.join("a.yml"), "extends: b.yml\nobjects: {}\n").unwrap();
        std::fs::write(dir.join("b.yml"), "extends: a.yml\nobjects: {}\n").unwrap();
        for f in ["self.yml", "a.yml"] {
            let e = Catalog::load(&dir.join(f)).unwrap_err();
            assert!(matches!(e, CatalogError::Loop(_)) && e.to_string().contains("loop"), "{f}: {e}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bad_catalogs_are_refused_with_a_reason() {
        let ok = "version: 1\ntasks:\n  - {name: drink, pictogram: {icons: [a]}, objects: [cup], cue: d}\n";
        assert!(Catalog::parse(ok).is_ok());
        for (bad, why) in [
            (ok.replace("version: 1", "version: 2"), "version"),
            (ok.replace("objects: [cup]", "objects: []"), "no object"),
            (ok.replace("name: drink", "name: Drink"), "lowercase"),
            (ok.replace("icons: [a]", "icons: []"), "icon"),
            (format!("{ok}  - {{name: drink, pictogram: {{icons: [a]}}, objects: [cup], cue: d}}\n"), "twice"),
            (ok.replace("cue: d", "cue: d, colour: red"), "unknown field"),
        ] {
            let e = Catalog::parse(&bad).unwrap_err().to_string();
            assert!(e.contains(why), "{why}: {e}");
        }
    }

    #[test]
    fn object_sizes_refuse_what_no_object_of_the_class_measures_and_check_their_ranges() {
        let c = Catalog::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/tasks.yml")).unwrap();
        let size = |largest_m: f64, height_m: Option<f64>| Measured { largest_m, height_m, top_aspect: None };
        assert_eq!(c.implausible("cup", &size(0.08, Some(0.09))), None);
        assert!(c.implausible("cup", &size(0.62, None)).unwrap().contains("620 mm"));
        assert!(c.implausible("cup", &size(0.01, None)).is_some());
        assert!(c.implausible("cup", &size(f64::NAN, None)).is_some());
        assert_eq!(c.implausible("teapot", &size(3.0, Some(3.0))), None, "no range: not checked");
        // A plate lies flat: a surface 20 cm over the table in its box is
        // what stands in front of it. Without a support, no height to check.
        assert_eq!(c.implausible("plate", &size(0.22, Some(0.02))), None);
        assert!(c.implausible("plate", &size(0.22, Some(0.20))).unwrap().contains("200 mm over the table"));
        assert!(c.implausible("plate", &size(0.22, Some(f64::NAN))).is_some());
        assert_eq!(c.implausible("plate", &size(0.22, None)), None);
        // Every class a shipped task acts on has a range.
        for t in &c.tasks {
            for class in t.objects.iter().chain(t.secondary.iter().flat_map(|s| &s.objects)) {
                assert!(c.object_sizes.contains_key(class), "{}: {class} has no object_sizes entry", t.name);
            }
        }
        let bad = "version: 1\ntasks:\n  - { name: drink, pictogram: { icons: [a] }, objects: [cup], cue: d }\nobject_sizes:\n  cup: { min_m: 0.3, max_m: 0.1 }\n";
        assert!(Catalog::parse(bad).unwrap_err().to_string().contains("object_sizes.cup"));
        let bad = bad.replace("min_m: 0.3, max_m: 0.1", "min_m: 0.03, max_m: 0.25, max_height_m: 0");
        assert!(Catalog::parse(&bad).unwrap_err().to_string().contains("max_height_m"));
    }

    #[test]
    fn a_round_top_not_seen_about_as_deep_as_wide_gives_no_centre_and_other_tops_are_not_held_to_it() {
        let c = Catalog::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/tasks.yml")).unwrap();
        let top = |top_aspect: f64| Measured { largest_m: 0.12, height_m: Some(0.03), top_aspect: Some(top_aspect) };
        for seen_whole in [1.0, 0.85, 1.2, 1.0 / ROUND_TOP_MAX_ASPECT] {
            assert_eq!(c.implausible("cup", &top(seen_whole)), None, "{seen_whole}");
        }
        // A lamp seen just above its top: the near rim only (38 mm off on a
        // generated table); a plate half hidden by its neighbour.
        assert!(c.implausible("lamp", &top(0.38)).unwrap().contains("not seen whole"));
        assert!(c.implausible("plate", &top(1.8)).unwrap().contains("not seen whole"));
        assert!(c.implausible("cup", &top(f64::NAN)).is_some(), "NaN is no top seen whole");
        // A box's or a book's top is a rectangle of any proportion.
        assert_eq!(c.implausible("book", &top(4.0)), None);
        assert_eq!(c.implausible("box", &top(0.3)), None);
        // The centre taken another way: no top face to hold.
        assert_eq!(c.implausible("cup", &Measured { top_aspect: None, ..top(1.0) }), None);
    }
}
