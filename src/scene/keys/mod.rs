//! Every scene key, defined once: its meaning, its allowed values and the
//! check of a value. `repro scene` prints the definition and the scenes'
//! `validate` calls its [`Key::check`], so a range cannot be printed one way
//! and enforced another. The tables are one a scene type ([`TABLES`]); a
//! unit test checks that every key of every committed scene has an entry.

use super::FieldError;
use serde_yaml_ng::Value;
use std::fmt;

mod tables;
pub use tables::*;

/// The numbers a key allows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Range {
    /// Not a number, or a constraint a range cannot state (the key's
    /// `allowed` says it in words).
    Words,
    /// Finite reals from `lo` to `hi` (`hi` infinite: no upper end), each end
    /// included when closed.
    Real {
        /// Lower end.
        lo: f64,
        /// Whether `lo` itself is allowed.
        lo_closed: bool,
        /// Upper end, `f64::INFINITY` for none.
        hi: f64,
        /// Whether `hi` itself is allowed.
        hi_closed: bool,
    },
    /// Whole numbers from `min` to `max` (`None`: no upper end), even ones
    /// only when `even`.
    Whole {
        /// Smallest allowed.
        min: u64,
        /// Largest allowed.
        max: Option<u64>,
        /// Whether only even numbers are allowed.
        even: bool,
    },
}

/// `[lo, hi]`.
pub const fn closed(lo: f64, hi: f64) -> Range {
    Range::Real {
        lo,
        lo_closed: true,
        hi,
        hi_closed: true,
    }
}

/// `(lo, hi)`.
pub const fn open(lo: f64, hi: f64) -> Range {
    Range::Real {
        lo,
        lo_closed: false,
        hi,
        hi_closed: false,
    }
}

/// `(lo, hi]`.
pub const fn open_closed(lo: f64, hi: f64) -> Range {
    Range::Real {
        lo,
        lo_closed: false,
        hi,
        hi_closed: true,
    }
}

/// `[lo, inf)`.
pub const fn at_least(lo: f64) -> Range {
    Range::Real {
        lo,
        lo_closed: true,
        hi: f64::INFINITY,
        hi_closed: false,
    }
}

/// `(0, inf)`.
pub const POSITIVE: Range = open(0.0, f64::INFINITY);

/// Whole numbers of at least `min`.
pub const fn whole(min: u64) -> Range {
    Range::Whole {
        min,
        max: None,
        even: false,
    }
}

/// Whole numbers in `[min, max]`.
pub const fn whole_in(min: u64, max: u64) -> Range {
    Range::Whole {
        min,
        max: Some(max),
        even: false,
    }
}

/// Even whole numbers of at least `min`.
pub const fn even(min: u64) -> Range {
    Range::Whole {
        min,
        max: None,
        even: true,
    }
}

/// A number as the scene types hold it: a real, or a whole number.
pub trait Number: Copy + fmt::Display {
    /// As a real.
    fn real(self) -> f64;
    /// As a whole number, if it is one.
    fn whole(self) -> Option<u64>;
}

impl Number for f64 {
    fn real(self) -> f64 {
        self
    }
    fn whole(self) -> Option<u64> {
        (self.is_finite() && self >= 0.0 && self.fract() == 0.0 && self <= u64::MAX as f64)
            .then_some(self as u64)
    }
}

impl Number for u64 {
    fn real(self) -> f64 {
        self as f64
    }
    fn whole(self) -> Option<u64> {
        Some(self)
    }
}

impl Number for usize {
    fn real(self) -> f64 {
        self as f64
    }
    fn whole(self) -> Option<u64> {
        Some(self as u64)
    }
}

