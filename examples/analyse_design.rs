//! gaitcam as a library, without the command line: load the built-in reference design, change one link,
//! analyse it once (trajectories, loads, cams, strength and drive checks) and list what fails.
//!
//! Run with `cargo run --example analyse_design`.

use gaitcam::core::units::display;
use gaitcam::design::{load_design, DesignSource, Override};
use gaitcam::stages::analysis::Analysis;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The study's design with a 5 % longer crank, 2.73 in instead of 2.6 in (overrides use the design
    // file's keys and units).
    let longer_crank: Override = "hip-cam.r4=\"2.73 in\"".parse()?;
    let design = load_design(&DesignSource::builtin(), &[longer_crank])?;
    let analysis = Analysis::full(&design)?;
    match &analysis.cams {
        Err(infeasible) => println!("{}: no cam can be made: {infeasible}", design.name),
        Ok(cams) => {
            for leg in &cams.legs {
                let (lo, hi) = leg
                    .points
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                        (lo.min(p.r2_m), hi.max(p.r2_m))
                    });
                println!(
                    "{} leg: r2 from {:.3} to {:.3} mm",
                    leg.leg.name(),
                    1e3 * lo,
                    1e3 * hi
                );
            }
            // Every check under its key: whose (leg, joint) and what kind.
            for row in analysis.checks() {
                let check = &row.check;
                if !check.pass {
                    println!(
                        "  FAILS ({}, {}): {} = {} against {}",
                        row.key.owner,
                        row.key.kind.name(),
                        check.id,
                        display(check.value, &check.unit),
                        display(check.limit, &check.unit)
                    );
                }
            }
        }
    }
    Ok(())
}
