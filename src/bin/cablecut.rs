//! `cablecut simulate`: runs a scenario (by default the paper's Section 3) along its planned
//! tool path and writes the time series, a JSON summary, the plots of Figures 6 and 7, and
//! Figure 8 (the depth error under the cut and the lowest natural frequency).
//!
//! Exit codes: 0 success, 1 the model failed at some time (or an output could not be
//! written), 2 the command line or the scenario is invalid.

#[path = "cablecut/maps.rs"]
mod maps;
#[path = "cablecut/plots.rs"]
mod plots;
#[path = "cablecut/record.rs"]
mod record;
#[path = "cablecut/study.rs"]
mod study;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use cablecut::model::cutting;
use cablecut::model::math::{Vec2, Wrench, unit};
use cablecut::model::scenario::EnergySpec;
use cablecut::model::stiffness;
use cablecut::model::tensions::MAX_WIRES;
use cablecut::model::{ModelError, Scenario, Simulation};
use clap::{Args, Parser, Subcommand};

use record::{Geometry, Run, Sample, Summary};

/// Planar wire-actuated parallel manipulator machining an oblique cut (Agahi & Notash).
#[derive(Parser, Debug)]
#[command(name = "cablecut", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Simulate a scenario; write timeseries.csv, summary.json and the SVG figures 6–8.
    Simulate(SimulateArgs),
    /// Map the wrench-feasible workspace of the cut and its cutting capacity; write
    /// workspace.csv and workspace.svg.
    Workspace(study::WorkspaceArgs),
    /// Pre-check the path for every material of Table 1 (min and max u_t, sharp and dull);
    /// print a table and write check.json.
    Check(study::CheckArgs),
}

#[derive(Args, Debug)]
struct SimulateArgs {
    /// Scenario TOML file; without it the paper's Section 3 runs.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// Time step Δt (s); overrides simulation.dt.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    dt: Option<f64>,
}

/// A failure, as a message and its exit code.
#[derive(Debug)]
pub(crate) enum Failure {
    /// Bad scenario or arguments: exit 2.
    Input(String),
    /// The model or the output failed: exit 1.
    Run(String),
}

/// The most wires this program runs (the model supports up to [`MAX_WIRES`]): one
/// instantiation of [`run`] per count.
const MAX_WIRES_RUN: usize = 8;

/// The figures written, in order.
const FIGURES: [&str; 6] = [
    "fig6a_tool_tip.svg",
    "fig6b_platform.svg",
    "fig6c_configuration.svg",
    "fig7a_tensions.svg",
    "fig7b_torques.svg",
    "fig8_depth_error_frequency.svg",
];

fn main() -> ExitCode {
    // A closed pipe (`cablecut check | head`) ends the program quietly, as it does any Unix
    // tool: Rust ignores SIGPIPE, and `println!` then panics on the failed write.
    #[cfg(unix)]
    // SAFETY: at the start of main, before any thread exists; SIG_DFL is a valid action.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(args) => simulate(&args),
        Command::Workspace(args) => study::workspace(&args),
        Command::Check(args) => study::check(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Run(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(1)
        }
    }
}

fn simulate(args: &SimulateArgs) -> Result<(), Failure> {
    let scenario = load(args.scenario.as_deref(), args.dt)?;
    if let Some(w) = energy_warning(&scenario) {
        eprintln!("warning: {w}");
    }
    let run = match scenario.wires() {
        4 => run::<4>(&scenario)?,
        5 => run::<5>(&scenario)?,
        6 => run::<6>(&scenario)?,
        7 => run::<7>(&scenario)?,
        8 => run::<8>(&scenario)?,
        n => unreachable!("load() refuses {n} wires: this program runs 4 to {MAX_WIRES_RUN}"),
    };
    let written = write_outputs(&run, &args.out)?;
    print_summary(&run, &Summary::new(&run), &written, args.scenario.is_none());
    Ok(())
}

/// The scenario file (or the paper's), with `--dt` applied, validated once (so that `--dt`
/// overrides the file's simulation.dt before either is checked), with at most
/// [`MAX_WIRES_RUN`] wires.
pub(crate) fn load(file: Option<&Path>, dt: Option<f64>) -> Result<Scenario, Failure> {
    let mut scenario = match file {
        None => Scenario::default(),
        Some(path) => {
            let text = fs::read_to_string(path)
                .map_err(|e| Failure::Input(format!("cannot read scenario {}: {e}", path.display())))?;
            toml::from_str::<Scenario>(&text).map_err(|e| scenario_error(file, &e))?
        }
    };
    if let Some(dt) = dt {
        scenario.simulation.dt = dt;
    }
    scenario.validate().map_err(|e| {
        let from_flag =
            dt.is_some() && matches!(&e, ModelError::InvalidParameter { name, .. } if name == "simulation.dt");
        let from = if from_flag { " (simulation.dt from --dt)" } else { "" };
        scenario_error(file, &format!("{e}{from}"))
    })?;
    let n = scenario.wires();
    if n > MAX_WIRES_RUN {
        let e = ModelError::invalid(
            "machine.anchors",
            format!(
                "needs 4 to {MAX_WIRES_RUN} anchors in this program (the model supports 4 to {MAX_WIRES}), got {n}"
            ),
        );
        return Err(scenario_error(file, &e));
    }
    Ok(scenario)
}

