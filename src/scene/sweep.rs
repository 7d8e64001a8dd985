//! Sweeps: a scene may vary one parameter of [`Physics`] over a list or a
//! range of values, one point (and one summary row a statistic) a value.
//!
//! ```yaml
//! sweep:
//!   parameter: energy_ratio   # energy_ratio (E_b/E_a) | eta | mass_b
//!   values: [1, 2, 5, 10]     # an explicit, strictly increasing list, or
//!   # from: 1                 # a range: both ends included,
//!   # to: 100
//!   # points: 8
//!   # spacing: log            # log | linear
//! ```
//!
//! Every other field of `physics` is held fixed. Each point has exactly one
//! heating case: an `energy_ratio` sweep sets it, so `physics.energy_ratios`
//! is left out; an `eta` or `mass_b` sweep takes the single case listed there.

use super::keys::{self, Key};
use super::{FieldError, Physics, check};
use serde::Deserialize;

/// A physical parameter a sweep may vary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parameter {
    /// The heating case E_b/E_a.
    EnergyRatio,
    /// The restitution coefficient.
    Eta,
    /// The mass of the heavy species b.
    MassB,
}

impl Parameter {
    /// The name used in scenes and statistic names.
    pub fn name(self) -> &'static str {
        match self {
            Self::EnergyRatio => "energy_ratio",
            Self::Eta => "eta",
            Self::MassB => "mass_b",
        }
    }

    /// An axis label.
    pub(crate) fn label(self) -> &'static str {
        match self {
            Self::EnergyRatio => "E_b / E_a",
            Self::Eta => "η (restitution)",
            Self::MassB => "m_b",
        }
    }

    /// Checks that `value` (found at `field`) is an allowed value of the
    /// parameter: E_b/E_a and m_b in (0, inf), eta in (0, 1].
    pub fn check(self, field: &str, value: f64) -> Result<(), FieldError> {
        self.key().check_at(field, value)
    }

    /// The key of the parameter in `physics`, which defines its range.
    fn key(self) -> &'static Key {
        match self {
            Self::EnergyRatio => &keys::physics::ENERGY_RATIOS,
            Self::Eta => &keys::physics::ETA,
            Self::MassB => &keys::physics::MASS_B,
        }
    }

    fn set(self, physics: &mut Physics, value: f64) {
        match self {
            Self::EnergyRatio => physics.energy_ratios = vec![value],
            Self::Eta => physics.eta = value,
            Self::MassB => physics.mass_b = value,
        }
    }
}

/// How the points of a range are spaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Spacing {
    /// Equal steps.
    Linear,
    /// Equal ratios.
    Log,
}

/// A sweep as written in a scene: `values`, or `from`, `to`, `points` and
/// `spacing` (checked by [`Sweep::validate`]).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sweep {
    /// The parameter varied.
    pub parameter: Parameter,
    /// An explicit list of values.
    pub values: Option<Vec<f64>>,
    /// First value of a range.
    pub from: Option<f64>,
    /// Last value of a range.
    pub to: Option<f64>,
    /// Number of points of a range, both ends included.
    pub points: Option<u64>,
    /// Spacing of a range.
    pub spacing: Option<Spacing>,
}

/// One point of a sweep: the swept value and the physics there (with a
/// single heating case).
#[derive(Clone, Debug)]
pub struct SweepPoint {
    /// The swept parameter's value.
    pub value: f64,
    /// The scene's physics with the parameter set to `value`.
    pub physics: Physics,
}

impl SweepPoint {
    /// The point's heating case E_b/E_a.
    pub fn ratio(&self) -> f64 {
        self.physics.energy_ratios[0]
    }
}

fn missing(field: String, allowed: &str) -> FieldError {
    FieldError::new(field, "missing", format!("{allowed} (or give `values`)"))
}

