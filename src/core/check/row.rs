//! The key of a check row: whose check it is (the cam of a joint on a leg, or the design as a whole) and
//! what kind (a cam's kinematic check or a strength and drive check), typed. One row is one [`Check`]
//! under its key; a row is identified by its key and its check's id ([`CheckRow::same_check`]).
//!
//! The key's words are those of every table and JSON file that lists rows: the owner's label "right",
//! "left knee" (a knee cam's), "both" (the design's), serialised as the row's `leg`; the kind
//! "kinematic" or "strength", as its `kind`.

use super::Check;
use crate::core::legs::{Joint, Leg};
use serde::{Serialize, Serializer};

/// What kind of check a row holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CheckKind {
    /// A cam's kinematic check (pressure angle, curvature, transmission angle, ...: `cam.json`).
    Kinematic,
    /// A strength or drive check (`strength.json`), or a check of the loads.
    Strength,
}

impl CheckKind {
    /// "kinematic" or "strength".
    pub fn name(self) -> &'static str {
        match self {
            CheckKind::Kinematic => "kinematic",
            CheckKind::Strength => "strength",
        }
    }
}

/// Whose a check is: one cam's (the cam of a joint on a leg: its kinematic checks and its strength
/// report's), or the design's as a whole (its walk, its load case). Serialised as its [`label`].
///
/// [`label`]: CheckOwner::label
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CheckOwner {
    /// The cam of `joint` on `leg`.
    Cam {
        /// The leg.
        leg: Leg,
        /// The joint the cam drives.
        joint: Joint,
    },
    /// The design as a whole.
    Design,
}

impl CheckOwner {
    /// The cam of `joint` on `leg`.
    pub fn cam(leg: Leg, joint: Joint) -> Self {
        CheckOwner::Cam { leg, joint }
    }

    /// The row's leg column: "right" (the hip cam's), "right knee" (a knee cam's), "both" (the
    /// design's).
    pub fn label(self) -> String {
        match self {
            CheckOwner::Cam {
                leg,
                joint: Joint::Hip,
            } => leg.name().to_string(),
            CheckOwner::Cam { leg, joint } => format!("{} {}", leg.name(), joint.name()),
            CheckOwner::Design => "both".to_string(),
        }
    }

    /// The cam's leg; `None` for the design's checks.
    pub fn leg(self) -> Option<Leg> {
        match self {
            CheckOwner::Cam { leg, .. } => Some(leg),
            CheckOwner::Design => None,
        }
    }

    /// The cam's joint; `None` for the design's checks.
    pub fn joint(self) -> Option<Joint> {
        match self {
            CheckOwner::Cam { joint, .. } => Some(joint),
            CheckOwner::Design => None,
        }
    }
}

impl std::fmt::Display for CheckOwner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.label())
    }
}

impl Serialize for CheckOwner {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.label())
    }
}

/// The typed key of a check row: {leg, joint} (its owner) and its kind. Serialised as `leg` (the
/// owner's label) and `kind`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub struct CheckKey {
    /// Whose check it is.
    #[serde(rename = "leg")]
    pub owner: CheckOwner,
    /// What kind of check.
    pub kind: CheckKind,
}

impl CheckKey {
    /// A kinematic check of the cam of `joint` on `leg`.
    pub fn kinematic(leg: Leg, joint: Joint) -> Self {
        CheckKey {
            owner: CheckOwner::cam(leg, joint),
            kind: CheckKind::Kinematic,
        }
    }

    /// A strength or drive check of the cam of `joint` on `leg`.
    pub fn strength(leg: Leg, joint: Joint) -> Self {
        CheckKey {
            owner: CheckOwner::cam(leg, joint),
            kind: CheckKind::Strength,
        }
    }

    /// A check of the design as a whole (its walk, its load case): a strength check.
    pub fn design() -> Self {
        CheckKey {
            owner: CheckOwner::Design,
            kind: CheckKind::Strength,
        }
    }
}

/// One row of the checks of an analysis: a check under its key.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckRow {
    /// Whose check and what kind.
    #[serde(flatten)]
    pub key: CheckKey,
    /// The check.
    pub check: Check,
}

impl CheckRow {
    /// `check` under `key`.
    pub fn new(key: CheckKey, check: Check) -> Self {
        CheckRow { key, check }
    }

    /// True when `other` is the same check (of the same owner and kind, with the same id), whatever its
    /// value: the check a re-check compares with the start's.
    pub fn same_check(&self, other: &CheckRow) -> bool {
        self.key == other.key && self.check.id == other.check.id
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The labels every table and JSON file shows (the goldens' `leg` of a re-check's failures).
    #[test]
    fn a_key_reads_and_serialises_as_the_tables_do() {
        assert_eq!(CheckOwner::cam(Leg::Left, Joint::Hip).label(), "left");
        assert_eq!(
            CheckOwner::cam(Leg::Right, Joint::Knee).label(),
            "right knee"
        );
        assert_eq!(CheckOwner::Design.label(), "both");
        let row = CheckRow::new(
            CheckKey::kinematic(Leg::Left, Joint::Knee),
            Check::at_most("pressure_angle", 0.1, 0.5, "rad"),
        );
        let json = serde_json::to_value(&row).unwrap();
        assert_eq!(json["leg"], "left knee");
        assert_eq!(json["kind"], "kinematic");
        assert_eq!(json["check"]["id"], "pressure_angle");
        let text = serde_json::to_string(&row).unwrap();
        assert!(
            text.starts_with(r#"{"leg":"left knee","kind":"kinematic","check":{"#),
            "{text}"
        );
        let mut moved = row.clone();
        moved.check.value = 0.2;
        assert!(row.same_check(&moved));
        moved.key = CheckKey::strength(Leg::Left, Joint::Knee);
        assert!(!row.same_check(&moved));
    }
}
