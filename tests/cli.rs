//! End-to-end tests of the `cablecut` binary: the paper's run, its outputs, and its errors.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_cablecut");

const FIGURES: [&str; 6] = [
    "fig6a_tool_tip.svg",
    "fig6b_platform.svg",
    "fig6c_configuration.svg",
    "fig7a_tensions.svg",
    "fig7b_torques.svg",
    "fig8_depth_error_frequency.svg",
];

/// The stiffness, modes, deflection and cut-wrench columns, after the per-wire and cut ones.
const STIFFNESS_COLUMNS: [&str; 18] = [
    "stiffness_xx_n_per_m",
    "stiffness_xy_n_per_m",
    "stiffness_xphi_n_per_rad",
    "stiffness_yy_n_per_m",
    "stiffness_yphi_n_per_rad",
    "stiffness_phiphi_nm_per_rad",
    "mode_1_hz",
    "mode_2_hz",
    "mode_3_hz",
    "tool_deflection_x_m",
    "tool_deflection_y_m",
    "depth_error_m",
    "cut_wrench_fx_n",
    "cut_wrench_fy_n",
    "cut_wrench_mz_nm",
    "unbalanced_fx_n",
    "unbalanced_fy_n",
    "unbalanced_mz_nm",
];

/// A fresh directory under target/ for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli").join(name);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("create the scratch directory");
    dir
}

fn simulate(args: &[&str]) -> Output {
    Command::new(BIN).arg("simulate").args(args).output().expect("run the cablecut binary")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Runs with a scenario file holding `toml`, output into the same scratch directory.
fn simulate_file(name: &str, toml: &str, extra: &[&str]) -> (Output, PathBuf) {
    let dir = scratch(name);
    let file = dir.join("scenario.toml");
    fs::write(&file, toml).expect("write the scenario");
    let out = dir.join("out");
    let mut args = vec!["--scenario", file.to_str().unwrap(), "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    (simulate(&args), out)
}

fn summary(out: &Path) -> Value {
    serde_json::from_str(&fs::read_to_string(out.join("summary.json")).expect("summary.json")).expect("valid JSON")
}

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} is not a number: {}", v[key]))
}

/// Header and rows of the CSV, checking every row has the header's column count.
fn csv(out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let body = fs::read_to_string(out.join("timeseries.csv")).expect("timeseries.csv");
    let mut lines = body.lines();
    let header: Vec<String> = lines.next().expect("a header").split(',').map(String::from).collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap_or_else(|_| panic!("not a number: {c:?}"))).collect())
        .collect();
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), header.len(), "row {k} has {} columns, the header {}", r.len(), header.len());
    }
    (header, rows)
}

