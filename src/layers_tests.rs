//! The module map held against the code: the layers of `src/lib.rs`'s map (lowest first) and of
//! docs/architecture.md are the library's folders, no file imports from a layer above its own (but for
//! the one import [`UPWARD`] names), and no two folders import each other, directly or round a circle.
//! Test code (`#[cfg(test)]` items and the `*tests.rs` files) may import anything and is left out.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The imports that run from a lower layer up to a higher one: (importing folder, imported folder, why).
const UPWARD: &[(&str, &str, &str)] = &[];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// The layers in the order of the map's block in `text` after `start`: each line's names before its
/// description (two spaces), lowest layer first.
fn map_layers(text: &str, start: &str) -> Vec<String> {
    let block = text.split(start).nth(1).expect("the map");
    let block = block.split("```text").nth(1).expect("the map's block");
    let block = block.split("```").next().unwrap_or("");
    block
        .lines()
        .map(|l| l.strip_prefix("//!").unwrap_or(l))
        .map(|l| l.strip_prefix(' ').unwrap_or(l))
        .filter(|l| !l.is_empty() && !l.starts_with(' '))
        .map(|l| {
            l.split("  ")
                .next()
                .unwrap_or("")
                .trim()
                .trim_end_matches('/')
                .to_string()
        })
        .filter(|n| !n.is_empty())
        .collect()
}

/// The text of a source file without its test code: each `#[cfg(test)]` item (a one-line declaration,
/// or a block to its closing brace) is cut.
fn without_tests(text: &str) -> String {
    let mut out = String::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        if line.trim() != "#[cfg(test)]" {
            out.push_str(line);
            out.push('\n');
            continue;
        }
        let mut depth = 0i64;
        let mut opened = false;
        for item in lines.by_ref() {
            let code = item.split("//").next().unwrap_or("");
            depth += code.matches('{').count() as i64 - code.matches('}').count() as i64;
            opened |= code.contains('{');
            if (opened && depth <= 0) || (!opened && code.trim_end().ends_with(';')) {
                break;
            }
        }
    }
    out
}

/// Every library source file but the test files: (path relative to src/, text without test code).
fn library_files() -> Vec<(String, String)> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).expect("src/ reads") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    let mut paths = Vec::new();
    walk(&src(), &mut paths);
    paths.sort();
    paths
        .into_iter()
        .filter_map(|p| {
            let rel = p
                .strip_prefix(src())
                .ok()?
                .to_string_lossy()
                .replace('\\', "/");
            let name = p.file_name()?.to_string_lossy().to_string();
            if name.ends_with("tests.rs")
                || name == "test_support.rs"
                || rel == "lib.rs"
                || rel == "main.rs"
            {
                return None;
            }
            let text = std::fs::read_to_string(&p).ok()?;
            Some((rel, without_tests(&text)))
        })
        .collect()
}

/// The folder a library file is in: its layer's folder, or the sub-folder of it that holds the file
/// (`math/strength/shaft.rs` is in `math::strength`, `optimize/text.rs` in `optimize`).
fn folder_of_file(rel: &str) -> String {
    let dirs: Vec<&str> = rel.split('/').collect();
    dirs[..dirs.len() - 1]
        .iter()
        .take(2)
        .copied()
        .collect::<Vec<_>>()
        .join("::")
}

/// The folder a `crate::` path names: the layer, and its sub-folder when the second segment is one.
fn folder_of_path(path: &str) -> Option<String> {
    let mut parts = path.split("::").filter(|p| !p.is_empty());
    let layer = parts.next()?;
    match parts.next() {
        Some(sub) if src().join(layer).join(sub).is_dir() => Some(format!("{layer}::{sub}")),
        _ => Some(layer.to_string()),
    }
}

/// The import graph between folders: importing folder -> imported folder -> a file that imports.
fn folder_imports() -> BTreeMap<String, BTreeMap<String, String>> {
    let mut graph: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    for (rel, text) in library_files() {
        let from = folder_of_file(&rel);
        for (i, _) in text.match_indices("crate::") {
            let path = text[i + "crate::".len()..]
                .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
                .next()
                .unwrap_or("");
            let Some(to) = folder_of_path(path) else {
                continue;
            };
            if to != from {
                graph
                    .entry(from.clone())
                    .or_default()
                    .entry(to)
                    .or_insert_with(|| rel.clone());
            }
        }
    }
    graph
}

