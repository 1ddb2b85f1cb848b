//! The JSON names of a joint's figures: the hip's report types carry a knee cam's figures too, and their
//! JSON keys then say `knee`.

/// A JSON value of one joint's figures with its names saying the joint: every object key with the word
/// `hip` (`hip_min_deg`, `aligned_hip_at_toe_off_deg`) gets the joint's name instead (`knee_min_deg`).
/// The hip's own values are returned unchanged, so hip outputs keep their names.
pub fn joint_named(value: serde_json::Value, joint: crate::core::legs::Joint) -> serde_json::Value {
    use serde_json::Value;
    if joint == crate::core::legs::Joint::Hip {
        return value;
    }
    let key = |k: String| {
        k.split('_')
            .map(|w| if w == "hip" { joint.name() } else { w })
            .collect::<Vec<_>>()
            .join("_")
    };
    match value {
        Value::Object(map) => Value::Object(
            map.into_iter()
                .map(|(k, v)| (key(k), joint_named(v, joint)))
                .collect(),
        ),
        Value::Array(items) => {
            Value::Array(items.into_iter().map(|v| joint_named(v, joint)).collect())
        }
        other => other,
    }
}
