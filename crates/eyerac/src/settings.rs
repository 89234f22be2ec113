//! Reading numbered and boolean settings (a dataflow's `env:`) with their
//! defaults; one error style for every node and operator.

use std::str::FromStr;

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

/// A dataflow file's text with node `node`'s `env:` setting `key` set to
/// `value` (replaced where it is, else added first): one line changes, the
/// comments and the rest stay as written. An error where the node or its
/// `env:` block is not found.
pub fn with_node_env(dataflow: &str, node: &str, key: &str, value: &str) -> Result<String, String> {
    let indent = |l: &str| l.len() - l.trim_start().len();
    let lines: Vec<&str> = dataflow.lines().collect();
    let start = lines.iter().position(|l| l.trim_start().strip_prefix("- id:").is_some_and(|id| id.trim() == node)).ok_or_else(|| format!("no node {node:?}"))?;
    let item = indent(lines[start]);
    // The node's lines: up to the next item at its level or less.
    let end = (start + 1..lines.len()).find(|&i| !lines[i].trim().is_empty() && !lines[i].trim_start().starts_with('#') && indent(lines[i]) <= item).unwrap_or(lines.len());
    let env = (start + 1..end).find(|&i| lines[i].trim() == "env:").ok_or_else(|| format!("node {node:?} has no `env:` block"))?;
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
        assert!(with_node_env(text, "arm", "K", "v").unwrap_err().contains("no node"));
        assert!(with_node_env("nodes:\n  - id: b\n    path: x\n", "b", "K", "v").unwrap_err().contains("no `env:`"));
    }
}
