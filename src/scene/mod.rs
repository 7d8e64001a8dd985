//! Scene files: the data half of a figure target (`paper/scenes/<id>.yaml`).
//!
//! A scene is parsed strictly (unknown keys are errors) into the target's own
//! schema, then validated field by field; every error names the file, the
//! field and the allowed range. [`event_driven`] holds the pieces every
//! event-driven scene shares (the box, run lengths, warm-up, profile
//! sampling); [`sweep`] the sweeps over one physical parameter.

use serde::Deserialize;
use serde::de::DeserializeOwned;
use std::fmt;
use std::path::{Path, PathBuf};

pub mod event_driven;
pub mod keys;
pub mod overrides;
pub mod sweep;
mod wall_kind;
pub use sweep::{Parameter, Spacing, Sweep, SweepPoint};

/// Quality profiles every scene carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Quality {
    /// Short runs for the golden tests (seconds).
    Quick,
    /// The published figures.
    Paper,
}

impl fmt::Display for Quality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Quick => "quick",
            Self::Paper => "paper",
        })
    }
}

/// A scene's `quality` block: run lengths of the target's own type for
/// each quality.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ByQuality<Q> {
    /// Run lengths for `--quality quick`.
    pub quick: Q,
    /// Run lengths for `--quality paper`.
    pub paper: Q,
}

impl<Q> ByQuality<Q> {
    /// The run lengths for `quality`.
    pub(crate) fn get(&self, quality: Quality) -> &Q {
        match quality {
            Quality::Quick => &self.quick,
            Quality::Paper => &self.paper,
        }
    }

    /// Checks both qualities with `check(prefix, lengths)`, the prefix being
    /// `quality.quick` or `quality.paper`: the one place that walks them.
    pub(crate) fn validate(
        &self,
        check: impl Fn(&str, &Q) -> Result<(), FieldError>,
    ) -> Result<(), FieldError> {
        check("quality.quick", &self.quick)?;
        check("quality.paper", &self.paper)
    }
}

/// The paper's physical parameters (CONVENTIONS.md, "Units and parameters").
#[derive(Clone, Debug, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Physics {
    /// Normal restitution coefficient, in (0, 1].
    pub eta: f64,
    /// Mass of the light species a.
    pub mass_a: f64,
    /// Mass of the heavy species b.
    pub mass_b: f64,
    /// Heating energy of species a.
    pub energy_a: f64,
    /// The heating cases E_b/E_a (left out of a scene that sweeps E_b/E_a,
    /// see [`Sweep`]).
    #[serde(default)]
    pub energy_ratios: Vec<f64>,
}

impl Physics {
    /// Checks every field's range.
    pub fn validate(&self, at: &str) -> Result<(), FieldError> {
        Parameter::Eta.check(&format!("{at}.eta"), self.eta)?;
        keys::physics::MASS_A.check_at(&format!("{at}.mass_a"), self.mass_a)?;
        Parameter::MassB.check(&format!("{at}.mass_b"), self.mass_b)?;
        keys::physics::ENERGY_A.check_at(&format!("{at}.energy_a"), self.energy_a)?;
        keys::physics::ENERGY_RATIOS.require(
            &format!("{at}.energy_ratios"),
            "[]",
            !self.energy_ratios.is_empty(),
        )?;
        for (k, r) in self.energy_ratios.iter().enumerate() {
            Parameter::EnergyRatio.check(&format!("{at}.energy_ratios[{k}]"), *r)?;
        }
        Ok(())
    }

    /// The mixture of one heating case `E_b/E_a = ratio`.
    pub fn mixture(&self, ratio: f64) -> crate::models::Mixture {
        crate::models::Mixture {
            eta: self.eta,
            mass: [self.mass_a, self.mass_b],
            energy: [self.energy_a, ratio * self.energy_a],
        }
    }
}

/// A field whose value is outside its allowed range.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldError {
    /// Dotted path of the field, e.g. `physics.eta`.
    pub field: String,
    /// The offending value as written.
    pub value: String,
    /// The allowed range, in words.
    pub allowed: String,
}

