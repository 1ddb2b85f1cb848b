//! The integration test binary: the `gaitcam` command as a user runs it, and the library's stages
//! end to end. One module per room.

mod bounded_inputs;
mod cam_command;
mod check_command;
mod common;
mod design_bad_input;
mod export_command;
mod fit_command;
mod gait_sampling;
mod golden;
mod infeasible_verdict;
mod interchange_formats;
mod key_points;
mod knee_cam;
mod knee_study;
mod messages_and_help;
mod non_finite_outputs;
mod optimize_command;
mod optimize_knee;
mod optimizer_truth;
mod options_refused;
mod pareto_once;
mod report_html;
mod run_command;
mod run_folder;
mod safe_writes;
mod simulate_command;
mod stdout_writes;
mod study_command;
mod terminal_output;
mod tolerance_study;
mod validated_designs;
