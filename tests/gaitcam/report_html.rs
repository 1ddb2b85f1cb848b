//! `report.html` of `gaitcam run`: self-contained, every failed check of the JSON files on its first
//! screen, same bytes on two runs, and rendered by a real browser (headless Chromium) to a PNG that is
//! not blank and a PDF with a sensible page count.
//!
//! When the environment variable CI is set, a missing `chromium` fails the browser test; otherwise it is
//! skipped with a note (as the interoperability tests do with ezdxf and rsvg-convert).

use crate::common::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

const DESIGN: &str = "designs/reference_exact.toml";

/// Runs `gaitcam run` on the reference design into `out`; returns the report's text.
fn run_into(out: &Path) -> String {
    let r = gaitcam(&["run", DESIGN, "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("report.html"), "{}", r.stdout);
    std::fs::read_to_string(out.join("report.html")).expect("report.html written")
}

/// One run of the reference design shared by the tests of this file (one report, one browser render).
fn shared_run() -> &'static Path {
    static RUN: OnceLock<PathBuf> = OnceLock::new();
    RUN.get_or_init(|| {
        let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report_html/run");
        // The test's own folder, left by an earlier test run (perhaps of an older gaitcam, whose run
        // folders this one refuses to replace).
        let _ = std::fs::remove_dir_all(&out);
        run_into(&out);
        out
    })
}

/// The ids of the checks that fail in a JSON file (every object with `"pass": false` and an `id`).
fn failed_ids(value: &serde_json::Value, out: &mut Vec<String>) {
    match value {
        serde_json::Value::Object(map) => {
            if map.get("pass") == Some(&serde_json::Value::Bool(false)) {
                if let Some(id) = map.get("id").and_then(|v| v.as_str()) {
                    out.push(id.to_string());
                }
            }
            map.values().for_each(|v| failed_ids(v, out));
        }
        serde_json::Value::Array(items) => items.iter().for_each(|v| failed_ids(v, out)),
        _ => {}
    }
}

#[test]
fn the_report_is_self_contained_and_shows_every_failed_check_first() {
    let out = shared_run();
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let lower = html.to_lowercase();
    for bad in [
        "src=\"http",
        "href=\"http",
        "src='http",
        "href='http",
        "<script",
        "@import",
        "url(http",
    ] {
        assert!(!lower.contains(bad), "report.html must not contain {bad}");
    }
    assert!(html.matches("<svg").count() >= 10, "charts are inline SVG");
    let first_screen = &html[..html.find("<section").expect("sections")];
    let mut ids = Vec::new();
    for file in ["cam.json", "strength.json"] {
        let text = std::fs::read_to_string(out.join(file)).unwrap();
        let before = ids.len();
        failed_ids(&serde_json::from_str(&text).unwrap(), &mut ids);
        assert!(
            ids.len() > before,
            "the reference design fails checks in {file}"
        );
    }
    for id in &ids {
        assert!(
            first_screen.contains(&format!("<code>{id}</code>")),
            "failed check {id} is not on the report's first screen"
        );
    }
    let design: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("design.json")).unwrap()).unwrap();
    let hash = design["content_hash"].as_str().unwrap();
    assert!(
        first_screen.contains(hash),
        "content hash {hash} on the first screen"
    );
    assert!(first_screen.contains(env!("CARGO_PKG_VERSION")));
    // Same input, same bytes.
    let again = tempfile::tempdir().unwrap();
    assert_eq!(
        run_into(&again.path().join("run")),
        html,
        "report.html differs between two runs"
    );
}

/// Runs a program, killing it after `limit`; returns whether it succeeded and its stderr.
fn run_with_limit(cmd: &mut Command, limit: Duration) -> (bool, String) {
    let mut child = cmd
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                use std::io::Read;
                let _ = e.read_to_string(&mut err);
            }
            return (status.success(), err);
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return (false, format!("killed after {limit:?}"));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// `chromium --headless` on `page` with `args`, a profile of its own in `work`.
fn chromium(work: &Path, page: &Path, args: &[String]) {
    let mut cmd = Command::new("chromium");
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--hide-scrollbars",
    ])
    .arg(format!(
        "--user-data-dir={}",
        work.join("profile").display()
    ))
    .args(args)
    .arg(format!("file://{}", page.display()));
    let (ok, err) = run_with_limit(&mut cmd, Duration::from_secs(120));
    assert!(ok, "chromium failed: {err}");
}

