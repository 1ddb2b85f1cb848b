//! gaitcam: design of the cam and linkage drive of a powered gait orthosis (PGO).
//!
//! Data flow one way, and so do module dependencies: each module uses only those above it
//! (`docs/architecture.md` has the full map, the data flow of `gaitcam run` and where a change goes).
//!
//! ```text
//! units, tolerance, check, loads   vocabulary: units, tolerances, the check record, the load history
//! plot, output, input              SVG charts; atomic writes and run folders; bounded input reads
//! gait                             Fourier fits of gait data (rustfft, clarabel)
//! kinematics                       vector-loop and four-bar solvers (nalgebra)
//! strength                         strength checks on mechanism states and loads, one shape per part
//! dynamics (engine)                walking model, contact, integrators, joint moments
//! solve                            solvers generic over the problem: SQP, multi-start, swarm, phase one
//! design                           design file: parse, validate, resolve to SI
//! trajectory                       both legs' hip (knee, ankle) trajectories from a design
//! forceplate                       force-plate recordings to vertical and friction force
//! dynamics::simulate               a design walked: the loads upstream of the mechanism
//! cam                              cam synthesis, groove geometry, kinematic checks
//! drive                            strength and drive checks of a design's cams, drive parts
//! analysis                         one design analysed once: trajectories, loads, cams, checks
//! study                            a given cam with changed links: forward, step length, four-bar
//! optimize                         link lengths: the cam problem (solve's traits) and its workflow
//! export                           manufacturing drawings: DXF, SVG, CSV of the cams
//! report                           the run's engineering report: report.html (minijinja, inline SVG)
//! pipeline                         the main job: every stage on one design, then all files written
//! ```
//!
//! ```no_run
//! // The library without the command line (examples/analyse_design.rs has more).
//! let design = gaitcam::design::load_design(&gaitcam::design::DesignSource::builtin(), &[])?;
//! let analysis = gaitcam::stages::analysis::Analysis::full(&design)?;
//! let failed = analysis.check_rows()?.into_iter().filter(|(_, _, c)| !c.pass).count();
//! println!("{}: {failed} checks fail", design.name);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The library never prints; the `gaitcam` binary is a thin layer over it.
#![warn(missing_docs)]

pub mod core;
pub mod design;
pub mod export;
pub mod io;
pub mod math;
pub mod optimize;
pub mod pipeline;
pub mod render;
pub mod solve;
pub mod stages;
pub mod study;

#[cfg(test)]
mod module_map_tests {
    /// Every `pub mod` of the library is in the map at the head of this file and in
    /// docs/architecture.md, and neither map names a module that does not exist.
    #[test]
    fn module_map_matches_the_code() {
        let lib = include_str!("lib.rs");
        let doc = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/architecture.md"));
        let modules: Vec<&str> = lib
            .lines()
            .filter_map(|l| l.strip_prefix("pub mod "))
            .map(|l| l.trim_end_matches(';'))
            .collect();
        assert!(modules.len() > 15, "{modules:?}");
        let map_of = |text: &str, start: &str| -> Vec<String> {
            let block = text.split(start).nth(1).expect("the map");
            let block = block.split("```text").nth(1).expect("the map's block");
            let block = block.split("```").next().unwrap_or("");
            block
                .lines()
                .map(|l| l.strip_prefix("//!").unwrap_or(l))
                .map(|l| l.strip_prefix(' ').unwrap_or(l))
                // Continuation lines of a description start with spaces.
                .filter(|l| !l.is_empty() && !l.starts_with(' '))
                .flat_map(|l| {
                    let names = l.split("  ").next().unwrap_or("");
                    names
                        .split(',')
                        .map(|n| n.trim().split(' ').next().unwrap_or("").to_string())
                        .collect::<Vec<_>>()
                })
                .map(|n| n.split("::").next().unwrap_or("").to_string())
                .filter(|n| !n.is_empty())
                .collect()
        };
        for (name, map) in [
            ("src/lib.rs", map_of(lib, "Data flow one way")),
            ("docs/architecture.md", map_of(doc, "## The module map")),
        ] {
            for m in &modules {
                assert!(
                    map.iter().any(|x| x == m),
                    "{name}: module {m} missing from the map"
                );
            }
            for x in &map {
                assert!(
                    x == "cli" || modules.contains(&x.as_str()),
                    "{name}: the map names {x}, which is not a module"
                );
            }
        }
    }
}
