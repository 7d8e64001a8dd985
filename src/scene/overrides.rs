//! Scene overrides from the command line: `--set key.path=value` and the
//! points of `--sweep key=v1,v2,...`. They edit the scene's YAML tree
//! before it is parsed, so an override is validated exactly as the same
//! value typed into the file would be, with the same named errors.
//!
//! Invariant: with no overrides the scene text is returned unchanged (its
//! comments, and so its cache key, intact); with overrides, the effective
//! scene is the edited tree written back as YAML.

use serde_yaml_ng::{Mapping, Value};
use std::fmt;

/// One `key.path=value`: a dotted path into the scene and a YAML value
/// (`2`, `gaussian`, `[16, 32]`; `null` removes an optional key).
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    path: Vec<String>,
    value: Value,
    text: String,
}

/// Why an override cannot be applied; its message names the flag's text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OverrideError(String);

impl fmt::Display for OverrideError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for OverrideError {}

/// Splits `key.path` into its segments, refusing empty ones.
fn key_path(flag: &str, text: &str, key: &str) -> Result<Vec<String>, OverrideError> {
    let path: Vec<String> = key.trim().split('.').map(str::to_string).collect();
    if path
        .iter()
        .any(|s| s.is_empty() || s.contains(char::is_whitespace))
    {
        return Err(OverrideError(format!(
            "{flag} `{text}`: `{key}` is not a key path (dotted names, e.g. physics.mass_b)"
        )));
    }
    Ok(path)
}

impl Override {
    /// Parses `key.path=value` as given to `--set`.
    pub fn parse(text: &str) -> Result<Self, OverrideError> {
        let (key, value) = text.split_once('=').ok_or_else(|| {
            OverrideError(format!(
                "--set `{text}`: expected key.path=value, e.g. --set physics.mass_b=2"
            ))
        })?;
        let path = key_path("--set", text, key)?;
        if value.trim().is_empty() {
            return Err(OverrideError(format!(
                "--set `{text}`: no value after `=` (write `null` to remove an optional key)"
            )));
        }
        let value = serde_yaml_ng::from_str(value)
            .map_err(|e| OverrideError(format!("--set `{text}`: the value is not YAML: {e}")))?;
        Ok(Self {
            path,
            value,
            text: text.to_string(),
        })
    }

    /// The dotted key this override sets.
    pub fn key(&self) -> String {
        self.path.join(".")
    }

    /// The override as given (`physics.mass_b=2`), for the summary.
    pub fn text(&self) -> &str {
        &self.text
    }
}

/// A `--sweep key=v1,v2,...`: one numeric scene field and its values, in
/// the order given.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    path: Vec<String>,
    /// The swept values.
    pub values: Vec<f64>,
}