impl Sweep {
    /// Checks the sweep (found at `at`) and the scene's `physics` it varies:
    /// one form, values allowed for the parameter and strictly increasing,
    /// a range with `from < to` and at least two points, and one heating
    /// case a point.
    pub fn validate(&self, at: &str, physics: &Physics) -> Result<(), FieldError> {
        let range_given = self.from.is_some()
            || self.to.is_some()
            || self.points.is_some()
            || self.spacing.is_some();
        match &self.values {
            Some(_) if range_given => {
                return Err(FieldError::new(
                    at,
                    "both `values` and a range",
                    "either `values: [...]` or `from`, `to`, `points` and `spacing`",
                ));
            }
            Some(values) => {
                check(
                    &format!("{at}.values"),
                    "[]",
                    !values.is_empty(),
                    "a non-empty list",
                )?;
                for (k, &v) in values.iter().enumerate() {
                    let field = format!("{at}.values[{k}]");
                    self.parameter.check(&field, v)?;
                    if k > 0 {
                        check(
                            &field,
                            v,
                            v > values[k - 1],
                            &format!(
                                "values greater than {at}.values[{}] = {} (a strictly increasing list)",
                                k - 1,
                                values[k - 1]
                            ),
                        )?;
                    }
                }
            }
            None => {
                let from = self
                    .from
                    .ok_or_else(|| missing(format!("{at}.from"), "a number"))?;
                let to = self
                    .to
                    .ok_or_else(|| missing(format!("{at}.to"), "a number"))?;
                let points = self.points.ok_or_else(|| {
                    missing(format!("{at}.points"), &keys::sweep::POINTS.range.words())
                })?;
                self.spacing
                    .ok_or_else(|| missing(format!("{at}.spacing"), "log or linear"))?;
                self.parameter.check(&format!("{at}.from"), from)?;
                self.parameter.check(&format!("{at}.to"), to)?;
                check(
                    &format!("{at}.to"),
                    to,
                    to > from,
                    &format!("values greater than {at}.from = {from}"),
                )?;
                keys::sweep::POINTS.check_at(&format!("{at}.points"), points)?;
            }
        }
        match self.parameter {
            Parameter::EnergyRatio => check(
                "physics.energy_ratios",
                format!("{:?}", physics.energy_ratios),
                physics.energy_ratios.is_empty(),
                "left out: the sweep over energy_ratio sets E_b/E_a",
            )?,
            Parameter::Eta | Parameter::MassB => check(
                "physics.energy_ratios",
                format!("{:?}", physics.energy_ratios),
                physics.energy_ratios.len() == 1,
                "a single heating case (one summary row a sweep point)",
            )?,
        }
        for p in self.points(physics) {
            p.physics.validate("physics")?;
        }
        Ok(())
    }