/// A scenario error as the CLI reports every one: `scenario FILE: ` first when it comes from
/// a file.
fn scenario_error(file: Option<&Path>, e: &dyn std::fmt::Display) -> Failure {
    match file {
        Some(path) => Failure::Input(format!("scenario {}: {e}", path.display())),
        None => Failure::Input(e.to_string()),
    }
}

/// A warning when a specific energy given as a value lies outside Table 1's range for the named
/// material (before the dull-tool factor, as [`cutting::Material::energy_in_range`] checks).
pub(crate) fn energy_warning(s: &Scenario) -> Option<String> {
    let EnergySpec::Value(v) = s.material.specific_energy else { return None };
    let m = cutting::material(&s.material.name)?;
    let (lo, hi) = m.range_j_mm3();
    (!m.energy_in_range(v * 1e9)).then(|| {
        format!(
            "material.specific_energy = {v} J/mm³ lies outside Table 1's range for {} ({lo}–{hi} J/mm³)",
            m.name.to_lowercase()
        )
    })
}

/// Runs the planned path with `N` wires.
fn run<const N: usize>(scenario: &Scenario) -> Result<Run, Failure> {
    let input = |e: cablecut::model::ModelError| Failure::Input(e.to_string());
    let params = scenario.params::<N>().map_err(input)?;
    let u_t = scenario.specific_energy().map_err(input)?;
    let wp = params.contact.workpiece();
    let pts = wp.points();
    let xy = |v: Vec2| [v.x, v.y];
    let tool = &params.tool;
    let geometry = Geometry {
        anchors: params.machine.anchors.iter().map(|a| xy(*a)).collect(),
        attachments: (0..N).map(|i| xy(params.machine.attachment(i, 0.0))).collect(),
        tool_mount: xy(unit(tool.mount_angle) * tool.mount_radius),
        tool_tip: xy(tool.tip_offset()),
        w: [xy(wp.w1), xy(wp.w2), xy(pts.w3), xy(pts.w4), xy(pts.w5), xy(pts.w6)],
    };
    let cutting = params.contact.cutting();
    let cut_force = cutting.cutting_force(wp.depth, u_t);
    let thrust_force = cut_force * cutting.thrust_ratio();
    let (safety_factor, family, limits) = (params.safety_factor, params.family, params.limits);
    let motor_torque_max = params.motor_torque_max;
    let (depth_of_cut, axial_rigidity) = (wp.depth, params.axial_rigidity);
    let mut sim = Simulation::new(params);
    let mut samples = Vec::new();
    let mut peak = (f64::NEG_INFINITY, 0, 0.0);
    for t in scenario.simulation.sample_times() {
        let tip = sim.planned_tip(t);
        let step = sim.evaluate(t, &tip, u_t, &Wrench::zeros()).map_err(|e| Failure::Run(e.to_string()))?;
        let analysis = stiffness::analyze(&sim.params, &step)
            .ok_or_else(|| Failure::Run(format!("t = {} s: a wire has zero length, no stiffness", secs(t))))?;
        samples.push(Sample::from_step(&step, &analysis, &limits));
        peak = (step.peak.tension, step.peak.wire, step.peak.time);
        sim.commit(&step);
    }
    Ok(Run {
        wires: N,
        dt: scenario.simulation.dt,
        samples,
        geometry,
        peak,
        safety_factor,
        family,
        tension_limits: (limits.min, limits.max),
        motor_torque_max,
        objective: scenario.limits.objective.name(),
        material: scenario.material.name.clone(),
        specific_energy: u_t,
        dull_tool: scenario.material.dull_tool,
        cut_force,
        thrust_force,
        depth_of_cut,
        axial_rigidity,
    })
}

