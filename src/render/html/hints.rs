//! Short "what to change" hints for failed checks, where the remedy is obvious from the check alone.

/// What usually fixes a failed check with this id, or `None` where no remedy is obvious.
pub fn what_to_change(check_id: &str) -> Option<&'static str> {
    let rules: [(&str, &str); 12] = [
        ("pressure_angle", "a larger cam (base circle, r2 range) or other link lengths; the optimizer section shows the links it found"),
        ("transmission_angle", "other link lengths; the optimizer section shows the links it found"),
        ("follower.diameter", "a larger roller: at least the diameter of the smallest adequate catalog follower (the limit)"),
        ("follower.", "a roller with a higher load rating from the follower catalog"),
        ("contact.", "a larger or wider roller, a harder cam track, or flatter flanks (larger radii of curvature)"),
        ("pitch_curvature", "a smaller roller or a larger cam (larger radius of curvature of the pitch curve)"),
        ("flank_curvature", "a smaller roller or a larger cam (larger radius of curvature of the pitch curve)"),
        ("undercut", "a smaller roller or a larger cam"),
        ("self_intersection", "a smaller roller or a larger cam"),
        ("shaft.", "a larger shaft diameter or a stronger shaft material"),
        ("motor.", "a motor with more torque or speed, or another worm ratio"),
        ("worm.", "a larger worm set or another ratio from the worm catalog"),
    ];
    rules
        .iter()
        .find(|(prefix, _)| check_id.starts_with(prefix))
        .map(|(_, hint)| *hint)
}