/// An end of a range as written: `1e5` rather than `100000`.
fn number(v: f64) -> String {
    if v.is_infinite() {
        "inf".into()
    } else if v.abs() >= 1e4 {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

impl Range {
    /// Whether `value` is allowed (always, for [`Range::Words`]).
    pub fn contains(self, value: impl Number) -> bool {
        match self {
            Self::Words => true,
            Self::Real {
                lo,
                lo_closed,
                hi,
                hi_closed,
            } => {
                let x = value.real();
                x.is_finite()
                    && (if lo_closed { x >= lo } else { x > lo })
                    && (if hi_closed { x <= hi } else { x < hi })
            }
            Self::Whole { min, max, even } => value.whole().is_some_and(|n| {
                n >= min && max.is_none_or(|m| n <= m) && (!even || n.is_multiple_of(2))
            }),
        }
    }

    /// The range as `repro scene` prints it: `(0, 1]`, `[2, inf)`, `even, [4, inf)`.
    pub fn text(self) -> String {
        match self {
            Self::Words => String::new(),
            Self::Real {
                lo,
                lo_closed,
                hi,
                hi_closed,
            } => format!(
                "{}{}, {}{}",
                if lo_closed { '[' } else { '(' },
                number(lo),
                number(hi),
                if hi_closed && hi.is_finite() {
                    ']'
                } else {
                    ')'
                }
            ),
            Self::Whole { min, max, even } => format!(
                "{}[{min}, {}",
                if even { "even, " } else { "" },
                max.map_or("inf)".into(), |m| format!("{}]", number(m as f64)))
            ),
        }
    }

    /// The range in the words of an error: a range of reals as printed,
    /// one of whole numbers says so (`whole numbers >= 2`).
    pub(crate) fn words(self) -> String {
        match self {
            Self::Whole {
                min,
                max: None,
                even,
            } => format!("{}whole numbers >= {min}", if even { "even " } else { "" }),
            Self::Whole { .. } => format!("whole numbers in {}", self.text()),
            other => other.text(),
        }
    }
}

/// One scene key: its pattern, meaning and allowed values.
#[derive(Clone, Copy, Debug)]
pub struct Key {
    /// A dotted key in which `*` matches one segment (or, after a stem, the
    /// rest of one) and a leading `**.` any number of leading segments.
    pub pattern: &'static str,
    /// What the key means.
    pub meaning: &'static str,
    /// The numbers allowed, checked by [`Key::check`].
    pub range: Range,
    /// The allowed values in words, `{}` standing for the range's text.
    pub allowed: &'static str,
    /// Why the range ends where it does, for errors (may be empty).
    pub reason: &'static str,
}

/// A key with `range` and nothing more to say.
pub const fn key(pattern: &'static str, meaning: &'static str, range: Range) -> Key {
    Key {
        pattern,
        meaning,
        range,
        allowed: "{}",
        reason: "",
    }
}

/// A key whose allowed values are in words (`{}`: the range's text).
pub const fn key_with(
    pattern: &'static str,
    meaning: &'static str,
    range: Range,
    allowed: &'static str,
) -> Key {
    Key {
        pattern,
        meaning,
        range,
        allowed,
        reason: "",
    }
}

impl Key {
    /// The same key with `reason` given in errors.
    pub const fn because(self, reason: &'static str) -> Self {
        Self { reason, ..self }
    }

    /// The allowed values as `repro scene` prints them.
    pub fn allowed(&self) -> String {
        self.allowed.replace("{}", &self.range.text())
    }

    /// The field the key names in an error when it is checked where its
    /// pattern says (`**.bins` at `bins`).
    pub fn field(&self) -> &'static str {
        let f = self.pattern.trim_start_matches("**.");
        debug_assert!(!f.contains('*'), "{} has no single field", self.pattern);
        f
    }

    /// Checks `value` of the field the pattern names.
    pub fn check(&self, value: impl Number) -> Result<(), FieldError> {
        self.check_at(self.field(), value)
    }

    /// Checks `value` found at `field` (an element `[k]`, or the key under
    /// another block).
    pub fn check_at(&self, field: &str, value: impl Number) -> Result<(), FieldError> {
        if self.range.contains(value) {
            return Ok(());
        }
        let words = self.range.words();
        let allowed = if self.reason.is_empty() {
            words
        } else {
            format!("{words} ({})", self.reason)
        };
        Err(FieldError::new(field, value, allowed))
    }

    /// Checks a constraint the range cannot state (a list, a relation
    /// between fields): unless `ok`, an error giving the key's allowed values.
    pub fn require(
        &self,
        field: &str,
        value: impl fmt::Display,
        ok: bool,
    ) -> Result<(), FieldError> {
        super::check(field, value, ok, &self.allowed())
    }
}

fn matches(pattern: &str, key: &str) -> bool {
    let k: Vec<&str> = key.split('.').collect();
    let (any_prefix, p) = match pattern.strip_prefix("**.") {
        Some(rest) => (true, rest.split('.').collect::<Vec<_>>()),
        None => (false, pattern.split('.').collect()),
    };
    if k.len() < p.len() || (!any_prefix && k.len() != p.len()) {
        return false;
    }
    let tail = &k[k.len() - p.len()..];
    p.iter().zip(tail).all(|(p, k)| match p.strip_suffix('*') {
        Some(stem) => k.starts_with(stem),
        None => p == k,
    })
}

/// The definition of `key`, if documented: the first match in the order
/// of [`TABLES`].
pub fn find(key: &str) -> Option<&'static Key> {
    TABLES
        .iter()
        .flat_map(|t| t.iter())
        .copied()
        .find(|k| matches(k.pattern, key))
}

/// The meaning and allowed values of `key`, if documented.
pub fn lookup(key: &str) -> Option<(&'static str, String)> {
    find(key).map(|k| (k.meaning, k.allowed()))
}

