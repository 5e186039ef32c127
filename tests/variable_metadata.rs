//! The variable table's metadata, as an FMI tester reads it: every Real parameter, input and
//! output declares a unit ("1" for a ratio; the modal states, whose unit depends on the
//! modes' normalisation, are left without), and every variable name a description cites is a
//! variable of the table (a renamed or misspelt one would send the user to a name that does
//! not exist).

use rotorblade::model::variables::{Access, BaseType, variables};
use std::collections::HashSet;

/// The prefixes of the table's structured names, as descriptions cite them.
const PREFIXES: [&str; 20] = [
    "blade.", "rotor.", "aero.", "section.", "shell.", "core.", "solver.", "init.", "damping.",
    "hinge.", "trim.", "hub.", "root.", "tip.", "inflow.", "modes.", "freq.", "lin.", "probe.",
    "frame.",
];

#[test]
fn every_real_variable_declares_a_unit() {
    let missing: Vec<&str> = variables()
        .iter()
        .filter(|v| {
            v.base_type() == BaseType::Real
                && v.unit.is_empty()
                && !matches!(v.access, Access::Local(..))
        })
        .map(|v| v.name.as_str())
        .collect();
    assert!(
        missing.is_empty(),
        "{} Real variables without a unit, first {:?}",
        missing.len(),
        &missing[..missing.len().min(5)]
    );
}

/// The names cited in `text`: maximal runs of name characters that start with one of
/// [`PREFIXES`] (after a character that cannot be part of a name), with a trailing full stop
/// (the end of a sentence) taken off.
fn cited_names(text: &str) -> Vec<String> {
    let is_name = |c: char| c.is_ascii_alphanumeric() || "._[]*".contains(c);
    let bytes: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = (i == 0 || !is_name(bytes[i - 1]))
            && PREFIXES.iter().any(|p| {
                let p: Vec<char> = p.chars().collect();
                bytes[i..].starts_with(&p)
            });
        if starts {
            let mut j = i;
            while j < bytes.len() && is_name(bytes[j]) {
                j += 1;
            }
            let name: String = bytes[i..j].iter().collect();
            out.push(name.trim_end_matches('.').to_string());
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// `name` is a variable, or stands for some: `blade[k].tip.w` (any index letter or `*` for
/// an array index), `modes.q[i]`, `blade.tip_inertia_*`, or a group prefix such as `hub.` ...
fn resolves(name: &str, names: &HashSet<String>) -> bool {
    if names.contains(name) {
        return true;
    }
    // A pattern: an index of letters, or a trailing `*`, stands for any.
    let pattern: String = {
        let mut p = String::new();
        let mut chars = name.chars().peekable();
        while let Some(c) = chars.next() {
            if c == '[' {
                let mut inner = String::new();
                for d in chars.by_ref() {
                    if d == ']' {
                        break;
                    }
                    inner.push(d);
                }
                if inner.chars().all(|d| d.is_ascii_digit()) {
                    p.push_str(&format!("[{inner}]"));
                } else {
                    p.push_str("[#]");
                }
            } else {
                p.push(c);
            }
        }
        p
    };
    let matches = |v: &str| {
        let (mut a, mut b) = (pattern.as_str(), v);
        loop {
            if let Some(rest) = a.strip_prefix("[#]") {
                let Some(close) = b.strip_prefix('[').and_then(|s| s.find(']')) else {
                    return false;
                };
                b = &b[close + 2..];
                a = rest;
            } else if let Some(rest) = a.strip_prefix('*') {
                return rest.is_empty() || b.contains(rest);
            } else if a.is_empty() {
                // A group prefix (`hub.`) or a name cited without its index (`modes.q`).
                return b.is_empty() || b.starts_with('.') || b.starts_with('[');
            } else {
                let (ca, cb) = (a.chars().next().unwrap(), b.chars().next());
                if Some(ca) != cb {
                    return false;
                }
                a = &a[ca.len_utf8()..];
                b = &b[ca.len_utf8()..];
            }
        }
    };
    names.iter().any(|v| matches(v))
}

#[test]
fn every_name_a_description_cites_is_a_variable() {
    let names: HashSet<String> = variables().iter().map(|v| v.name.clone()).collect();
    let mut unknown = Vec::new();
    for v in variables() {
        for cited in cited_names(&v.description) {
            if !resolves(&cited, &names) {
                unknown.push(format!("{}: {cited}", v.name));
            }
        }
    }
    unknown.sort();
    unknown.dedup();
    assert!(
        unknown.is_empty(),
        "descriptions cite names that are no variables:\n{}",
        unknown.join("\n")
    );
}

#[test]
fn the_name_scanner_finds_and_resolves_what_it_should() {
    let names: HashSet<String> = ["blade.length", "blade[2].tip.w", "modes.q[1]"]
        .into_iter()
        .map(String::from)
        .collect();
    assert_eq!(
        cited_names("R = rotor.root_offset + blade.length."),
        ["rotor.root_offset", "blade.length"]
    );
    assert!(resolves("blade.length", &names));
    assert!(resolves("blade[k].tip.w", &names));
    assert!(resolves("modes.q", &names));
    assert!(!resolves("rotor.root_offset", &names));
    assert!(!resolves("blade.lengths", &names));
}