    /// The swept values, in increasing order; a range includes both ends
    /// exactly. Call after [`Sweep::validate`].
    pub fn values(&self) -> Vec<f64> {
        match (&self.values, self.from, self.to, self.points, self.spacing) {
            (Some(v), ..) => v.clone(),
            (None, Some(from), Some(to), Some(n), Some(spacing)) => (0..n)
                .map(|k| {
                    let t = k as f64 / (n - 1) as f64;
                    match spacing {
                        _ if k + 1 == n => to,
                        Spacing::Log => from * (to / from).powf(t),
                        Spacing::Linear => from + (to - from) * t,
                    }
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// The points of the sweep over `physics`.
    pub fn points(&self, physics: &Physics) -> Vec<SweepPoint> {
        self.values()
            .into_iter()
            .map(|value| {
                let mut p = physics.clone();
                self.parameter.set(&mut p, value);
                SweepPoint { value, physics: p }
            })
            .collect()
    }

    /// The tag of the point at `value` in statistic names, e.g. `energy_ratio_5`.
    pub fn tag(&self, value: f64) -> String {
        format!("{}_{value}", self.parameter.name())
    }

    /// Whether the values are best drawn on a log axis: a log-spaced range,
    /// or a list of positive values spanning a decade or more.
    pub(crate) fn log_axis(&self) -> bool {
        let v = self.values();
        match (self.spacing, v.first(), v.last()) {
            (Some(s), ..) => s == Spacing::Log,
            (None, Some(&lo), Some(&hi)) => lo > 0.0 && hi >= 10.0 * lo,
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn physics(ratios: Vec<f64>) -> Physics {
        Physics {
            eta: 0.93,
            mass_a: 1.0,
            mass_b: 5.0,
            energy_a: 1.0,
            energy_ratios: ratios,
        }
    }

    fn parse(yaml: &str) -> Sweep {
        serde_yaml_ng::from_str(yaml).unwrap()
    }

    fn field_of(yaml: &str, ratios: Vec<f64>) -> String {
        parse(yaml)
            .validate("sweep", &physics(ratios))
            .unwrap_err()
            .field
    }

    #[test]
    fn log_range_includes_both_ends_and_equal_ratios() {
        let s = parse("{parameter: energy_ratio, from: 1, to: 100, points: 5, spacing: log}");
        s.validate("sweep", &physics(vec![])).unwrap();
        let v = s.values();
        assert_eq!((v[0], v[4]), (1.0, 100.0));
        for w in v.windows(2) {
            assert!((w[1] / w[0] - 10f64.sqrt()).abs() < 1e-12);
        }
        assert!(s.log_axis());
        let p = s.points(&physics(vec![]));
        assert_eq!(p[2].ratio(), v[2]);
        assert_eq!(s.tag(5.0), "energy_ratio_5");
    }

    #[test]
    fn linear_range_and_list_set_the_parameter() {
        let s = parse("{parameter: eta, from: 0.5, to: 1, points: 3, spacing: linear}");
        s.validate("sweep", &physics(vec![5.0])).unwrap();
        assert_eq!(s.values(), vec![0.5, 0.75, 1.0]);
        assert!(!s.log_axis());
        let p = s.points(&physics(vec![5.0]));
        assert_eq!((p[1].physics.eta, p[1].ratio()), (0.75, 5.0));
        let s = parse("{parameter: mass_b, values: [1, 2, 20]}");
        s.validate("sweep", &physics(vec![1.0])).unwrap();
        assert_eq!(s.points(&physics(vec![1.0]))[2].physics.mass_b, 20.0);
        assert!(s.log_axis());
    }

    #[test]
    fn bad_sweeps_name_the_field() {
        let list = |v: &str| format!("{{parameter: energy_ratio, values: {v}}}");
        assert_eq!(field_of(&list("[]"), vec![]), "sweep.values");
        assert_eq!(field_of(&list("[1, -2]"), vec![]), "sweep.values[1]");
        assert_eq!(field_of(&list("[1, 5, 5]"), vec![]), "sweep.values[2]");
        assert_eq!(
            field_of(&list("[1, 5]"), vec![5.0]),
            "physics.energy_ratios"
        );
        let eta = "{parameter: eta, values: [0.5, 1.2]}";
        assert_eq!(field_of(eta, vec![1.0]), "sweep.values[1]");
        assert_eq!(
            field_of("{parameter: eta, values: [0.5]}", vec![1.0, 5.0]),
            "physics.energy_ratios"
        );
        let range = "{parameter: energy_ratio, from: 100, to: 1, points: 4, spacing: log}";
        assert_eq!(field_of(range, vec![]), "sweep.to");
        let range = "{parameter: energy_ratio, from: 1, to: 10, points: 1, spacing: log}";
        assert_eq!(field_of(range, vec![]), "sweep.points");
        let range = "{parameter: energy_ratio, from: 1, to: 10, points: 4}";
        assert_eq!(field_of(range, vec![]), "sweep.spacing");
        let both = "{parameter: energy_ratio, values: [1], from: 1}";
        assert_eq!(field_of(both, vec![]), "sweep");
        let unknown: Result<Sweep, _> =
            serde_yaml_ng::from_str("{parameter: temperature, values: [1]}");
        assert!(unknown.unwrap_err().to_string().contains("energy_ratio"));
    }
}
