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

/// The process environment as a settings source.
pub fn env(key: &str) -> Option<String> {
    std::env::var(key).ok()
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
        assert_eq!(parse(&get, "C", true).unwrap_err().key, "C");
        assert_eq!(parse(&get, "Z", 5usize), Ok(5));
    }
}
