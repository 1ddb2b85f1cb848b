//! The resolved design for people.

use super::Design;

/// The resolved design as `path = value unit` lines, flattened from its JSON form.
pub fn design_text(design: &Design) -> String {
    let value = serde_json::to_value(design).unwrap_or_default();
    let mut lines = Vec::new();
    flatten("", &value, &mut lines);
    lines.join("\n")
}

/// Appends `path = value` lines for every leaf of `v` under `prefix`.
fn flatten(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(map) => {
            for (k, x) in map {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&p, x, out);
            }
        }
        other => out.push(format!("{prefix} = {other}")),
    }
}
