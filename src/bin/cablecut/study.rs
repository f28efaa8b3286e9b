//! `cablecut workspace` and `cablecut check`: design studies of a scenario without a full
//! output set.

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use cablecut::model::cutting::MATERIALS;
use cablecut::model::math::Vec2;
use cablecut::model::pathcheck::{PathCheck, check_path};
use cablecut::model::scenario::{EnergyLevel, EnergySpec};
use cablecut::model::workspace::{PointResult, StaticCut, grid};
use cablecut::model::{Params, Scenario};
use clap::Args;
use rayon::prelude::*;
use serde::Serialize;

use super::{Failure, energy_warning, fixed, load, maps, secs};

#[derive(Args, Debug)]
pub struct WorkspaceArgs {
    /// Scenario TOML file; without it the paper's Section 3.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// Grid points per axis (2 to 2001) over the anchors' bounding box.
    #[arg(long, value_name = "N", default_value_t = 101)]
    grid: usize,
    /// Platform angle φ (deg); default the path's start angle, trajectory.phi_start_deg.
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    phi: Option<f64>,
}

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// Scenario TOML file; without it the paper's Section 3. Its material is replaced by
    /// each of Table 1's in turn.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Output directory for check.json (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
}

fn run_error(e: impl std::fmt::Display) -> Failure {
    Failure::Run(e.to_string())
}

fn write(path: &Path, text: &str) -> Result<(), Failure> {
    fs::write(path, text).map_err(|e| Failure::Run(format!("cannot write {}: {e}", path.display())))
}

fn create(dir: &Path) -> Result<(), Failure> {
    fs::create_dir_all(dir).map_err(|e| Failure::Run(format!("cannot write {}: {e}", dir.display())))
}

/// Dispatches on the wire count (4 to 8, as `load` guarantees).
macro_rules! per_wires {
    ($n:expr, $f:ident, $($arg:expr),*) => {
        match $n {
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            8 => $f::<8>($($arg),*),
            n => unreachable!("load() refuses {n} wires"),
        }
    };
}

// ------------------------------------------------------------------------------ workspace

/// The map: its points and what the figure needs.
struct Map {
    points: Vec<PointResult>,
    overlay: maps::Overlay,
    cut_force: f64,
    seconds: f64,
    /// The least capacity along the cut W3 → W4 on the map (at the map's φ).
    cut_line_least: (f64, Vec2),
}

pub fn workspace(args: &WorkspaceArgs) -> Result<(), Failure> {
    if !(2..=2001).contains(&args.grid) {
        return Err(Failure::Input(format!("--grid must be 2 to 2001 points per axis, got {}", args.grid)));
    }
    if let Some(phi) = args.phi
        && !phi.is_finite()
    {
        return Err(Failure::Input(format!("--phi must be finite, got {phi}")));
    }
    let scenario = load(args.scenario.as_deref(), None)?;
    if let Some(w) = energy_warning(&scenario) {
        eprintln!("warning: {w}");
    }
    let phi_deg = args.phi.unwrap_or(scenario.trajectory.phi_start_deg.deg());
    let map = per_wires!(scenario.wires(), map, &scenario, phi_deg, args.grid)?;
    create(&args.out)?;
    let csv = args.out.join("workspace.csv");
    write(&csv, &maps::csv(&map.points))?;
    let svg = args.out.join("workspace.svg");
    maps::svg(&map.points, &map.overlay, &svg)
        .map_err(|e| Failure::Run(format!("cannot write {}: {e}", svg.display())))?;
    let n = map.points.len();
    let regular = map.points.iter().filter(|p| p.regular).count();
    let feasible = map.points.iter().filter(|p| p.feasible).count();
    let some = map.points.iter().filter(|p| p.capacity.range.is_some()).count();
    let top = map.points.iter().map(|p| p.capacity.capacity()).fold(0.0, f64::max);
    println!(
        "workspace: {} wires, {}×{} tool-tip positions over the anchors' frame, φ = {} °, {} s with {} threads ({:.2} M points/s)",
        map.overlay.anchors.len(),
        args.grid,
        args.grid,
        phi_deg,
        fixed(map.seconds, 3),
        rayon::current_num_threads(),
        n as f64 / map.seconds / 1e6
    );
    println!(
        "cut:       {} at u_t = {} J/mm³{}: F_c = {} N, direction W1 → W2, no inertia{}",
        scenario.material.name,
        scenario.specific_energy().map_err(|e| Failure::Input(e.to_string()))? / 1e9,
        if scenario.material.dull_tool { " × 1.25 (dull tool)" } else { "" },
        fixed(map.cut_force, 1),
        if scenario.limits.motor_torque_max.is_some() {
            format!("; tensions within [{}, {}] N", scenario.limits.tension_min, scenario.limits.tension_max)
                + &motor_note(&scenario, "at rest, τ_max,i = T_max/r_p")
        } else {
            String::new()
        }
    );
    println!(
        "feasible:  at s = 1 at {feasible} of {n} points ({} %); some s ≥ 0 at {some}; singular or zero-length at {}",
        fixed(100.0 * feasible as f64 / n as f64, 1),
        n - regular
    );
    let (least, at) = map.cut_line_least;
    println!(
        "capacity:  largest {}; least along the cut W3 → W4 {} at ({}, {}) m",
        fixed(top, 3),
        fixed(least, 3),
        fixed(at.x, 3),
        fixed(at.y, 3)
    );
    println!("wrote:\n  {}\n  {}", csv.display(), svg.display());
    Ok(())
}

