//! Every node's and operator's settings (a dataflow's `env:`, a node's
//! flags): read by one [`Settings`] reader, each declared where it is read —
//! name, kind, default, one line of doc, its unit from its name's suffix —
//! so that a component's list of settings (a node's `--help`, each
//! package's README table, checked by a test) is the list its code reads.
//! One error style for every node and operator.

use std::cell::RefCell;
use std::fmt::Display;
use std::str::FromStr;

/// One setting as its reader declared it.
#[derive(Debug, Clone, PartialEq)]
pub struct Declared {
    pub name: &'static str,
    /// `number`, `integer`, `yes/no`, `text`, a choice (`dwell | look-again`), …
    pub kind: String,
    /// As a person would write it; `required` or `none` (unset is allowed).
    pub default: String,
    pub doc: &'static str,
}

impl Declared {
    /// The unit its name ends with (units are in the names: `_S`, `_M`, …).
    pub fn unit(&self) -> &'static str {
        const SUFFIXES: [(&str, &str); 8] = [("_M_S", "m/s"), ("_MS", "ms"), ("_S", "s"), ("_M", "m"), ("_PX", "px"), ("_DEG", "°"), ("_HZ", "Hz"), ("_FPS", "Hz")];
        SUFFIXES.iter().find(|(s, _)| self.name.ends_with(s)).map_or("", |(_, u)| u)
    }
}

/// The reader of one component's settings from a source (the process
/// environment, a dataflow's `env:`, a test's map). Each read declares its
/// setting; [`Settings::describing`] reads nothing, every setting at its
/// default (a required one empty), to list what a component reads.
pub struct Settings<'a> {
    get: Box<dyn Fn(&str) -> Option<String> + 'a>,
    describing: bool,
    declared: RefCell<Vec<Declared>>,
}

impl<'a> Settings<'a> {
    pub fn new(get: impl Fn(&str) -> Option<String> + 'a) -> Self {
        Self { get: Box::new(get), describing: false, declared: RefCell::new(Vec::new()) }
    }

    /// A reader of nothing, for listing: see [`Settings::declared`].
    pub fn describing() -> Self {
        Self { get: Box::new(|_| None), describing: true, declared: RefCell::new(Vec::new()) }
    }

    /// The settings read so far, in the order read, each once.
    pub fn declared(&self) -> Vec<Declared> {
        self.declared.borrow().clone()
    }

    fn declare(&self, name: &'static str, kind: impl Into<String>, default: impl Into<String>, doc: &'static str) -> Option<String> {
        let mut d = self.declared.borrow_mut();
        if !d.iter().any(|s| s.name == name) {
            d.push(Declared { name, kind: kind.into(), default: default.into(), doc });
        }
        (self.get)(name)
    }

    /// A number (finite: `inf` and `NaN` parse but are refused).
    pub fn number<T: FromStr + Into<f64> + Copy + Display>(&self, name: &'static str, default: T, doc: &'static str) -> Result<T, SettingError> {
        match self.declare(name, "number", default.to_string(), doc) {
            None => Ok(default),
            Some(v) => match v.trim().parse::<T>() {
                Ok(x) if x.into().is_finite() => Ok(x),
                Ok(_) => Err(SettingError::new(name, v, "expected a finite number")),
                Err(_) => Err(SettingError::new(name, v, "expected a number")),
            },
        }
    }

    /// A whole number of the type asked for (its range checked by parsing).
    pub fn integer<T: FromStr + Display>(&self, name: &'static str, default: T, doc: &'static str) -> Result<T, SettingError> {
        match self.declare(name, "integer", default.to_string(), doc) {
            None => Ok(default),
            Some(v) => v.trim().parse().map_err(|_| SettingError::new(name, v, "expected a whole number in range")),
        }
    }

    /// A yes/no setting, by the one rule of [`flag`].
    pub fn flag(&self, name: &'static str, default: bool, doc: &'static str) -> Result<bool, SettingError> {
        let v = self.declare(name, "yes/no", if default { "yes" } else { "no" }, doc);
        flag(&|_: &str| v.clone(), name, default)
    }

    /// Text (a host, a path, an id), as given.
    pub fn text(&self, name: &'static str, default: &str, doc: &'static str) -> String {
        self.declare(name, "text", default, doc).unwrap_or_else(|| default.to_string())
    }

    /// Text that may be unset (`none`).
    pub fn optional(&self, name: &'static str, doc: &'static str) -> Option<String> {
        self.declare(name, "text", "none", doc).filter(|v| !v.trim().is_empty())
    }

