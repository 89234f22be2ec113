//! Reading numbered and boolean settings (a dataflow's `env:`) with their
//! defaults; one error style for every node and operator.

use std::str::FromStr;

/// `key` from `get`, parsed, or `default` when absent; a value that does not
/// parse is an error naming the key.
pub fn parse<T: FromStr>(get: &impl Fn(&str) -> Option<String>, key: &str, default: T) -> Result<T, String> {
    match get(key) {
        None => Ok(default),
        Some(v) => v.trim().parse().map_err(|_| format!("{key}={v:?}: not a valid value")),
    }
}

/// A number setting, which must also be finite (`inf` and `NaN` parse).
pub fn number<T: FromStr + Into<f64> + Copy>(get: &impl Fn(&str) -> Option<String>, key: &str, default: T) -> Result<T, String> {
    let v = parse(get, key, default).map_err(|_| format!("{key}={:?}: expected a number", get(key).unwrap_or_default()))?;
    if v.into().is_finite() { Ok(v) } else { Err(format!("{key}={:?}: expected a finite number", get(key).unwrap_or_default())) }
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
        assert!(number(&get, "B", 1.0f64).unwrap_err().contains("B="));
        assert!(number(&get, "C", 1.0f32).unwrap_err().contains("C="));
        assert!(parse(&get, "C", true).unwrap_err().contains("C="));
        assert_eq!(parse(&get, "Z", 5usize), Ok(5));
    }
}
