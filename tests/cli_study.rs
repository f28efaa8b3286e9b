//! `cablecut workspace` and `cablecut check` end to end: the files they write and what is in
//! them, against the anchors' frame and the feasible solve.

use std::path::PathBuf;
use std::process::Command;

use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_cablecut");

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cablecut-study-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn run(args: &[&str]) -> std::process::Output {
    let out = Command::new(BIN).args(args).output().expect("run cablecut");
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    out
}

#[test]
fn workspace_writes_the_map() {
    let dir = scratch("ws");
    let out = run(&["workspace", "--out", dir.to_str().unwrap(), "--grid", "21"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("21×21 tool-tip positions"), "{stdout}");
    let text = std::fs::read_to_string(dir.join("workspace.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..5], ["tip_x_m", "tip_y_m", "feasible", "margin_n", "capacity"]);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
    assert_eq!(rows.len(), 441);
    // The grid spans the paper's anchors, [-1, 1] × [-0.75, 0.75], row by row.
    assert_eq!((rows[0][0], rows[0][1]), (-1.0, -0.75));
    assert_eq!((rows[440][0], rows[440][1]), (1.0, 0.75));
    assert!((rows[1][0] - -0.9).abs() < 1e-12 && rows[1][1] == -0.75);
    let (mut feasible, mut none) = (0, 0);
    for r in &rows {
        let (f, margin, cap) = (r[col("feasible")], r[col("margin_n")], r[col("capacity")]);
        // The solve at s = 1 and the capacity LP are separate computations; they agree.
        assert_eq!(f == 1.0, cap >= 1.0, "{r:?}");
        // A least-norm solution keeps a wire at τ_min: margin 0 to round-off where feasible.
        assert_eq!(f == 1.0, margin >= -1e-9 * 7e4, "{r:?}");
        feasible += usize::from(f == 1.0);
        none += usize::from(r[col("capacity_min")].is_nan());
        if r[col("rest_feasible")] == 1.0 {
            assert_eq!(r[col("capacity_min")], 0.0);
        }
    }
    assert!(feasible > 100 && none > 20, "feasible {feasible}, none {none}");
    let svg = std::fs::read_to_string(dir.join("workspace.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
    for label in ["A1", "A4", "s = 1 contour", "cut W3 → W4", "path W5 → W6"] {
        assert!(svg.lines().any(|l| l.trim() == label), "no {label:?} in the SVG");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn workspace_rejects_a_bad_grid() {
    let out = Command::new(BIN).args(["workspace", "--grid", "1"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--grid"));
}

#[test]
fn check_writes_a_row_per_material_level_and_tool() {
    let dir = scratch("check");
    let out = run(&["check", "--out", dir.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("7 of 40 feasible"), "{stdout}");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("check.json")).unwrap()).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 40);
    let row = |m: &str, level: &str, dull: bool| {
        rows.iter().find(|r| r["material"] == m && r["level"] == level && r["dull_tool"] == dull).unwrap()
    };
    let al = row("aluminium", "min", false);
    assert_eq!(al["feasible"], true);
    assert!(al["first_infeasible_s"].is_null());
    // The paper's run: 70 kN over a 21.6 kN peak at its last cutting sample.
    assert!((al["least_capacity"].as_f64().unwrap() - 3.2407).abs() < 1e-3);
    assert!((al["least_capacity_time_s"].as_f64().unwrap() - 6.92).abs() < 1e-9);
    let steel = row("steel", "max", true);
    assert_eq!(steel["feasible"], false);
    assert!((steel["first_infeasible_s"].as_f64().unwrap() - 3.08).abs() < 1e-9);
    assert!((steel["cut_force_n"].as_f64().unwrap() - 46500.0).abs() < 1e-6);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A reader that goes away (`cablecut check | head -1`) ends the program by SIGPIPE, as it
/// does any Unix tool, not with a panic on the failed write.
#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_quietly() {
    use std::io::Read;
    use std::os::unix::process::ExitStatusExt;
    use std::process::Stdio;
    let dir = scratch("pipe");
    let mut child = Command::new(BIN)
        .args(["check", "--out", dir.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader leaves before the first line
    let mut stderr = String::new();
    child.stderr.take().unwrap().read_to_string(&mut stderr).unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.signal(), Some(libc::SIGPIPE), "{status:?}, stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// With `limits.motor_torque_max`, `check` says so and its verdicts use the motors' bound:
/// at 450 N·m even aluminium fails (at 3.08 s, where its capacity drops to 0.418).
#[test]
fn check_with_a_motor_torque_limit() {
    let dir = scratch("check-motor");
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("motor.toml");
    std::fs::write(&scenario, "[limits]\nmotor_torque_max = 450.0\n").unwrap();
    let out = run(&["check", "--scenario", scenario.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("and the motors' T_max = 450 N·m"), "{stdout}");
    assert!(stdout.contains("0 of 40 feasible"), "{stdout}");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("check.json")).unwrap()).unwrap();
    assert_eq!(v["motor_torque_max_nm"], 450.0);
    let al = v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["material"] == "aluminium" && r["level"] == "min" && r["dull_tool"] == false)
        .unwrap();
    assert!((al["first_infeasible_s"].as_f64().unwrap() - 3.08).abs() < 1e-9, "{al}");
    assert!((al["least_capacity"].as_f64().unwrap() - 0.418).abs() < 1e-3, "{al}");
    let _ = std::fs::remove_dir_all(&dir);
}