    /// Text that must be set (while describing: empty).
    pub fn required(&self, name: &'static str, doc: &'static str) -> Result<String, SettingError> {
        match self.declare(name, "text", "required", doc).filter(|v| !v.trim().is_empty()) {
            Some(v) => Ok(v),
            None if self.describing => Ok(String::new()),
            None => Err(SettingError::new(name, "", "required, and not set")),
        }
    }

    /// One of `choices` (the first is not implied: `default` is).
    pub fn choice(&self, name: &'static str, default: &'static str, choices: &[&'static str], doc: &'static str) -> Result<&'static str, SettingError> {
        match self.declare(name, choices.join(" \\| "), default, doc) {
            None => Ok(default),
            Some(v) => choices.iter().copied().find(|c| c.eq_ignore_ascii_case(v.trim())).ok_or_else(|| SettingError::new(name, v, format!("expected one of {}", choices.join(", ")))),
        }
    }

    /// A setting with its own format, parsed by `parse` where set (`kind`
    /// names the format; `default` as shown, `none` where unset is allowed).
    pub fn custom<T>(&self, name: &'static str, kind: &'static str, default: &str, doc: &'static str, parse: impl FnOnce(&str) -> Result<T, SettingError>) -> Result<Option<T>, SettingError> {
        self.declare(name, kind, default, doc).map(|v| parse(&v)).transpose()
    }

    /// A setting read under an old name too (with a warning naming the
    /// new one, for the log); the old name is not listed.
    pub fn text_renamed(&self, name: &'static str, old: &'static str, default: &str, doc: &'static str) -> (String, Option<String>) {
        match (self.declare(name, "text", default, doc), (self.get)(old)) {
            (Some(v), _) => (v, None),
            (None, Some(v)) => (v, Some(format!("{old} is an old name: set {name} instead"))),
            (None, None) => (default.to_string(), None),
        }
    }
}

/// The first of `rules` (setting, its value, whether it holds, what it
/// must be) that is broken, as its setting's error: the rules between a
/// component's settings, checked after they are read.
pub fn check_rules<V: ToString, E: Into<String>>(rules: impl IntoIterator<Item = (&'static str, V, bool, E)>) -> Result<(), SettingError> {
    match rules.into_iter().find(|r| !r.2) {
        Some((key, v, _, expected)) => Err(SettingError::new(key, v, expected)),
        None => Ok(()),
    }
}

/// The settings `read` declares (read from nothing: each at its default),
/// in the order read: a component's list, for its `--help` and README.
pub fn declared_by<R>(read: impl FnOnce(&Settings) -> R) -> Vec<Declared> {
    let s = Settings::describing();
    let _ = read(&s);
    s.declared()
}

/// `settings` as a Markdown table (a package README's; a test checks
/// each README holds its package's).
pub fn markdown_table(settings: &[Declared]) -> String {
    let mut t = String::from("| setting | kind | default | unit | |\n|---|---|---|---|---|\n");
    for s in settings {
        let default = match s.default.as_str() {
            "required" | "none" => s.default.clone(),
            "" => "\"\"".into(),
            d => format!("`{d}`"),
        };
        t += &format!("| `{}` | {} | {default} | {} | {} |\n", s.name, s.kind, s.unit(), s.doc);
    }
    t
}

/// A setting that cannot be used: its name (or names, for a rule between
/// settings), the value given and what it must be. Shown to the person who
/// wrote the dataflow, so it names the setting as they wrote it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key}={value:?}: {expected}")]
pub struct SettingError {
    pub key: String,
    pub value: String,
    pub expected: String,
}

impl SettingError {
    pub fn new(key: impl Into<String>, value: impl ToString, expected: impl Into<String>) -> Self {
        Self { key: key.into(), value: value.to_string(), expected: expected.into() }
    }
}

/// `key` from `get`, parsed, or `default` when absent; a value that does not
/// parse is an error naming the key.
pub fn parse<T: FromStr>(get: &impl Fn(&str) -> Option<String>, key: &str, default: T) -> Result<T, SettingError> {
    match get(key) {
        None => Ok(default),
        Some(v) => v.trim().parse().map_err(|_| SettingError::new(key, &v, "not a valid value")),
    }
}

/// A number setting, which must also be finite (`inf` and `NaN` parse).
pub fn number<T: FromStr + Into<f64> + Copy>(get: &impl Fn(&str) -> Option<String>, key: &str, default: T) -> Result<T, SettingError> {
    let given = || get(key).unwrap_or_default();
    let v = parse(get, key, default).map_err(|_| SettingError::new(key, given(), "expected a number"))?;
    if v.into().is_finite() { Ok(v) } else { Err(SettingError::new(key, given(), "expected a finite number")) }
}

/// A yes/no setting: `1`, `true`, `yes`, `on` or `0`, `false`, `no`, `off`
/// (any case), or `default` when absent. Every boolean setting is read
/// by this one rule.
pub fn flag(get: &impl Fn(&str) -> Option<String>, key: &str, default: bool) -> Result<bool, SettingError> {
    let Some(v) = get(key) else { return Ok(default) };
    match v.trim().to_ascii_lowercase().as_str() {
        "1" | "true" | "yes" | "on" => Ok(true),
        "0" | "false" | "no" | "off" => Ok(false),
        _ => Err(SettingError::new(key, &v, "expected 1/0, true/false, yes/no or on/off")),
    }
}

/// The process environment as a settings source.
pub fn env(key: &str) -> Option<String> {
    std::env::var(key).ok()
}

/// Why a dataflow's text could not be edited.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DataflowEditError {
    #[error("no node {0:?}")]
    NoNode(String),
    #[error("node {0:?} has no `env:` block")]
    NoEnv(String),
}