#[test]
fn default_run_reproduces_section_3() {
    let out = scratch("default").join("out");
    let run = simulate(&["--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "exit {:?}\nstderr: {}", run.status, text(&run.stderr));
    let stdout = text(&run.stdout);
    assert!(stdout.contains("1001 samples") && stdout.contains("recommended rope"), "stdout: {stdout}");

    for name in ["timeseries.csv", "summary.json"].iter().chain(FIGURES.iter()) {
        assert!(out.join(name).is_file(), "{name} missing");
    }

    let (header, rows) = csv(&out);
    assert_eq!(rows.len(), 1001, "1001 samples over 0…10 s at 0.01 s");
    assert_eq!(header.len(), 6 + 6 * 4 + 8 + STIFFNESS_COLUMNS.len());
    for col in
        ["time_s", "tip_x_m", "platform_phi_rad", "tension_1_n", "tension_4_n", "torque_1_nm", "cut_active", "feasible"]
    {
        assert!(header.iter().any(|h| h == col), "no column {col} in {header:?}");
    }
    assert_eq!(rows[0][0], 0.0);
    assert_eq!(rows[1000][0], 10.0);

    let s = summary(&out);
    let peak = f(&s, "max_tension_n");
    assert!((1.8e4..=2.3e4).contains(&peak), "peak tension {peak} N; the paper reports ≈ 2·10⁴ N");
    // SPEC-NOTES 8: within 0.02 s of the paper's 3.06 s and 6.94 s (plus round-off).
    let (a, b) = (f(&s, "cut_start_s"), f(&s, "cut_end_s"));
    assert!((a - 3.06).abs() <= 0.02 + 1e-9, "cut starts at {a} s");
    assert!((b - 6.94).abs() <= 0.02 + 1e-9, "cut ends at {b} s");
    assert_eq!(s["all_feasible"], Value::Bool(true));
    assert_eq!(s["infeasible_samples"].as_u64(), Some(0));
    let required = f(&s, "required_breaking_strength_n");
    assert!((required - 3.0 * peak).abs() <= 1e-9 * required, "{required} ≠ 3 × {peak}");
    let rope = &s["recommended_wire"];
    assert!(f(rope, "breaking_strength_n") >= required, "recommended rope too weak: {rope}");
    assert_eq!(s["wires"].as_u64(), Some(4));
    assert_eq!(s["samples"].as_u64(), Some(1001));
    assert_eq!(f(&s, "dt_s"), 0.01);
    assert_eq!(f(&s, "specific_energy_j_per_mm3"), 0.4);
    assert!((f(&s, "cut_force_n") - 1600.0).abs() < 1e-9, "F_c = w_c d_ct u_t = 1600 N");
    let (wire, t) = (s["max_tension_wire"].as_u64().unwrap() as usize, f(&s, "max_tension_time_s"));
    let row = rows.iter().find(|r| r[0] == t).expect("the peak's sample");
    let col = header.iter().position(|h| *h == format!("tension_{wire}_n")).unwrap();
    assert_eq!(row[col], peak, "the peak is in the CSV at its wire and time");

    // The CSV's cutting flag agrees with the summary.
    let cut = header.iter().position(|h| h == "cut_active").unwrap();
    let active: Vec<f64> = rows.iter().filter(|r| r[cut] == 1.0).map(|r| r[0]).collect();
    assert_eq!((active.first().copied(), active.last().copied()), (Some(a), Some(b)));

    for name in FIGURES {
        let svg = fs::read_to_string(out.join(name)).expect("read SVG");
        let head = svg.trim_start();
        assert!(head.starts_with("<svg") || head.starts_with("<?xml"), "{name} does not start like SVG");
        assert!(svg.trim_end().ends_with("</svg>"), "{name} is not closed");
        assert!(svg.len() > 5_000 && svg.contains("<polyline"), "{name} has no lines");
    }
}

#[test]
fn default_run_reports_stiffness_modes_and_depth_error() {
    let out = scratch("stiffness").join("out");
    let run = simulate(&["--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "exit {:?}\nstderr: {}", run.status, text(&run.stderr));
    let (header, rows) = csv(&out);
    // Appended after the original columns, so that these keep their positions.
    let first = 6 + 6 * 4 + 8;
    assert_eq!(header[first - 1], "violation_n");
    assert_eq!(&header[first..], STIFFNESS_COLUMNS);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    for (k, r) in rows.iter().enumerate() {
        for name in STIFFNESS_COLUMNS {
            assert!(r[col(name)].is_finite(), "row {k}: {name} = {}", r[col(name)]);
        }
        let (f1, f2, f3) = (r[col("mode_1_hz")], r[col("mode_2_hz")], r[col("mode_3_hz")]);
        assert!(0.0 < f1 && f1 <= f2 && f2 <= f3, "row {k}: frequencies {f1}, {f2}, {f3} Hz");
    }

    let s = summary(&out);
    let (time, cut) = (col("time_s"), col("cut_active"));
    // The lowest frequency is the mode_1 column's minimum, at its first sample.
    let (low, low_t) = (f(&s, "min_natural_frequency_hz"), f(&s, "min_natural_frequency_time_s"));
    let f1 = col("mode_1_hz");
    let min_row = rows.iter().fold(&rows[0], |m, r| if r[f1] < m[f1] { r } else { m });
    assert_eq!((low, low_t), (min_row[f1], min_row[time]));
    let modes = s["modes_at_min_frequency"].as_array().expect("an array of modes");
    assert_eq!(modes.len(), 3);
    for (k, m) in modes.iter().enumerate() {
        let name = format!("mode_{}_hz", k + 1);
        assert_eq!(f(m, "frequency_hz"), min_row[col(&name)], "{name} at the lowest frequency");
        for key in ["x_m_per_sqrt_kg", "y_m_per_sqrt_kg", "phi_rad_per_sqrt_kg_m"] {
            assert!(f(m, key).is_finite(), "mode {}: {key}", k + 1);
        }
    }
    assert_eq!(s["unstable_samples"].as_u64(), Some(0));
    // The largest |depth error| is the CSV's over the cutting rows, and zero outside the cut.
    let e = col("depth_error_m");
    let active: Vec<&Vec<f64>> = rows.iter().filter(|r| r[cut] == 1.0).collect();
    let worst = active.iter().fold(active[0], |m, r| if r[e].abs() > m[e].abs() { r } else { m });
    assert_eq!(f(&s, "max_abs_depth_error_m"), worst[e].abs());
    assert_eq!(f(&s, "max_abs_depth_error_signed_m"), worst[e]);
    assert_eq!(f(&s, "max_abs_depth_error_time_s"), worst[time]);
    for r in rows.iter().filter(|r| r[cut] == 0.0) {
        assert_eq!(r[e], 0.0, "t = {} s: no cut, no deflection", r[time]);
        assert_eq!(r[col("cut_wrench_fx_n")], 0.0, "t = {} s: no cut, no wrench", r[time]);
    }
    // The cut's force is F_c = 1600 N along the surface plus F_t across it: |(fx, fy)| =
    // √(F_c² + F_t²) while cutting.
    let (fc, ft) = (f(&s, "cut_force_n"), f(&s, "thrust_force_n"));
    for r in &active {
        let norm = r[col("cut_wrench_fx_n")].hypot(r[col("cut_wrench_fy_n")]);
        assert!((norm - fc.hypot(ft)).abs() <= 1e-9 * norm, "t = {} s: |f_cut| = {norm} N", r[time]);
    }

    // The paper's run (3/8 in 7x19 galvanized rope): lowest mode 59.9 Hz at the end of the
    // run, largest depth error +2.72 mm, more than the 1 mm depth of cut.
    let ea = f(&s, "axial_rigidity_n");
    assert!((ea - 4.468e6).abs() < 1e3, "E·A = {ea} N");
    assert!((low - 59.9).abs() < 0.05, "lowest natural frequency {low} Hz");
    assert!((low_t - 9.99).abs() < 1e-9, "at t = {low_t} s");
    let err = f(&s, "max_abs_depth_error_signed_m");
    assert!((err - 2.72e-3).abs() < 0.005e-3, "largest depth error {err} m");
    assert!((f(&s, "max_abs_depth_error_time_s") - 6.78).abs() < 1e-9);

    let stdout = text(&run.stdout);
    assert!(stdout.contains("lowest natural frequency 59.9 Hz at t = 9.99 s"), "stdout: {stdout}");
    assert!(stdout.contains("largest |depth error| while cutting +2.722 mm at t = 6.78 s"), "stdout: {stdout}");
    let svg = fs::read_to_string(out.join("fig8_depth_error_frequency.svg")).expect("Figure 8");
    assert!(svg.contains("depth error (mm)") && svg.contains("59.9 Hz at t = 9.99 s"), "Figure 8's labels");
}

#[test]
fn scenario_axial_rigidity_reaches_the_summary() {
    // A quarter of the paper's E·A: the elastic term dominates K, so the frequencies drop
    // by about half, and the deflection grows.
    let (run, out) = simulate_file("axial-rigidity", "[wire]\naxial_rigidity = 1.117e6\n", &["--dt", "0.05"]);
    assert!(run.status.success(), "stderr: {}", text(&run.stderr));
    let s = summary(&out);
    assert_eq!(f(&s, "axial_rigidity_n"), 1.117e6);
    let low = f(&s, "min_natural_frequency_hz");
    assert!((25.0..45.0).contains(&low), "lowest natural frequency {low} Hz with E·A / 4");
    assert!(f(&s, "max_abs_depth_error_m") > 2.72e-3, "a softer rope deflects more");
}

#[test]
fn invalid_field_exits_2_and_names_it() {
    let (run, out) = simulate_file("invalid", "[platform]\nmass = -1\n", &[]);
    assert_eq!(run.status.code(), Some(2));
    assert!(text(&run.stderr).contains("platform.mass"), "stderr: {}", text(&run.stderr));
    assert!(!out.join("summary.json").exists());
}

#[test]
fn unknown_field_exits_2() {
    let (run, _) = simulate_file("unknown", "[platform]\nmas = 2\n", &[]);
    assert_eq!(run.status.code(), Some(2));
    assert!(text(&run.stderr).contains("mas"), "stderr: {}", text(&run.stderr));
}

#[test]
fn six_wires_run() {
    let six = "[machine]\n\
        anchors = [[-1.0, -0.75], [1.0, -0.75], [1.0, 0.75], [-1.0, 0.75], [0.0, -0.75], [0.0, 0.75]]\n\
        attachment_angles_deg = [225, 315, 45, 135, 270, 90]\n";
    let (run, out) = simulate_file("six", six, &[]);
    assert!(run.status.success(), "stderr: {}", text(&run.stderr));
    let (header, rows) = csv(&out);
    assert_eq!(rows.len(), 1001);
    assert_eq!(header.len(), 6 + 6 * 6 + 8 + STIFFNESS_COLUMNS.len());
    assert!(header.iter().any(|h| h == "tension_6_n"));
    assert_eq!(&header[header.len() - STIFFNESS_COLUMNS.len()..], STIFFNESS_COLUMNS);
    let s = summary(&out);
    assert_eq!(s["wires"].as_u64(), Some(6));
    assert!(f(&s, "max_tension_n") > 0.0);
}

#[test]
fn dt_flag_overrides_the_scenario() {
    let (run, out) = simulate_file("dt", "[simulation]\ndt = 0.01\n", &["--dt", "0.02"]);
    assert!(run.status.success(), "stderr: {}", text(&run.stderr));
    assert_eq!(csv(&out).1.len(), 501);
    assert_eq!(f(&summary(&out), "dt_s"), 0.02);
    let bad = simulate(&["--dt", "-1", "--out", scratch("dt-bad").to_str().unwrap()]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad.stderr).contains("simulation.dt"));
}

#[test]
fn dt_past_the_end_time_exits_2() {
    // The paper's end time is 10 s: Δt = 100 s would leave the single sample t = 0.
    let out = scratch("dt-past-end").join("out");
    let run = simulate(&["--dt", "100", "--out", out.to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(2), "stderr: {}", text(&run.stderr));
    let err = text(&run.stderr);
    assert!(err.contains("invalid parameter simulation.dt") && err.contains("--dt"), "stderr: {err}");
    assert!(err.contains("simulation.end_time = 10 s") && err.contains("two samples"), "stderr: {err}");
    assert!(!out.join("summary.json").exists());
}

#[test]
fn unsupported_wire_count_exits_2() {
    // The error of a scenario file with `n` anchors, which must fail with exit code 2.
    let refusal = |name: &str, n: usize| {
        // Anchors on the unit circle, each attachment pointing at its anchor.
        let deg: Vec<f64> = (0..n).map(|i| (i * 360 / n) as f64).collect();
        let anchors: Vec<String> =
            deg.iter().map(|d| d.to_radians()).map(|a| format!("[{}, {}]", a.cos(), a.sin())).collect();
        let angles: Vec<String> = deg.iter().map(f64::to_string).collect();
        let toml =
            format!("[machine]\nanchors = [{}]\nattachment_angles_deg = [{}]\n", anchors.join(", "), angles.join(", "));
        let (run, out) = simulate_file(name, &toml, &[]);
        assert_eq!(run.status.code(), Some(2), "stderr: {}", text(&run.stderr));
        (text(&run.stderr), out.with_file_name("scenario.toml"))
    };
    // In the form of every scenario error, and in the model's words (4 to 12 anchors).
    let (err, file) = refusal("nine", 9);
    let want = format!(
        "error: scenario {}: invalid parameter machine.anchors: needs 4 to 8 anchors in this program \
         (the model supports 4 to 12), got 9\n",
        file.display()
    );
    assert_eq!(err, want);
    let (err, file) = refusal("thirteen", 13);
    let want = format!(
        "error: scenario {}: invalid parameter machine.anchors: needs 4 to 12 anchors, got 13\n",
        file.display()
    );
    assert_eq!(err, want);
}

#[test]
fn dt_flag_is_checked_against_the_file_and_overrides_its_dt() {
    // The file's Δt of 0.01 s exceeds its end time; --dt replaces it before the check.
    let (run, out) = simulate_file("dt-rescue", "[simulation]\nend_time = 0.005\n", &["--dt", "0.001"]);
    assert!(run.status.success(), "stderr: {}", text(&run.stderr));
    assert_eq!(csv(&out).1.len(), 6);
    // A --dt past the file's end time: the file named, and --dt blamed.
    let (run, out) = simulate_file("dt-past-file-end", "[simulation]\nend_time = 0.5\n", &["--dt", "1"]);
    assert_eq!(run.status.code(), Some(2));
    let err = text(&run.stderr);
    let file = out.with_file_name("scenario.toml");
    assert!(
        err.starts_with(&format!("error: scenario {}: invalid parameter simulation.dt: ", file.display())),
        "{err}"
    );
    assert!(
        err.contains("simulation.end_time = 0.5 s") && err.trim_end().ends_with("(simulation.dt from --dt)"),
        "{err}"
    );
    // An error in another field is not blamed on --dt.
    let (run, _) = simulate_file("dt-other-field", "[platform]\nmass = -1\n", &["--dt", "0.1"]);
    assert_eq!(run.status.code(), Some(2));
    let err = text(&run.stderr);
    assert!(err.contains("platform.mass") && !err.contains("--dt"), "{err}");
}

#[test]
fn model_error_exits_1_with_time_and_cause() {
    // All wires along one line through P: Jᵀ has rank 2.
    let collinear = "[machine]\nanchors = [[-1.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]]\nattachment_radius = 0.0\n";
    let (run, _) = simulate_file("singular", collinear, &[]);
    assert_eq!(run.status.code(), Some(1));
    let err = text(&run.stderr);
    assert!(err.contains("t = ") && err.contains("rank"), "stderr: {err}");
}

#[test]
fn out_of_range_specific_energy_warns() {
    let (run, _) = simulate_file("energy", "[material]\nspecific_energy = 0.2\n", &["--dt", "0.1"]);
    assert!(run.status.success(), "stderr: {}", text(&run.stderr));
    assert!(text(&run.stderr).contains("warning") && text(&run.stderr).contains("material.specific_energy"));
}

#[test]
fn table_1_edge_energy_does_not_warn_even_with_a_dull_tool() {
    // Aluminium's maximum, 1.1 J/mm³: in range; the dull-tool factor applies on top of Table 1.
    let toml = "[material]\nspecific_energy = 1.1\ndull_tool = true\n";
    let (run, out) = simulate_file("energy-edge", toml, &["--dt", "0.1"]);
    assert!(run.status.success(), "stderr: {}", text(&run.stderr));
    assert!(!text(&run.stderr).contains("warning"), "stderr: {}", text(&run.stderr));
    assert_eq!(f(&summary(&out), "specific_energy_j_per_mm3"), 1.1);
}

/// With tension_max below the paper's peak the cut is infeasible. By default (bounded) every
/// tension stays within the bounds, the CSV's unbalanced columns say what is left over and the
/// console says so; with `limits.infeasible = "balanced"` the wrench is met and a bound broken.
#[test]
fn infeasible_cut_bounded_by_default_balanced_on_request() {
    for (mode, toml) in [
        ("bounded", "[limits]\ntension_max = 10000\n"),
        ("balanced", "[limits]\ntension_max = 10000\ninfeasible = \"balanced\"\n"),
    ] {
        let (run, out) = simulate_file(&format!("infeasible-{mode}"), toml, &[]);
        assert!(run.status.success(), "stderr: {}", text(&run.stderr));
        let console = text(&run.stdout);
        assert!(console.contains("INFEASIBLE"), "{console}");
        let (header, rows) = csv(&out);
        let col = |name: &str| header.iter().position(|h| h == name).unwrap();
        let tensions: Vec<usize> = (1..=4).map(|i| col(&format!("tension_{i}_n"))).collect();
        let unbalanced = [col("unbalanced_fx_n"), col("unbalanced_fy_n"), col("unbalanced_mz_nm")];
        let feasible = col("feasible");
        let infeasible: Vec<&Vec<f64>> = rows.iter().filter(|r| r[feasible] == 0.0).collect();
        assert!(!infeasible.is_empty());
        let max_tension = infeasible.iter().flat_map(|r| tensions.iter().map(|&c| r[c])).fold(f64::MIN, f64::max);
        let left = infeasible.iter().map(|r| unbalanced.iter().map(|&c| r[c].abs()).sum::<f64>()).fold(0.0, f64::max);
        let s = summary(&out);
        if mode == "bounded" {
            assert!(max_tension <= 10_000.0 * (1.0 + 1e-12), "{max_tension}");
            assert!(left > 0.0);
            assert!(console.contains("tensions held within the bounds leave up to"), "{console}");
            assert_eq!(f(&s, "max_violation_n"), 0.0);
            assert!(f(&s, "max_unbalanced_force_n") > 0.0);
        } else {
            assert!(max_tension > 10_000.0, "{max_tension}");
            assert_eq!(left, 0.0, "the wrench is met");
            assert!(console.contains("break a bound by up to"), "{console}");
            assert!(f(&s, "max_violation_n") > 0.0);
            assert_eq!(f(&s, "max_unbalanced_force_n"), 0.0);
        }
    }
}

/// `limits.objective`: each objective runs, summary.json names it, and max-margin's least
/// margin and min-max's peak tension are no worse than least-norm's.
#[test]
fn tension_objectives() {
    let mut got = Vec::new();
    for obj in ["least-norm", "max-margin", "min-max"] {
        let (run, out) = simulate_file(&format!("objective-{obj}"), &format!("[limits]\nobjective = \"{obj}\"\n"), &[]);
        assert!(run.status.success(), "stderr: {}", text(&run.stderr));
        let console = text(&run.stdout);
        assert_eq!(console.contains(&format!("objective {obj}")), obj != "least-norm", "{console}");
        let s = summary(&out);
        assert_eq!(s["tension_objective"], obj);
        assert_eq!(s["all_feasible"], true);
        got.push((f(&s, "min_margin_n"), f(&s, "max_tension_n")));
    }
    let [(ln_margin, ln_peak), (mm_margin, _), (_, mx_peak)] = got[..] else { unreachable!() };
    assert!(mm_margin > ln_margin + 1.0, "max-margin {mm_margin} vs least-norm {ln_margin}");
    assert!(mx_peak <= ln_peak * (1.0 + 1e-12), "min-max {mx_peak} vs least-norm {ln_peak}");
    let (run, _) = simulate_file("objective-bad", "[limits]\nobjective = \"fastest\"\n", &[]);
    assert!(!run.status.success());
    assert!(text(&run.stderr).contains("objective"), "{}", text(&run.stderr));
}

/// `limits.motor_torque_max`: the summary says where the motor's bound, not the rope's, bound
/// the tensions, and reports the samples it makes infeasible with the first one's time.
#[test]
fn motor_torque_limit_in_the_summary() {
    let (run, out) = simulate_file("motor", "[limits]\nmotor_torque_max = 700.0\n", &[]);
    assert!(run.status.success(), "stderr: {}", text(&run.stderr));
    let s: Value = serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["motor_torque_max_nm"], 700.0);
    assert_eq!(s["all_feasible"], false);
    assert_eq!(s["first_infeasible_s"].as_f64(), Some(5.94));
    assert_eq!(s["min_headroom_bound"], "motor_torque_max");
    let m = &s["motor"];
    assert_eq!(m["binding_samples"], s["infeasible_samples"]);
    assert!((m["least_headroom_torque_nm"].as_f64().unwrap() - 700.0).abs() < 1e-9);
    assert_eq!(m["below_min_samples"], 0);
    let stdout = text(&run.stdout);
    assert!(stdout.contains("motor:    T_max = 700 N·m"), "{stdout}");
    assert!(stdout.contains("to motor_torque_max"), "{stdout}");
    let (header, _) = csv(&out);
    assert!(header.iter().any(|h| h == "motor_bound_4_n") && header.last().unwrap() == "binding_bound");

    let (weak, out) = simulate_file("motor_weak", "[limits]\nmotor_torque_max = 0.05\n", &[]);
    assert!(weak.status.success(), "stderr: {}", text(&weak.stderr));
    let s: Value = serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["first_infeasible_s"].as_f64(), Some(0.0));
    assert_eq!(s["motor"]["below_min_samples"], 1001);
    assert_eq!(s["motor"]["first_below_min_s"].as_f64(), Some(0.0));
    assert!(text(&weak.stdout).contains("MOTOR TOO WEAK at 1001 samples"));

    // A heavy spool on a weak motor: its inertia alone asks for more braking torque than
    // T_max while the platform slows down. Counted from the torques written, per sample.
    let (brake, out) =
        simulate_file("motor_brake", "[limits]\nmotor_torque_max = 20.0\n[spools]\ninertia = 50.0\n", &[]);
    assert!(brake.status.success(), "stderr: {}", text(&brake.stderr));
    let s: Value = serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let (header, rows) = csv(&out);
    let torque: Vec<usize> =
        (1..=4).map(|i| header.iter().position(|h| *h == format!("torque_{i}_nm")).unwrap()).collect();
    let t = header.iter().position(|h| h == "time_s").unwrap();
    let braking: Vec<&Vec<f64>> = rows.iter().filter(|r| torque.iter().any(|&c| r[c] < -20.0)).collect();
    assert!(!braking.is_empty());
    assert_eq!(s["motor"]["braking_samples"].as_u64(), Some(braking.len() as u64));
    assert_eq!(s["motor"]["first_braking_s"].as_f64(), Some(braking[0][t]));
    assert!(text(&brake.stdout).contains(&format!("MOTOR BRAKING BEYOND T_max at {} samples", braking.len())));
    // The paper's spools at 700 N·m never brake beyond it.
    assert_eq!(m["braking_samples"], 0);

    let (bad, _) = simulate_file("motor_bad", "[limits]\nmotor_torque_max = -1.0\n", &[]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad.stderr).contains("limits.motor_torque_max"), "{}", text(&bad.stderr));
}