/// Distinct RGBA values of a PNG, and the share of pixels that are not white.
fn png_figures(path: &Path) -> (usize, f64) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    let pixels: Vec<&[u8]> = buf[..info.buffer_size()].chunks(channels).collect();
    let distinct: std::collections::BTreeSet<&[u8]> = pixels.iter().copied().collect();
    let inked = pixels
        .iter()
        .filter(|p| p[..3].iter().any(|&c| c < 240))
        .count();
    (distinct.len(), inked as f64 / pixels.len() as f64)
}

/// Pages of a PDF: `/Type /Page` objects, not the `/Pages` tree.
fn pdf_pages(bytes: &[u8]) -> usize {
    let text = String::from_utf8_lossy(bytes);
    let mut pages = 0;
    for (i, _) in text.match_indices("/Type") {
        let rest = text[i + 5..].trim_start();
        if rest.starts_with("/Page") && !rest.starts_with("/Pages") {
            pages += 1;
        }
    }
    pages
}

#[test]
fn the_report_renders_in_headless_chromium_to_a_png_and_a_pdf() {
    let have = Command::new("chromium")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !have {
        missing("chromium (Debian package chromium)");
    }
    let page = shared_run().join("report.html");
    let work = tempfile::tempdir().unwrap();
    let png = work.path().join("report.png");
    let pdf = work.path().join("report.pdf");
    chromium(
        work.path(),
        &page,
        &[
            format!("--screenshot={}", png.display()),
            "--window-size=1280,900".into(),
        ],
    );
    let (distinct, inked) = png_figures(&png);
    eprintln!(
        "report.png: {distinct} distinct pixel values, {:.1} % of pixels inked",
        100.0 * inked
    );
    assert!(
        distinct > 50,
        "the screenshot is blank or nearly so: {distinct} distinct pixel values"
    );
    assert!(
        inked > 0.02,
        "the screenshot is nearly white: {:.2} % inked",
        100.0 * inked
    );
    chromium(
        work.path(),
        &page,
        &[
            format!("--print-to-pdf={}", pdf.display()),
            "--no-pdf-header-footer".into(),
        ],
    );
    let bytes = std::fs::read(&pdf).unwrap();
    assert!(bytes.starts_with(b"%PDF-"), "not a PDF");
    let pages = pdf_pages(&bytes);
    eprintln!("report.pdf: {pages} pages");
    // One page break per section (8 sections); the check table and the charts run over a few pages each.
    assert!((8..=60).contains(&pages), "{pages} pages");
    if let Some(keep) = std::env::var_os("GAITCAM_REPORT_PNG") {
        std::fs::copy(&png, keep).unwrap();
    }
}

/// Issue 15: the report's optimizer section shows the Pareto front and its own section the step-length
/// study, in data-flow order, with the values of `optimize_pareto.json` and `step_length.json` (read
/// back here and formatted in the report's units: mm, kN, deg), and the run lists their files.
#[test]
fn the_report_shows_the_pareto_front_and_the_step_length_study_as_their_json_files_say() {
    let out = shared_run();
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let at = |id: &str| {
        html.find(&format!("id=\"{id}\""))
            .unwrap_or_else(|| panic!("no {id} section"))
    };
    let (optimizer, pareto, step, drawings) = (
        at("optimizer"),
        at("pareto"),
        at("step-length"),
        at("drawings"),
    );
    assert!(optimizer < pareto && pareto < step && step < drawings);
    let cell = |x: f64, decimals: usize| format!("<td class=\"num\">{x:.decimals$}</td>");
    let read = |f: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(out.join(f)).unwrap()).unwrap()
    };
    let front = read("optimize_pareto.json");
    let points = front.as_array().unwrap();
    assert_eq!(points.len(), 5);
    let section = &html[pareto..step];
    for p in points {
        for (key, per_si) in [
            ("cam_size_m", 1e3),
            ("follower_force_n", 1e-3),
            ("force_limit_n", 1e-3),
        ] {
            let v = p[key].as_f64().unwrap() * per_si;
            assert!(
                section.contains(&cell(v, 3)),
                "{key} {v:.3} not in the Pareto table"
            );
        }
        for var in p["variables"].as_array().unwrap() {
            let v = var[1].as_f64().unwrap() * 1e3;
            assert!(
                section.contains(&cell(v, 3)),
                "{var} not in the Pareto table"
            );
        }
    }
    assert!(section.contains("<svg"), "the front's chart is inline");
    let study = read("step_length.json");
    let section = &html[step..drawings];
    let variants = study["variants"].as_array().unwrap();
    assert_eq!(variants.len(), 5);
    for v in variants {
        assert!(section.contains(&cell(v["offset_m"].as_f64().unwrap() * 1e3, 3)));
        assert!(section.contains(&cell(v["value_m"].as_f64().unwrap() * 1e3, 3)));
        let step = v["step_length_raw_m"].as_f64().unwrap() * 1e3;
        assert!(
            section.contains(&cell(step, 3)),
            "step {step:.3} mm not in the table"
        );
        for leg in v["legs"].as_array().unwrap() {
            let range = leg["hip_range_deg"].as_f64().unwrap();
            assert!(
                section.contains(&cell(range, 2)),
                "hip range {range:.2} deg"
            );
        }
    }
    assert!(section.contains("<svg"), "the study's chart is inline");
    let files = &html[html.find("Files written").unwrap()..];
    for f in [
        "optimize_pareto.json",
        "optimize_pareto.svg",
        "step_length.json",
        "step_length.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} written");
        assert!(
            files.contains(&format!("<a href=\"{f}\">{f}</a>")),
            "{f} listed"
        );
    }
}