impl FieldError {
    /// A new field error.
    pub fn new(
        field: impl Into<String>,
        value: impl fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        Self {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

/// Returns a [`FieldError`] unless `ok`.
pub fn check(
    field: &str,
    value: impl fmt::Display,
    ok: bool,
    allowed: &str,
) -> Result<(), FieldError> {
    if ok {
        Ok(())
    } else {
        Err(FieldError::new(field, value, allowed))
    }
}

/// What went wrong with a scene file.
#[derive(Debug)]
pub enum SceneError {
    /// The file could not be read.
    Io(PathBuf, std::io::Error),
    /// The YAML is malformed or does not fit the schema (unknown or missing key, wrong type).
    Parse(PathBuf, String),
    /// A field is outside its allowed range.
    Field(PathBuf, FieldError),
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io(p, e) => write!(f, "{}: cannot read scene file: {e}", p.display()),
            Self::Parse(p, e) => write!(f, "{}: invalid scene: {e}", p.display()),
            Self::Field(p, e) => write!(
                f,
                "{}: field `{}` = {} is outside the allowed range {}",
                p.display(),
                e.field,
                e.value,
                e.allowed
            ),
        }
    }
}

impl std::error::Error for SceneError {}

/// A scene schema that can check its own field ranges.
pub trait Validate {
    /// Checks every field; the first offending one is returned.
    fn validate(&self) -> Result<(), FieldError>;
}

/// Parses scene `text` (read from `path`, named in errors) into schema `S`
/// and validates it.
pub fn parse<S: DeserializeOwned + Validate>(text: &str, path: &Path) -> Result<S, SceneError> {
    let scene: S =
        serde_yaml_ng::from_str(text).map_err(|e| SceneError::Parse(path.into(), e.to_string()))?;
    scene
        .validate()
        .map_err(|e| SceneError::Field(path.into(), e))?;
    Ok(scene)
}

/// The project root: where `paper/`, `figures/` and `golden/` live.
pub fn project_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The committed scene file of target `id` below `root`.
pub fn path(root: &Path, id: &str) -> PathBuf {
    root.join("paper").join("scenes").join(format!("{id}.yaml"))
}

/// What scene `text` says: its YAML tree, comments and layout aside
/// (`None` if it is not YAML).
fn tree(text: &str) -> Option<serde_yaml_ng::Value> {
    serde_yaml_ng::from_str(text).ok()
}

/// Whether scene texts `a` and `b` say the same, comments and layout aside:
/// they then parse to the same scene.
pub fn same_scene(a: &str, b: &str) -> bool {
    a == b || matches!((tree(a), tree(b)), (Some(x), Some(y)) if x == y)
}

/// Whether scene texts `a` and `b` say the same once every quality's
/// replica count (`quality.<name>.replicas`) is set aside. The jobs of a
/// replica do not depend on how many replicas its set has
/// ([`crate::target::Figure::jobs`]), so that a replica's record under one
/// is its record under the other: a set can be extended.
pub fn same_apart_from_replicas(a: &str, b: &str) -> bool {
    if a == b {
        return true;
    }
    let strip = |text: &str| {
        let mut t = tree(text)?;
        if let Some(qualities) = t.get_mut("quality").and_then(|q| q.as_mapping_mut()) {
            for (_, q) in qualities.iter_mut() {
                if let Some(q) = q.as_mapping_mut() {
                    q.remove("replicas");
                }
            }
        }
        Some(t)
    };
    matches!((strip(a), strip(b)), (Some(x), Some(y)) if x == y)
}

/// The raw text of a scene file.
pub fn read(path: &Path) -> Result<String, SceneError> {
    std::fs::read_to_string(path).map_err(|e| SceneError::Io(path.into(), e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scenes_compare_by_what_they_say() {
        let a = "target: t\nseed: 1\nquality:\n  quick:\n    replicas: 3\n    steps: 10\n  paper: {replicas: 56, steps: 99}\n";
        let commented = "# a comment\ntarget: t\nseed: 1\nquality:\n  quick: {steps: 10, replicas: 3}\n  paper:\n    replicas: 56\n    steps: 99\n";
        assert!(same_scene(a, commented));
        let more = a.replace("replicas: 56", "replicas: 112");
        assert!(!same_scene(a, &more));
        assert!(same_apart_from_replicas(a, &more));
        let fewer_quick = a.replace("replicas: 3", "replicas: 1");
        assert!(same_apart_from_replicas(&more, &fewer_quick));
        for other in [
            a.replace("seed: 1", "seed: 2"),
            a.replace("steps: 99", "steps: 98"),
            a.replace("steps: 10", "steps: 10\n    replica: 3"),
        ] {
            assert!(!same_apart_from_replicas(a, &other), "{other}");
        }
        assert!(same_scene("a: [", "a: ["));
        assert!(!same_scene("a: [", "a: [ "));
    }

    fn physics() -> Physics {
        Physics {
            eta: 0.93,
            mass_a: 1.0,
            mass_b: 5.0,
            energy_a: 1.0,
            energy_ratios: vec![1.0, 5.0, 25.0],
        }
    }

    #[test]
    fn physics_ranges() {
        assert!(physics().validate("physics").is_ok());
        let mut p = physics();
        p.eta = 1.01;
        assert_eq!(p.validate("physics").unwrap_err().field, "physics.eta");
        p.eta = 0.0;
        assert!(p.validate("physics").is_err());
        let mut p = physics();
        p.mass_b = -1.0;
        assert_eq!(p.validate("physics").unwrap_err().field, "physics.mass_b");
        let mut p = physics();
        p.energy_ratios[2] = 0.0;
        assert_eq!(
            p.validate("physics").unwrap_err().field,
            "physics.energy_ratios[2]"
        );
    }
}