/// Writes the CSV, the summary and the figures into `dir`; returns the paths written.
fn write_outputs(run: &Run, dir: &Path) -> Result<Vec<PathBuf>, Failure> {
    let io = |what: &Path, e: &dyn std::fmt::Display| Failure::Run(format!("cannot write {}: {e}", what.display()));
    fs::create_dir_all(dir).map_err(|e| io(dir, &e))?;
    let mut written = Vec::new();
    let csv = dir.join("timeseries.csv");
    fs::write(&csv, record::csv(run)).map_err(|e| io(&csv, &e))?;
    written.push(csv);
    let json = dir.join("summary.json");
    let text = serde_json::to_string_pretty(&Summary::new(run)).map_err(|e| io(&json, &e))?;
    fs::write(&json, text + "\n").map_err(|e| io(&json, &e))?;
    written.push(json);
    let draw: [plots::Figure; 6] = [
        plots::tool_tip,
        plots::platform,
        plots::configuration,
        plots::tensions,
        plots::torques,
        plots::depth_error_frequency,
    ];
    for (name, f) in FIGURES.iter().zip(draw) {
        let path = dir.join(name);
        f(run, &path).map_err(|e| io(&path, &e))?;
        written.push(path);
    }
    Ok(written)
}

/// `v` with `d` decimals, without a minus sign on a rounded zero.
pub(crate) fn fixed(v: f64, d: usize) -> String {
    let s = format!("{v:.d$}");
    if s.bytes().all(|c| matches!(c, b'-' | b'0' | b'.')) { s.trim_start_matches('-').to_string() } else { s }
}

/// `v` with `d` decimals and an explicit sign unless it rounds to zero.
fn signed(v: f64, d: usize) -> String {
    let s = fixed(v, d);
    if v > 0.0 && s.bytes().any(|c| matches!(c, b'1'..=b'9')) { format!("+{s}") } else { s }
}