/// On a knee design the report shows the knee cams after the hip cams (data-flow order: cams, then the
/// checks), each leg's knee figures as cam.json's `knee_cam` says, and every knee check of cam.json and
/// strength.json as a row "<leg> knee" with the JSON's margin.
#[test]
fn the_report_shows_the_knee_cams_and_their_checks_as_their_json_files_say() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let r = gaitcam(&[
        "run",
        "designs/knee_release.toml",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(r.code == 0 || r.code == 1, "{}", r.stderr);
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let read = |f: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(out.join(f)).unwrap()).unwrap()
    };
    let at = |id: &str| {
        html.find(&format!("id=\"{id}\""))
            .unwrap_or_else(|| panic!("no {id} section"))
    };
    let (hip, knee, checks) = (at("cam"), at("knee-cam"), at("checks"));
    assert!(hip < knee && knee < checks);
    let knee_section = &html[knee..checks];
    let cam = read("cam.json");
    for leg in cam["knee_cam"]["legs"].as_array().unwrap() {
        let name = leg["leg"].as_str().unwrap();
        assert!(knee_section.contains(&format!("{name} knee (cam.json, knee_cam)")));
        let outer = leg["cam_outer_radius_m"].as_f64().unwrap() * 1e3;
        assert!(
            knee_section.contains(&format!("{outer:.3} mm")),
            "{name}: outer radius {outer:.3} mm"
        );
        assert!(knee_section.contains(&format!("knee_cam_profile_{name}.svg")));
    }
    let table = &html[checks..];
    let row_of = |leg: &str, kind: &str, id: &str| -> &str {
        let head = format!("<td>{leg} knee</td><td>{kind}</td><td><code>{id}</code>");
        let start = table
            .find(&head)
            .unwrap_or_else(|| panic!("no row {leg} knee {kind} {id}"));
        &table[start..start + table[start..].find("</tr>").unwrap()]
    };
    // A count check at its limit of 0 has no margin (null in the JSON, "-" in the table).
    let margin = |c: &serde_json::Value| match c["margin"].as_f64() {
        Some(m) => format!("<td class=\"num\">{:+.1} %</td>", 100.0 * m),
        None => "<td class=\"num\">-</td>".to_string(),
    };
    let mut rows = 0;
    for leg in cam["knee_cam"]["legs"].as_array().unwrap() {
        let name = leg["leg"].as_str().unwrap();
        for c in leg["checks"].as_array().unwrap() {
            let row = row_of(name, "kinematic", c["id"].as_str().unwrap());
            assert!(row.contains(&margin(c)), "{row}");
            rows += 1;
        }
    }
    let strength = read("strength.json");
    for (name, report) in strength["knee"].as_object().unwrap() {
        for c in report["checks"].as_array().unwrap() {
            let row = row_of(name, "strength", c["id"].as_str().unwrap());
            assert!(row.contains(&margin(c)), "{row}");
            rows += 1;
        }
    }
    assert!(rows >= 20, "{rows}");
    // The step-length study shows both knees and the knee-flexed step length of every variant as
    // step_length.json's `knee` says, with the thigh the formula reads.
    let step = at("step-length");
    let section = &html[step..at("drawings")];
    let cell = |x: f64, decimals: usize| format!("<td class=\"num\">{x:.decimals$}</td>");
    let study = read("step_length.json");
    let knee = &study["knee"];
    let thigh_mm = knee["thigh_length_m"].as_f64().unwrap() * 1e3;
    assert!(
        section.contains(&format!("{thigh_mm:.3} mm")),
        "thigh {thigh_mm:.3} mm"
    );
    assert!(section.contains("kinematic step length, knees flexed, raw (mm)"));
    let variants = study["variants"].as_array().unwrap();
    assert_eq!(variants.len(), 5);
    for v in variants {
        let k = &v["knee"];
        for field in [
            "step_length_knee_flexed_raw_m",
            "step_length_knee_flexed_aligned_m",
        ] {
            let mm = k[field].as_f64().unwrap() * 1e3;
            assert!(section.contains(&cell(mm, 3)), "{field} {mm:.3} mm");
        }
        for leg in k["legs"].as_array().unwrap() {
            for field in ["knee_range_deg", "knee_at_heel_strike_deg"] {
                let deg = leg[field].as_f64().unwrap();
                assert!(section.contains(&cell(deg, 2)), "{field} {deg:.2} deg");
            }
        }
    }
}

