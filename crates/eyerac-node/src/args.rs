//! A node's command line, made from the settings its library declares:
//! each setting is a flag named after it (`--max-reach-m` for
//! `OPENARM_MAX_REACH_M`: its component's prefix dropped) and read from the
//! environment (a dataflow's `env:`) where the flag is not given; `--help`
//! lists them all with their kinds, defaults and docs. One declaration,
//! read by one parser, for the flag, the variable and the README's table.

use std::collections::BTreeMap;

use eyerac::settings::Declared;

/// The flag of `setting`: its name without the first word, in kebab case.
pub fn flag_of(setting: &str) -> String {
    let rest = setting.split_once('_').map_or(setting, |(_, r)| r);
    rest.to_ascii_lowercase().replace('_', "-")
}

/// The clap command for `declared` (no defaults given to clap: the library
/// applies its own, so that a flag left out and a variable left out mean
/// the same).
pub fn command(name: &'static str, about: &'static str, declared: &[Declared]) -> clap::Command {
    let mut cmd = clap::Command::new(name).about(about).version(env!("CARGO_PKG_VERSION"));
    for s in declared {
        let unit = if s.unit().is_empty() { String::new() } else { format!(", {}", s.unit()) };
        let help = format!("{} [{}{unit}; default: {}]", s.doc.replace('`', ""), s.kind.replace("\\|", "|"), s.default);
        let mut arg = clap::Arg::new(s.name).long(flag_of(s.name)).env(s.name).help(help).num_args(1);
        if s.kind == "yes/no" {
            // `--live` alone is `--live yes`.
            arg = arg.num_args(0..=1).default_missing_value("yes").value_name("yes/no");
        } else {
            arg = arg.value_name(s.kind.replace("\\|", "|"));
        }
        cmd = cmd.arg(arg);
    }
    cmd
}

/// The settings given to this node (flags, else its environment), parsed
/// from `args` (the process's: `std::env::args_os()`); `--help` and
/// `--version` print and exit, an unknown flag is an error that exits.
pub fn given<I, T>(name: &'static str, about: &'static str, declared: &[Declared], args: I) -> BTreeMap<String, String>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let matches = command(name, about, declared).get_matches_from(args);
    declared.iter().filter_map(|s| matches.get_one::<String>(s.name).map(|v| (s.name.to_string(), v.clone()))).collect()
}

/// [`given`] this process's arguments, as a settings source.
pub fn from_process(name: &'static str, about: &'static str, declared: &[Declared]) -> impl Fn(&str) -> Option<String> + use<> {
    let given = given(name, about, declared, std::env::args_os());
    move |k: &str| given.get(k).cloned()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn declared() -> Vec<Declared> {
        let s = eyerac::settings::Settings::describing();
        let _ = s.number("OPENARM_MAX_REACH_M", 0.42, "reach");
        let _ = s.flag("REALSENSE_LIVE", false, "capture from a device");
        let _ = s.optional("REALSENSE_REPLAY", "a session folder");
        s.declared()
    }

    #[test]
    fn a_setting_is_a_flag_named_after_it_or_its_variable() {
        assert_eq!(flag_of("OPENARM_MAX_REACH_M"), "max-reach-m");
        assert_eq!(flag_of("ARM_HEARTBEAT_TIMEOUT_S"), "heartbeat-timeout-s");
        let got = given("t", "t", &declared(), ["t", "--max-reach-m", "0.3", "--live", "--replay=/x"]);
        assert_eq!(got.get("OPENARM_MAX_REACH_M").map(String::as_str), Some("0.3"));
        assert_eq!(got.get("REALSENSE_LIVE").map(String::as_str), Some("yes"));
        assert_eq!(got.get("REALSENSE_REPLAY").map(String::as_str), Some("/x"));
        let none = given("t", "t", &declared(), ["t"]);
        assert!(!none.contains_key("OPENARM_MAX_REACH_M"), "no flag, no variable: the library's default applies");
        assert!(command("t", "t", &declared()).try_get_matches_from(["t", "--reach", "1"]).is_err(), "an unknown flag is refused");
        let help = command("t", "t", &declared()).render_long_help().to_string();
        assert!(help.contains("--max-reach-m") && help.contains("OPENARM_MAX_REACH_M") && help.contains("default: 0.42"), "{help}");
    }
}