impl Sweep {
    /// Parses `key=v1,v2,...`; every value must be a finite number.
    pub fn parse(text: &str) -> Result<Self, OverrideError> {
        let (key, values) = text.split_once('=').ok_or_else(|| {
            OverrideError(format!(
                "--sweep `{text}`: expected key.path=v1,v2,..., e.g. --sweep system.lz=16,32,64"
            ))
        })?;
        let path = key_path("--sweep", text, key)?;
        if path == ["seed"] {
            return Err(OverrideError(format!(
                "--sweep `{text}`: every point derives its own seed from the scene's; \
                 sweep another field (replicas already differ in seed)"
            )));
        }
        let items: Vec<&str> = values.split(',').map(str::trim).collect();
        if items.iter().all(|v| v.is_empty()) {
            return Err(OverrideError(format!(
                "--sweep `{text}`: no values; give at least one, e.g. {key}=1,2,5"
            )));
        }
        let values = items
            .iter()
            .map(|v| {
                v.parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| {
                    OverrideError(format!(
                        "--sweep `{text}`: `{v}` is not a number; a sweep runs over a numeric field"
                    ))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        if let Some(v) = values
            .iter()
            .enumerate()
            .find_map(|(i, v)| values[..i].contains(v).then_some(v))
        {
            return Err(OverrideError(format!(
                "--sweep `{text}`: {v} is given twice; each point needs its own value"
            )));
        }
        Ok(Self { path, values })
    }

    /// The dotted key swept.
    pub fn key(&self) -> String {
        self.path.join(".")
    }

    /// The override of point `k`. A whole value is written as an integer,
    /// so that integer fields (`system.n_per_species`) accept it; for a
    /// field that holds a list of numbers (`physics.energy_ratios`) the
    /// point is the one-element list, one case a point.
    pub fn point(&self, k: usize, list: bool) -> Override {
        let v = self.values[k];
        let number = if v.fract() == 0.0 && v.abs() < 9.0e15 {
            Value::Number((v as i64).into())
        } else {
            Value::Number(v.into())
        };
        let (value, text) = if list {
            (
                Value::Sequence(vec![number]),
                format!("{}=[{v}]", self.key()),
            )
        } else {
            (number, format!("{}={v}", self.key()))
        };
        Override {
            path: self.path.clone(),
            value,
            text,
        }
    }

    /// Refuses a sweep whose key holds no number in the scene `text` (a
    /// name, a block, a list of names): only numeric fields can be swept.
    /// Returns whether the field is a list of numbers (see [`Sweep::point`]).
    pub fn check_numeric(&self, text: &str) -> Result<bool, OverrideError> {
        let tree: Value = serde_yaml_ng::from_str(text)
            .map_err(|e| OverrideError(format!("the scene is not YAML: {e}")))?;
        let mut node = &tree;
        let (last, blocks) = self.path.split_last().expect("a key path has a segment");
        for (depth, seg) in blocks.iter().enumerate() {
            node = node
                .as_mapping()
                .and_then(|m| m.get(seg.as_str()))
                .ok_or_else(|| unknown(&self.key(), &self.path[..depth], node))?;
        }
        // An optional field the file leaves out may be swept: the scene's
        // schema then checks the key and each value.
        match node.as_mapping().map(|m| m.get(last.as_str())) {
            None => Err(OverrideError(format!(
                "--sweep {}: `{}` is not a block of keys",
                self.key(),
                blocks.join(".")
            ))),
            Some(None) | Some(Some(Value::Number(_))) => Ok(false),
            Some(Some(Value::Sequence(items))) if items.iter().all(Value::is_number) => Ok(true),
            Some(Some(other)) => Err(OverrideError(format!(
                "--sweep {}: the scene's value there is {}, not a number or a list of \
                 numbers; a sweep runs over a numeric field",
                self.key(),
                describe(other)
            ))),
        }
    }
}

fn describe(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a name",
        Value::Sequence(_) => "a list",
        Value::Mapping(_) => "a block of keys",
        Value::Tagged(_) => "a tagged value",
    }
}

/// The error for a key absent below `parent` (at `prefix`), listing the
/// keys that are there.
fn unknown(key: &str, prefix: &[String], parent: &Value) -> OverrideError {
    let here = if prefix.is_empty() {
        "the scene".to_string()
    } else {
        format!("`{}`", prefix.join("."))
    };
    let keys: Vec<String> = parent
        .as_mapping()
        .map(|m| {
            m.keys()
                .filter_map(|k| k.as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default();
    OverrideError(format!(
        "unknown key `{key}`: {here} has {}",
        if keys.is_empty() {
            "no keys below it".to_string()
        } else {
            format!("the keys {}", keys.join(", "))
        }
    ))
}

/// Applies `overrides`, in order, to the scene `text`, and returns the
/// effective scene text. Every block on the way must exist; the last key
/// may be new (an optional field the file leaves out) only if its block
/// exists, and the scene's own schema then refuses a key it does not know.
pub fn apply(text: &str, overrides: &[Override]) -> Result<String, OverrideError> {
    if overrides.is_empty() {
        return Ok(text.to_string());
    }
    let mut tree: Value = serde_yaml_ng::from_str(text)
        .map_err(|e| OverrideError(format!("the scene is not YAML: {e}")))?;
    for o in overrides {
        let (last, blocks) = o.path.split_last().expect("a key path has a segment");
        let mut node = &mut tree;
        for (depth, seg) in blocks.iter().enumerate() {
            match node.get(seg.as_str()) {
                Some(child) if child.is_mapping() => {}
                Some(child) => {
                    return Err(OverrideError(format!(
                        "--set `{}`: `{}` is {}, not a block of keys",
                        o.text,
                        o.path[..=depth].join("."),
                        describe(child)
                    )));
                }
                None => return Err(unknown(&o.key(), &o.path[..depth], node)),
            }
            node = node
                .get_mut(seg.as_str())
                .expect("the block was found just above");
        }
        let map: &mut Mapping = node.as_mapping_mut().ok_or_else(|| {
            OverrideError(format!("--set `{}`: the scene is not a block", o.text))
        })?;
        if o.value.is_null() {
            map.remove(last.as_str());
        } else {
            map.insert(Value::String(last.clone()), o.value.clone());
        }
    }
    serde_yaml_ng::to_string(&tree)
        .map_err(|e| OverrideError(format!("writing the effective scene: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "target: fig1\nseed: 7\nphysics:\n  eta: 0.93\n  mass_b: 5.0\nsystem:\n  lz: 32.0\n  n_per_species: 100\nwalls: [gaussian]\n";

    #[test]
    fn no_override_keeps_the_text() {
        assert_eq!(apply(SCENE, &[]).unwrap(), SCENE);
    }

    #[test]
    fn overrides_edit_set_and_remove_keys() {
        let o = [
            "physics.mass_b=2",
            "system.area_fraction=0.1",
            "system.n_per_species=null",
        ]
        .map(|t| Override::parse(t).unwrap());
        let out: Value = serde_yaml_ng::from_str(&apply(SCENE, &o).unwrap()).unwrap();
        assert_eq!(out["physics"]["mass_b"], Value::from(2));
        assert_eq!(out["system"]["area_fraction"], Value::from(0.1));
        assert!(out["system"].get("n_per_species").is_none());
        assert_eq!(out["walls"][0], Value::from("gaussian"));
    }

    #[test]
    fn bad_overrides_are_named() {
        for (flag, needle) in [
            ("physics.mass_b", "expected key.path=value"),
            ("physics..mass_b=2", "not a key path"),
            ("physics.mass_b=", "no value"),
            ("physics.mass_b=[1", "not YAML"),
        ] {
            let e = Override::parse(flag).unwrap_err().to_string();
            assert!(e.contains(needle) && e.contains(flag), "{e}");
        }
        let e = apply(SCENE, &[Override::parse("physic.eta=1").unwrap()]).unwrap_err();
        assert!(e.to_string().contains("unknown key `physic.eta`"), "{e}");
        assert!(e.to_string().contains("physics"), "{e}");
        let e = apply(SCENE, &[Override::parse("seed.x=1").unwrap()]).unwrap_err();
        assert!(e.to_string().contains("not a block"), "{e}");
    }

    #[test]
    fn sweeps_need_numbers_and_numeric_fields() {
        let s = Sweep::parse("system.lz=16, 32,64.5").unwrap();
        assert_eq!(s.values, [16.0, 32.0, 64.5]);
        assert_eq!(s.point(0, false).value, Value::from(16));
        assert_eq!(s.check_numeric(SCENE), Ok(false));
        let ratios = "physics:\n  energy_ratios: [1, 5]\n";
        let r = Sweep::parse("physics.energy_ratios=2,3").unwrap();
        assert_eq!(r.check_numeric(ratios), Ok(true));
        assert_eq!(
            r.point(1, true).value,
            Value::Sequence(vec![Value::from(3)])
        );
        for (flag, needle) in [
            ("system.lz", "expected key.path=v1,v2"),
            ("system.lz=", "no values"),
            ("system.lz=16,abc", "not a number"),
            ("system.lz=16,,32", "`` is not a number"),
            ("system.lz=16,16", "given twice"),
            ("seed=1,2", "derives its own seed"),
        ] {
            let e = Sweep::parse(flag).unwrap_err().to_string();
            assert!(e.contains(needle), "{e}");
        }
        let e = Sweep::parse("walls=1,2")
            .unwrap()
            .check_numeric(SCENE)
            .unwrap_err();
        assert!(e.to_string().contains("is a list, not a number"), "{e}");
        let names = "walls: [gaussian]\n";
        assert!(
            Sweep::parse("walls=1")
                .unwrap()
                .check_numeric(names)
                .is_err()
        );
        let e = Sweep::parse("systm.lx=1")
            .unwrap()
            .check_numeric(SCENE)
            .unwrap_err();
        assert!(e.to_string().contains("unknown key"), "{e}");
        let optional = Sweep::parse("system.heavy_fraction=0.25").unwrap();
        assert!(optional.check_numeric(SCENE).is_ok());
    }
}