/// Issue 25 item 9: the report showed three step lengths and three leg lengths with no word on which was
/// which. Each is named after its definition, and where two meanings are shown side by side a "why"
/// row explains the difference, with the numbers of the JSON files.
#[test]
fn the_report_explains_the_figures_with_two_meanings() {
    let out = shared_run();
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let read = |name: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(out.join(name)).unwrap()).unwrap()
    };
    let dynamics = read("dynamics/dynamics.json");
    let study = read("step_length.json");
    let mm = |v: &serde_json::Value| format!("{:.3} mm", v.as_f64().unwrap() * 1e3);
    let f = &dynamics["figures"];
    let simulated = mm(&f["step_length_m"]);
    let kinematic = mm(&study["design_step_length_m"]);
    assert!(html.contains("simulated step length at heel strike"));
    assert!(html.contains("simulated stride length"));
    assert!(html.contains("kinematic step length, locked knee"));
    let why = |label: &str| -> &str {
        let at = html
            .find(&format!("{label}</td>"))
            .unwrap_or_else(|| panic!("no row {label:?}"));
        &html[at..at + html[at..].find("</tr>").unwrap()]
    };
    let steps = why("why the step lengths differ");
    assert!(
        steps.contains(&kinematic) && steps.contains(&simulated),
        "{steps}"
    );
    let legs = why("why the leg lengths differ");
    assert!(legs.contains(&mm(&study["leg_length_m"])), "{legs}");
    assert!(legs.contains(&mm(&dynamics["leg_length_m"])), "{legs}");
    assert!(
        legs.contains(&mm(&dynamics["leg_length_on_footplate_m"])),
        "{legs}"
    );
    let stride = why("why the stride is not twice the step");
    assert!(stride.contains(&mm(&f["stride_length_m"])), "{stride}");
    let twice = format!("{:.3} mm", 2e3 * f["step_length_m"].as_f64().unwrap());
    assert!(stride.contains(&twice), "{stride}");
    assert!(html.contains("leg length L of the kinematic step length"));
}

/// Issue 25 item 11: the README's pictures were stale (its report showed 10 failed checks and another
/// hash while the run showed 8). Its report caption names the hash and the verdict of today's run of
/// the reference design, and its hip-trajectory chart is byte for byte the one `gaitcam run` writes for
/// the built-in design.
#[test]
fn the_readme_pictures_are_of_todays_run() {
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    let html = std::fs::read_to_string(shared_run().join("report.html")).unwrap();
    let between = |text: &str, start: &str, end: &str| {
        let i = text.find(start).unwrap_or_else(|| panic!("no {start:?}")) + start.len();
        text[i..][..text[i..].find(end).unwrap()].to_string()
    };
    let hash = between(&html, "<tr><td>content hash</td><td><code>", "</code>");
    let headline = between(&html, "<p class=\"big\">", "</p>");
    let caption = between(&readme, "*The first screen of `report.html`", "*");
    assert!(
        caption.contains(&format!("content hash\n`{hash}`"))
            || caption.contains(&format!("content hash `{hash}`")),
        "README's report caption names another hash than today's {hash}: {caption}"
    );
    assert!(
        caption.contains(&format!("verdict \"{headline}\"")),
        "README's report caption gives another verdict than today's {headline:?}: {caption}; \
         render the picture anew (GAITCAM_REPORT_PNG) and mend the caption"
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("builtin");
    let r = gaitcam(&["run", "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        std::fs::read(out.join("hip_trajectory.svg")).unwrap()
            == std::fs::read(repo().join("docs/images/hip_trajectory.svg")).unwrap(),
        "docs/images/hip_trajectory.svg is not the chart `gaitcam run` writes today: copy it from the run"
    );
}