/// A time in s for people: at most 6 decimals, trailing zeros dropped.
pub(crate) fn secs(t: f64) -> String {
    let s = fixed(t, 6);
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

/// The summary's lines on the motors' torque limit T_max: where their bound was tighter than
/// tension_max, where it bound, the least headroom, and any sample a motor cannot hold τ_min.
fn print_motor(t_max: f64, m: &record::MotorOut, s: &Summary) {
    let headroom = match (m.least_headroom_n, m.least_headroom_wire, m.least_headroom_time_s) {
        (Some(h), Some(w), Some(t)) => format!(
            "; least headroom {} N (wire {w} at t = {} s, T = {} N·m)",
            fixed(h, 3),
            secs(t),
            fixed(m.least_headroom_torque_nm.unwrap_or(0.0), 3)
        ),
        _ => String::new(),
    };
    println!(
        "motor:    T_max = {t_max} N·m: its bound is below tension_max at {} of {} samples and binds at {}{headroom}",
        m.limited_samples, s.samples, m.binding_samples
    );
    println!(
        "          lowest motor bound {} N (wire {} at t = {} s)",
        fixed(m.lowest_bound_n, 3),
        m.lowest_bound_wire,
        secs(m.lowest_bound_time_s)
    );
    if let (Some(t), Some(w)) = (m.first_below_min_s, m.first_below_min_wire) {
        println!(
            "          MOTOR TOO WEAK at {} sample{} (first wire {w} at t = {} s): its bound lies below tension_min = {} N, so no tensions exist there (infeasible)",
            m.below_min_samples,
            if m.below_min_samples == 1 { "" } else { "s" },
            secs(t),
            s.tension_min_n
        );
    }
    if let (Some(t), Some(w)) = (m.first_braking_s, m.first_braking_wire) {
        println!(
            "          MOTOR BRAKING BEYOND T_max at {} sample{} (first wire {w} at t = {} s): T < −{t_max} N·m, from the spool's inertia and damping; the solve bounds tensions from above only",
            m.braking_samples,
            if m.braking_samples == 1 { "" } else { "s" },
            secs(t),
        );
    }
}

/// The human summary on stdout.
/// `paper`: this is the paper's scenario, so its reported values are quoted for comparison.
fn print_summary(run: &Run, s: &Summary, written: &[PathBuf], paper: bool) {
    let intervals = record::cut_intervals(&run.samples).len();
    println!(
        "cablecut: {} wires, {} sample{}, t = {} … {} s, Δt = {} s",
        s.wires,
        s.samples,
        if s.samples == 1 { "" } else { "s" },
        secs(s.start_time_s),
        secs(s.end_time_s),
        s.dt_s
    );
    println!(
        "cut:      {} at u_t = {} J/mm³{}: F_c = {} N, F_t = {} N",
        s.material,
        s.specific_energy_j_per_mm3,
        if s.dull_tool { " × 1.25 (dull tool)" } else { "" },
        fixed(s.cut_force_n, 1),
        fixed(s.thrust_force_n, 1)
    );
    match (s.cut_start_s, s.cut_end_s) {
        (Some(a), Some(b)) => println!(
            "          machining from t = {} s to {} s ({} samples{}), peak cut power {} W",
            secs(a),
            secs(b),
            s.cut_samples,
            if intervals == 1 { String::new() } else { format!(" in {intervals} intervals") },
            fixed(s.max_cut_power_w, 1)
        ),
        _ => println!("          the tool never cuts on this path"),
    }
    println!(
        "tension:  peak {} N in wire {} at t = {} s (lowest {} N){}",
        fixed(s.max_tension_n, 1),
        s.max_tension_wire,
        secs(s.max_tension_time_s),
        fixed(s.min_tension_n, 3),
        if s.tension_objective == "least-norm" {
            String::new()
        } else {
            format!("; objective {}", s.tension_objective)
        }
    );
    println!(
        "torque:   peak |T| {} N·m in wire {} at t = {} s",
        fixed(s.max_motor_torque_nm, 2),
        s.max_motor_torque_wire,
        secs(s.max_motor_torque_time_s)
    );
    if s.all_feasible {
        println!(
            "limits:   feasible at every sample within [{}, {}] N{}; min margin {} N (wire {} at t = {} s, to {})",
            s.tension_min_n,
            s.tension_max_n,
            if s.motor.is_some() { " and the motors' torque limit" } else { "" },
            fixed(s.min_margin_n, 3),
            s.min_margin_wire,
            secs(s.min_margin_time_s),
            s.min_margin_bound
        );
    } else {
        let instead = if s.max_violation_n > 0.0 {
            format!("the balanced tensions break a bound by up to {} N", fixed(s.max_violation_n, 3))
        } else {
            format!(
                "tensions held within the bounds leave up to {} N and {} N·m unbalanced",
                fixed(s.max_unbalanced_force_n, 3),
                fixed(s.max_unbalanced_moment_nm, 3)
            )
        };
        println!(
            "limits:   INFEASIBLE at {} of {} samples (first at t = {} s): no tensions within [{}, {}] N{} balance the wrench there; {instead}",
            s.infeasible_samples,
            s.samples,
            s.first_infeasible_s.map_or("?".into(), secs),
            s.tension_min_n,
            s.tension_max_n,
            if s.motor.is_some() { " and the motors' torque limit" } else { "" },
        );
    }
    println!(
        "          least headroom to an upper bound {} N (wire {} at t = {} s), to {}",
        fixed(s.min_headroom_n, 3),
        s.min_headroom_wire,
        secs(s.min_headroom_time_s),
        s.min_headroom_bound
    );
    if let (Some(t_max), Some(m)) = (s.motor_torque_max_nm, &s.motor) {
        print_motor(t_max, m, s);
    }
    println!(
        "wire:     required breaking strength {} N (peak × safety factor {}){}",
        fixed(s.required_breaking_strength_n, 1),
        s.safety_factor,
        if s.all_feasible { "" } else { ", from the tensions returned where infeasible" }
    );
    match (&s.recommended_wire, &s.recommended_wire_message) {
        (Some(r), _) => println!("          recommended rope: {}", r.description),
        (None, Some(m)) => println!("          recommended rope: {m}"),
        (None, None) => {}
    }
    println!(
        "modes:    lowest natural frequency {} Hz at t = {} s (E·A = {} MN, winches locked){}",
        fixed(s.min_natural_frequency_hz, 1),
        secs(s.min_natural_frequency_time_s),
        fixed(s.axial_rigidity_n / 1e6, 3),
        if s.unstable_samples == 0 { String::new() } else { format!("; UNSTABLE at {} samples", s.unstable_samples) }
    );
    let shapes: Vec<String> = s
        .modes_at_min_frequency
        .iter()
        .map(|m| {
            let c = |v: f64| fixed(v, 3);
            format!(
                "{} Hz ({}, {}, {})",
                fixed(m.frequency_hz, 1),
                c(m.x_m_per_sqrt_kg),
                c(m.y_m_per_sqrt_kg),
                c(m.phi_rad_per_sqrt_kg_m)
            )
        })
        .collect();
    println!("          mode shapes there (x, y in m/√kg, φ in rad/(√kg·m)):");
    println!("          {}", shapes.join("; "));
    match (s.max_abs_depth_error_signed_m, s.max_abs_depth_error_time_s) {
        (Some(e), Some(t)) => println!(
            "deflect.: largest |depth error| while cutting {} mm at t = {} s (linear K⁻¹ w_cut, + = shallower; depth of cut {} mm)",
            signed(e * 1e3, 3),
            secs(t),
            fixed(run.depth_of_cut * 1e3, 3).trim_end_matches('0').trim_end_matches('.')
        ),
        _ => println!("deflect.: no cut, no depth error"),
    }
    if paper {
        println!("paper:    peak ≈ 2·10⁴ N, machining 3.06–6.94 s; 3/8 in rope (64.1 kN) for the rounded 6·10⁴ N");
    }
    println!("wrote:");
    for p in written {
        println!("  {}", p.display());
    }
}
