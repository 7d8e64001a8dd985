//! The scene-file form of [`WallKind`]: `gaussian` or `maxwell`. Serde lives
//! here, not in `models`, which knows no files; the impls are on the model's
//! own type, so every scene field holds a `WallKind` directly.

use crate::models::edmd::WallKind;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The derive of `WallKind`'s serde, by serde's remote derive. Named as the
/// model's type, so that messages and the serialised form are the same as
/// a derive on the type itself.
#[derive(Deserialize, Serialize)]
#[serde(remote = "WallKind", rename = "WallKind", rename_all = "snake_case")]
enum WallKindDef {
    Gaussian,
    Maxwell,
}

impl<'de> Deserialize<'de> for WallKind {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        WallKindDef::deserialize(deserializer)
    }
}

impl Serialize for WallKind {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        WallKindDef::serialize(self, serializer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain derive on a type of the same name: what the remote derive
    /// must match, message for message.
    mod derived {
        #[derive(Debug, serde::Deserialize, serde::Serialize)]
        #[serde(rename_all = "snake_case")]
        pub(super) enum WallKind {
            Gaussian,
            Maxwell,
        }
    }

    #[test]
    fn reads_and_writes_as_the_plain_derive_does() {
        for (kind, plain) in [
            (WallKind::Gaussian, derived::WallKind::Gaussian),
            (WallKind::Maxwell, derived::WallKind::Maxwell),
        ] {
            let yaml = serde_yaml_ng::to_string(&kind).unwrap();
            assert_eq!(yaml, serde_yaml_ng::to_string(&plain).unwrap());
            assert_eq!(yaml.trim(), kind.name());
            assert_eq!(serde_yaml_ng::from_str::<WallKind>(&yaml).unwrap(), kind);
        }
        for bad in [
            "flat",
            "Gaussian",
            "1",
            "[gaussian]",
            "{gaussian: 1}",
            "~",
            "gaussian: x",
        ] {
            let ours = serde_yaml_ng::from_str::<WallKind>(bad).unwrap_err();
            let plain = serde_yaml_ng::from_str::<derived::WallKind>(bad).unwrap_err();
            assert_eq!(ours.to_string(), plain.to_string(), "{bad}");
        }
    }
}