fn map<const N: usize>(scenario: &Scenario, phi_deg: f64, n: usize) -> Result<Map, Failure> {
    let params: Params<N> = scenario.params().map_err(|e| Failure::Input(e.to_string()))?;
    let u_t = scenario.specific_energy().map_err(|e| Failure::Input(e.to_string()))?;
    let cut = StaticCut::new(&params, phi_deg.to_radians(), u_t);
    let tips = grid(&params.machine, n);
    let start = Instant::now();
    let points: Vec<PointResult> = tips.par_iter().map(|&tip| cut.evaluate(tip)).collect();
    let seconds = start.elapsed().as_secs_f64().max(1e-9);
    let pts = params.contact.workpiece().points();
    let wp = params.contact.workpiece();
    let along = (0..=200).map(|k| pts.w3 + (pts.w4 - pts.w3) * (k as f64 / 200.0));
    let cut_line_least = along
        .map(|tip| (cut.evaluate(tip).capacity.capacity(), tip))
        .fold((f64::INFINITY, Vec2::zeros()), |a, b| if b.0 < a.0 { b } else { a });
    let xy = |v: Vec2| [v.x, v.y];
    let overlay = maps::Overlay {
        title: format!(
            "Cutting capacity s* (cut {} at F_c = {:.0} N, φ = {phi_deg}°)",
            scenario.material.name, cut.cut_force
        ),
        anchors: params.machine.anchors.iter().map(|a| xy(*a)).collect(),
        w: [xy(wp.w1), xy(wp.w2), xy(pts.w3), xy(pts.w4), xy(pts.w5), xy(pts.w6)],
        n,
    };
    Ok(Map { points, overlay, cut_force: cut.cut_force, seconds, cut_line_least })
}

// ---------------------------------------------------------------------------------- check

/// One row of check.json: one material, energy level and tool state. Times in s, positions
/// in m.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CheckRow {
    pub material: String,
    pub level: String,
    pub dull_tool: bool,
    pub specific_energy_j_per_mm3: f64,
    pub cut_force_n: f64,
    pub feasible: bool,
    pub infeasible_samples: usize,
    pub first_infeasible_s: Option<f64>,
    /// Least capacity s* over the cutting samples; `null` when the tool never cuts.
    pub least_capacity: Option<f64>,
    pub least_capacity_time_s: Option<f64>,
    pub least_capacity_tip_m: Option<[f64; 2]>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
struct CheckReport {
    wires: usize,
    samples: usize,
    cut_samples: usize,
    tension_min_n: f64,
    tension_max_n: f64,
    /// `limits.motor_torque_max` (N·m), `null` without.
    motor_torque_max_nm: Option<f64>,
    rows: Vec<CheckRow>,
}

/// "; motors T_max = … N·m (…)" where the scenario bounds the motors' torque, else "".
fn motor_note(scenario: &Scenario, how: &str) -> String {
    scenario.limits.motor_torque_max.map_or(String::new(), |t| format!(" and the motors' T_max = {t} N·m ({how})"))
}