/// A dataflow file's text with node `node`'s `env:` setting `key` set to
/// `value` (replaced where it is, else added first): one line changes, the
/// comments and the rest stay as written. An error where the node or its
/// `env:` block is not found.
pub fn with_node_env(dataflow: &str, node: &str, key: &str, value: &str) -> Result<String, DataflowEditError> {
    let indent = |l: &str| l.len() - l.trim_start().len();
    let lines: Vec<&str> = dataflow.lines().collect();
    let start = lines.iter().position(|l| l.trim_start().strip_prefix("- id:").is_some_and(|id| id.trim() == node)).ok_or_else(|| DataflowEditError::NoNode(node.into()))?;
    let item = indent(lines[start]);
    // The node's lines: up to the next item at its level or less.
    let end = (start + 1..lines.len()).find(|&i| !lines[i].trim().is_empty() && !lines[i].trim_start().starts_with('#') && indent(lines[i]) <= item).unwrap_or(lines.len());
    let env = (start + 1..end).find(|&i| lines[i].trim() == "env:").ok_or_else(|| DataflowEditError::NoEnv(node.into()))?;
    let block = (env + 1..end).take_while(|&i| lines[i].trim().is_empty() || lines[i].trim_start().starts_with('#') || indent(lines[i]) > indent(lines[env]));
    let entries: Vec<usize> = block.filter(|&i| !lines[i].trim().is_empty() && !lines[i].trim_start().starts_with('#')).collect();
    let child = entries.first().map_or(indent(lines[env]) + 2, |&i| indent(lines[i]));
    let line = format!("{}{key}: {}", " ".repeat(child), serde_json::Value::from(value));
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    match entries.iter().find(|&&i| indent(lines[i]) == child && lines[i].trim_start().strip_prefix(key).is_some_and(|r| r.starts_with(':'))) {
        Some(&i) => out[i] = line,
        None => out.insert(env + 1, line),
    }
    Ok(out.join("\n") + if dataflow.ends_with('\n') { "\n" } else { "" })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_parse_default_and_refuse_with_the_key() {
        let get = |k: &str| match k {
            "A" => Some(" 2.5 ".to_string()),
            "B" => Some("inf".to_string()),
            "C" => Some("yes".to_string()),
            _ => None,
        };
        assert_eq!(number(&get, "A", 1.0f64), Ok(2.5));
        assert_eq!(number(&get, "Z", 1.0f64), Ok(1.0));
        assert_eq!(number(&get, "B", 1.0f64).unwrap_err(), SettingError::new("B", "inf", "expected a finite number"));
        assert_eq!(number(&get, "C", 1.0f32).unwrap_err().to_string(), r#"C="yes": expected a number"#);
        assert_eq!(parse(&get, "C", 1u32).unwrap_err().key, "C");
        // One rule for every yes/no setting.
        let yes_no = |k: &str| Some(k.to_string());
        for (v, want) in [("1", true), ("TRUE", true), ("yes", true), ("On", true), ("0", false), ("false", false), ("no", false), ("OFF", false)] {
            assert_eq!(flag(&yes_no, v, !want), Ok(want), "{v}");
        }
        assert_eq!(flag(&get, "Z", true), Ok(true));
        assert_eq!(flag(&get, "A", true).unwrap_err().key, "A");
        assert_eq!(parse(&get, "Z", 5usize), Ok(5));
    }

    #[test]
    fn each_read_declares_its_setting_once_and_describing_lists_them_at_their_defaults() {
        let read = |s: &Settings| -> Result<(f64, u32, bool, String, Option<String>, &'static str, String), SettingError> {
            Ok((
                s.number("X_DWELL_S", 1.0, "a time")?,
                s.integer("X_COUNT", 3u32, "a count")?,
                s.flag("X_ON", false, "a switch")?,
                s.required("X_MODEL", "a file")?,
                s.optional("X_EXTRA", "maybe"),
                s.choice("X_RULE", "dwell", &["dwell", "look-again"], "a rule")?,
                s.text("X_HOST", "127.0.0.1", "a host"),
            ))
        };
        let given = |k: &str| match k {
            "X_DWELL_S" => Some("0.5".to_string()),
            "X_ON" => Some("yes".into()),
            "X_MODEL" => Some("m.onnx".into()),
            "X_RULE" => Some("Look-Again".into()),
            _ => None,
        };
        let s = Settings::new(given);
        assert_eq!(read(&s).unwrap(), (0.5, 3, true, "m.onnx".into(), None, "look-again", "127.0.0.1".into()));
        let _ = s.number("X_DWELL_S", 1.0, "a time");
        assert_eq!(s.declared().len(), 7, "read twice, declared once");
        // A required setting: an error where unset, empty while describing.
        assert_eq!(read(&Settings::new(|_| None)).unwrap_err().key, "X_MODEL");
        let d = Settings::describing();
        assert!(read(&d).is_ok());
        let listed = d.declared();
        let names: Vec<&str> = listed.iter().map(|s| s.name).collect();
        assert_eq!(names, ["X_DWELL_S", "X_COUNT", "X_ON", "X_MODEL", "X_EXTRA", "X_RULE", "X_HOST"]);
        assert_eq!((listed[0].kind.as_str(), listed[0].default.as_str(), listed[0].unit()), ("number", "1", "s"));
        assert_eq!((listed[2].default.as_str(), listed[3].default.as_str(), listed[4].default.as_str()), ("no", "required", "none"));
        let table = markdown_table(&listed);
        assert!(table.contains("| `X_DWELL_S` | number | `1` | s | a time |"), "{table}");
        assert!(table.contains("| `X_RULE` | dwell \\| look-again | `dwell` |  | a rule |"), "{table}");
        assert!(table.contains("| `X_MODEL` | text | required |"), "{table}");
        let bad = Settings::new(|k| (k == "X_RULE").then(|| "blink".to_string()));
        assert!(bad.choice("X_RULE", "dwell", &["dwell", "look-again"], "").unwrap_err().expected.contains("look-again"));
        let old = Settings::new(|k| (k == "OLD_NAME").then(|| "b".to_string()));
        let (v, warning) = old.text_renamed("NEW_NAME", "OLD_NAME", "a", "renamed");
        assert_eq!(v, "b");
        assert!(warning.unwrap().contains("set NEW_NAME"));
        assert_eq!(old.declared().iter().map(|s| s.name).collect::<Vec<_>>(), ["NEW_NAME"], "the old name is not listed");
    }

    #[test]
    fn a_nodes_setting_is_set_in_the_dataflow_text_and_nothing_else_changes() {
        let text = "nodes:\n  - id: a\n    env:\n      K: \"1\"\n  - id: localizer\n    # why\n    env:\n      EYERAC_CATALOG: config/tasks.yml\n    inputs:\n      x: a/y\n";
        let added = with_node_env(text, "localizer", "LOCALIZER_HAND_EYE", "0,0.032,0.058,0,0,-90").unwrap();
        let v: serde_yaml::Value = serde_yaml::from_str(&added).unwrap();
        assert_eq!(v["nodes"][1]["env"]["LOCALIZER_HAND_EYE"].as_str(), Some("0,0.032,0.058,0,0,-90"));
        assert_eq!(v["nodes"][1]["env"]["EYERAC_CATALOG"].as_str(), Some("config/tasks.yml"));
        assert_eq!(added.lines().count(), text.lines().count() + 1);
        assert!(added.contains("    # why\n"));
        // Set again: replaced in place, not added twice.
        let replaced = with_node_env(&added, "localizer", "LOCALIZER_HAND_EYE", "1,2,3,0,0,0").unwrap();
        assert_eq!(replaced.lines().count(), added.lines().count());
        let v: serde_yaml::Value = serde_yaml::from_str(&replaced).unwrap();
        assert_eq!(v["nodes"][1]["env"]["LOCALIZER_HAND_EYE"].as_str(), Some("1,2,3,0,0,0"));
        assert_eq!(v["nodes"][0]["env"]["K"].as_str(), Some("1"));
        assert_eq!(with_node_env(text, "arm", "K", "v").unwrap_err(), DataflowEditError::NoNode("arm".into()));
        assert!(with_node_env("nodes:\n  - id: b\n    path: x\n", "b", "K", "v").unwrap_err().to_string().contains("no `env:`"));
    }
}
