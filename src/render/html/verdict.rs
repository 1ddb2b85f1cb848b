//! A run's verdict in one headline: what failed, named by its cause ("FAILED: no cam can be made: the
//! linkage does not assemble at 43 % of the stride (left leg)"), with the detail given once below it.
//! The report's verdict box and the run's console summary both read it.

use crate::stages::cam::Infeasible;

/// The headline of a design whose cams of `joint_name` ("hip", "knee") cannot be made: the cause in a
/// few words ([`Infeasible::cause`]; the full diagnostic is the error's own text).
pub fn no_cam_headline(joint_name: &str, e: &Infeasible) -> String {
    let cam = if joint_name == "hip" {
        "cam".to_string()
    } else {
        format!("{joint_name} cam")
    };
    format!("FAILED: no {cam} can be made: {}", e.cause())
}

/// The headline of a run whose cams were made: "PASS: ...", or "FAILED: " with the number of failed
/// checks and the outputs not made.
pub fn checks_headline(failed_checks: usize, not_made: &[&str]) -> String {
    if failed_checks == 0 && not_made.is_empty() {
        return "PASS: every check passes, every output was made".into();
    }
    let mut parts = Vec::new();
    if failed_checks > 0 {
        parts.push(format!(
            "{failed_checks} check{} failed",
            if failed_checks == 1 { "" } else { "s" }
        ));
    }
    if !not_made.is_empty() {
        parts.push(format!("not made: {}", not_made.join(", ")));
    }
    format!("FAILED: {}", parts.join("; "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};

    /// A coupler too short to assemble: the headline names the cause, the stride position and the leg
    /// in a few words, and none of the Newton diagnostic.
    #[test]
    fn the_headline_names_the_cause_in_a_few_words() {
        let d = load_design(
            &DesignSource::builtin(),
            &["hip-cam.r3=1 in".parse().unwrap()],
        )
        .unwrap();
        let a = crate::stages::analysis::Analysis::full(&d).unwrap();
        let e = a.cams.as_ref().unwrap_err();
        let h = no_cam_headline("hip", e);
        assert!(
            h.starts_with("FAILED: no cam can be made: the linkage does not assemble at "),
            "{h}"
        );
        assert!(h.ends_with(" leg)"), "{h}");
        assert!(h.len() < 100, "{h}");
        assert!(!h.contains("Newton") && !h.contains("theta4"), "{h}");
        assert_eq!(
            checks_headline(0, &[]),
            "PASS: every check passes, every output was made"
        );
        assert_eq!(
            checks_headline(1, &["cam drawings"]),
            "FAILED: 1 check failed; not made: cam drawings"
        );
    }
}