pub fn check(args: &CheckArgs) -> Result<(), Failure> {
    let scenario = load(args.scenario.as_deref(), None)?;
    let start = Instant::now();
    let (rows, samples, cut_samples) = per_wires!(scenario.wires(), check_all, &scenario)?;
    let seconds = start.elapsed().as_secs_f64();
    println!(
        "check: {} wires, {samples} samples (t = {} … {} s), tensions within [{}, {}] N{}; {} cases in {} s",
        scenario.wires(),
        secs(scenario.simulation.sample_times().next().unwrap_or(0.0)),
        secs(scenario.simulation.end_time),
        scenario.limits.tension_min,
        scenario.limits.tension_max,
        motor_note(&scenario, "τ_max,i = (T_max − c_m β̇ − I_p β̈)/r_p at each sample"),
        rows.len(),
        fixed(seconds, 3)
    );
    println!(
        "{:<17} {:<4} {:<5} {:>8} {:>9} {:<9} {:>9} {:>8} {:>17} {:>10}",
        "material", "u_t", "tool", "J/mm³", "F_c (N)", "feasible", "capacity", "at t (s)", "tip (m)", "first bad"
    );
    for r in &rows {
        let tip = r.least_capacity_tip_m.map_or("–".into(), |p| format!("({}, {})", fixed(p[0], 3), fixed(p[1], 3)));
        println!(
            "{:<17} {:<4} {:<5} {:>8} {:>9} {:<9} {:>9} {:>8} {:>17} {:>10}",
            r.material,
            r.level,
            if r.dull_tool { "dull" } else { "sharp" },
            fixed(r.specific_energy_j_per_mm3, 3),
            fixed(r.cut_force_n, 1),
            if r.feasible { "yes" } else { "NO" },
            r.least_capacity.map_or("–".into(), |c| fixed(c, 3)),
            r.least_capacity_time_s.map_or("–".into(), secs),
            tip,
            r.first_infeasible_s.map_or("–".into(), |t| format!("{} s", secs(t))),
        );
    }
    let ok = rows.iter().filter(|r| r.feasible).count();
    println!("{ok} of {} feasible; capacity = how many times the cut's force the path could take", rows.len());
    let report = CheckReport {
        wires: scenario.wires(),
        samples,
        cut_samples,
        tension_min_n: scenario.limits.tension_min,
        tension_max_n: scenario.limits.tension_max,
        motor_torque_max_nm: scenario.limits.motor_torque_max,
        rows,
    };
    create(&args.out)?;
    let json = args.out.join("check.json");
    write(&json, &(serde_json::to_string_pretty(&report).map_err(run_error)? + "\n"))?;
    println!("wrote:\n  {}", json.display());
    Ok(())
}

/// The scenario with its material replaced: Table 1's `key` at `level`, sharp or dull.
pub fn with_material(scenario: &Scenario, key: &str, level: EnergyLevel, dull: bool) -> Scenario {
    let mut s = scenario.clone();
    s.material.name = key.to_string();
    s.material.specific_energy = EnergySpec::Level(level);
    s.material.dull_tool = dull;
    s
}

type Checked = (Vec<CheckRow>, usize, usize);

fn check_all<const N: usize>(scenario: &Scenario) -> Result<Checked, Failure> {
    let cases: Vec<(&str, EnergyLevel, bool)> = MATERIALS
        .iter()
        .flat_map(|m| {
            [EnergyLevel::Min, EnergyLevel::Max]
                .into_iter()
                .flat_map(move |l| [false, true].into_iter().map(move |d| (m.key, l, d)))
        })
        .collect();
    let results: Vec<Result<(CheckRow, PathCheck), Failure>> = cases
        .par_iter()
        .map(|&(key, level, dull)| {
            let s = with_material(scenario, key, level, dull);
            let params: Params<N> = s.params().map_err(|e| Failure::Input(e.to_string()))?;
            let u = s.specific_energy().map_err(|e| Failure::Input(e.to_string()))?;
            let wp = params.contact.workpiece();
            let cut_force = params.contact.cutting().cutting_force(wp.depth, u);
            let c = check_path(&params, s.simulation.sample_times(), u).map_err(run_error)?;
            let cuts = c.cut_samples > 0;
            let row = CheckRow {
                material: key.to_string(),
                level: if level == EnergyLevel::Min { "min" } else { "max" }.into(),
                dull_tool: dull,
                specific_energy_j_per_mm3: params.contact.cutting().effective_energy(u) / 1e9,
                cut_force_n: cut_force,
                feasible: c.feasible,
                infeasible_samples: c.infeasible_samples,
                first_infeasible_s: c.first_infeasible,
                least_capacity: cuts.then_some(c.least_capacity),
                least_capacity_time_s: cuts.then_some(c.least_time),
                least_capacity_tip_m: cuts.then_some([c.least_tip.x, c.least_tip.y]),
            };
            Ok((row, c))
        })
        .collect();
    let mut rows = Vec::new();
    let (mut samples, mut cut_samples) = (0, 0);
    for r in results {
        let (row, c) = r?;
        samples = c.samples;
        cut_samples = c.cut_samples;
        rows.push(row);
    }
    Ok((rows, samples, cut_samples))
}