/// Every leaf of the scene tree `text` (lists are leaves): its dotted key
/// and value, in file order.
pub fn leaves(text: &str) -> Result<Vec<(String, String)>, serde_yaml_ng::Error> {
    fn walk(v: &Value, key: String, out: &mut Vec<(String, String)>) {
        match v {
            Value::Mapping(m) => {
                for (k, x) in m {
                    let name = k.as_str().map_or_else(|| format!("{k:?}"), str::to_string);
                    let full = if key.is_empty() {
                        name
                    } else {
                        format!("{key}.{name}")
                    };
                    walk(x, full, out);
                }
            }
            other => out.push((key, flow(other))),
        }
    }
    /// A value on one line, lists in brackets.
    fn flow(v: &Value) -> String {
        match v {
            Value::Sequence(items) => {
                format!(
                    "[{}]",
                    items.iter().map(flow).collect::<Vec<_>>().join(", ")
                )
            }
            other => serde_yaml_ng::to_string(other)
                .map(|s| s.trim_end().replace('\n', " "))
                .unwrap_or_default(),
        }
    }
    let tree: Value = serde_yaml_ng::from_str(text)?;
    let mut out = Vec::new();
    walk(&tree, String::new(), &mut out);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_of_every_committed_scene_is_documented() {
        let dir = crate::scene::project_root().join("paper").join("scenes");
        let mut missing = Vec::new();
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let text = std::fs::read_to_string(&path).unwrap();
            for (key, _) in leaves(&text).unwrap() {
                if lookup(&key).is_none() {
                    missing.push(format!("{}: {key}", path.display()));
                }
            }
        }
        assert!(
            missing.is_empty(),
            "undocumented keys:\n{}",
            missing.join("\n")
        );
    }

    #[test]
    fn every_range_is_printed_once_and_every_pattern_defined_once() {
        // A key two scene types share is listed in both tables, as one definition.
        let mut seen = std::collections::HashMap::new();
        for k in TABLES.iter().flat_map(|t| t.iter()) {
            let slots = k.allowed.matches("{}").count();
            let expected = usize::from(k.range != Range::Words);
            assert_eq!(slots, expected, "{}: `{}`", k.pattern, k.allowed);
            let def = format!("{k:?}");
            let first = seen.entry(k.pattern).or_insert_with(|| def.clone());
            assert_eq!(*first, def, "{} defined twice", k.pattern);
        }
    }

    #[test]
    fn ranges_print_and_check_the_same_ends() {
        let cases: &[(Range, &str, &[f64], &[f64])] = &[
            (
                open_closed(0.0, 1.0),
                "(0, 1]",
                &[1e-9, 1.0],
                &[0.0, 1.0001],
            ),
            (
                closed(2.0, 1e5),
                "[2, 1e5]",
                &[2.0, 1e5],
                &[1.99, 100_001.0],
            ),
            (
                POSITIVE,
                "(0, inf)",
                &[1e300],
                &[0.0, f64::INFINITY, f64::NAN],
            ),
            (closed(0.01, 10.0), "[0.01, 10]", &[0.01, 10.0], &[0.0099]),
            (
                whole_in(2, 5_000_000),
                "[2, 5e6]",
                &[2.0, 5e6],
                &[1.0, 5e6 + 1.0],
            ),
            (even(4), "even, [4, inf)", &[4.0, 6.0], &[2.0, 5.0, 4.5]),
        ];
        for &(range, text, inside, outside) in cases {
            assert_eq!(range.text(), text);
            for &v in inside {
                assert!(range.contains(v), "{v} in {text}");
            }
            for &v in outside {
                assert!(!range.contains(v), "{v} not in {text}");
            }
        }
        assert!(!whole_in(2, 5_000_000).contains(u64::MAX));
        let e = system::N_PER_SPECIES.check(1u64).unwrap_err();
        assert_eq!(e.field, "system.n_per_species");
        assert_eq!(
            e.allowed,
            "whole numbers in [2, 5e6] (the engine's 32-bit indices and memory)"
        );
        assert_eq!(
            system::N_PER_SPECIES.allowed(),
            "[2, 5e6], area fraction below 0.7"
        );
    }

    #[test]
    fn patterns_match_by_segment() {
        assert!(matches("quality.*.replicas", "quality.paper.replicas"));
        assert!(matches(
            "quality.*.sample_*",
            "quality.quick.sample_collisions"
        ));
        assert!(matches("**.box.discs", "haff.box.discs"));
        assert!(!matches("physics.eta", "haff.eta"));
        assert!(matches("**.eta", "haff.eta"));
        assert!(!matches("system.lx", "equilibrium.system.lx"));
    }
}