fn layer_of(folder: &str) -> &str {
    folder.split("::").next().unwrap_or("")
}

#[test]
fn module_map_matches_the_code() {
    let lib = include_str!("lib.rs");
    let doc = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/architecture.md"));
    let modules: Vec<&str> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches(';'))
        .collect();
    let lib_layers = map_layers(lib, "Layers, lowest first");
    let doc_layers = map_layers(doc, "## The module map");
    let mut sorted = lib_layers.clone();
    sorted.sort();
    let mut expected: Vec<String> = modules.iter().map(|m| m.to_string()).collect();
    expected.sort();
    assert_eq!(
        sorted, expected,
        "src/lib.rs's map lists every `pub mod` once"
    );
    let doc_tops: Vec<String> = doc_layers.iter().filter(|l| *l != "cli").cloned().collect();
    assert_eq!(
        doc_tops, lib_layers,
        "docs/architecture.md's map: the same layers in the same order"
    );
}

#[test]
fn no_import_runs_up_a_layer() {
    let layers = map_layers(include_str!("lib.rs"), "Layers, lowest first");
    let rank = |f: &str| layers.iter().position(|l| l == layer_of(f));
    let mut upward = Vec::new();
    for (from, tos) in folder_imports() {
        for (to, file) in tos {
            let (Some(a), Some(b)) = (rank(&from), rank(&to)) else {
                panic!("src/{file}: {from} -> {to}: a folder outside the map");
            };
            if b > a && !UPWARD.iter().any(|(f, t, _)| from == *f && to == *t) {
                upward.push(format!("src/{file}: {from} -> {to}"));
            }
        }
    }
    assert!(UPWARD.len() <= 1, "at most one import runs up a layer");
    assert!(
        upward.is_empty(),
        "imports from a lower layer up to a higher one:\n{}",
        upward.join("\n")
    );
}

#[test]
fn no_two_folders_import_each_other() {
    let graph = folder_imports();
    // Depth-first search for a back edge; the circle is printed with a file per arrow.
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeMap<String, String>>,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
        circles: &mut BTreeSet<String>,
    ) {
        state.insert(node.to_string(), 1);
        stack.push(node.to_string());
        for (to, _) in graph.get(node).into_iter().flatten() {
            match state.get(to.as_str()).copied().unwrap_or(0) {
                0 => visit(to, graph, state, stack, circles),
                1 => {
                    let at = stack.iter().position(|s| s == to).unwrap_or(0);
                    let mut circle: Vec<String> = stack[at..].to_vec();
                    circle.push(to.clone());
                    let arrows: Vec<String> = circle
                        .windows(2)
                        .map(|w| format!("{} -> {} (src/{})", w[0], w[1], graph[&w[0]][&w[1]]))
                        .collect();
                    circles.insert(arrows.join(", "));
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(node.to_string(), 2);
    }
    let mut state = BTreeMap::new();
    let mut circles = BTreeSet::new();
    for node in graph.keys() {
        if !state.contains_key(node.as_str()) {
            visit(node, &graph, &mut state, &mut Vec::new(), &mut circles);
        }
    }
    assert!(
        circles.is_empty(),
        "circles between folders:\n{}",
        circles.into_iter().collect::<Vec<_>>().join("\n")
    );
}

#[test]
fn folders_are_named_from_files_and_paths() {
    assert_eq!(folder_of_file("math/strength/shaft.rs"), "math::strength");
    assert_eq!(
        folder_of_file("math/kinematics/slider_crank/cycle.rs"),
        "math::kinematics"
    );
    assert_eq!(folder_of_file("optimize/text.rs"), "optimize");
    assert_eq!(
        folder_of_path("math::strength::shaft::X").as_deref(),
        Some("math::strength")
    );
    assert_eq!(folder_of_path("core::tolerance").as_deref(), Some("core"));
    assert_eq!(folder_of_path("design::Design").as_deref(), Some("design"));
}

#[test]
fn test_code_is_cut_and_library_code_kept() {
    let text = "use crate::a::b;\n#[cfg(test)]\nmod tests;\n#[cfg(test)]\nmod inline {\n    use crate::z::y;\n    fn f() { }\n}\nfn g() { crate::c::d(); }\n";
    let kept = without_tests(text);
    assert!(
        kept.contains("crate::a::b") && kept.contains("crate::c::d"),
        "{kept}"
    );
    assert!(
        !kept.contains("crate::z") && !kept.contains("mod tests"),
        "{kept}"
    );
}
