//! Wrench capacity and the workspace map (src/model/capacity.rs, src/model/workspace.rs)
//! against independent derivations: Clarabel as an LP over (τ, s), bisection on the feasible
//! solve, eq. (25) as the simulation computes it, and the paper's run.

#[path = "../benches/common/capacity_lp.rs"]
mod capacity_lp;
mod common;

use cablecut::model::capacity::capacity;
use cablecut::model::math::{Jacobian, Vec2, Wrench};
use cablecut::model::tensions::{TensionLimits, solve};
use cablecut::model::workspace::{StaticCut, contact_direction, grid};
use cablecut::model::{Scenario, Simulation};
use capacity_lp::{Lp, clarabel_capacity};
use common::{PAPER_ENERGY, Rng, capacity_problem as problem, cases};

fn feasible<const N: usize>(j: &Jacobian<N>, w: &Wrench, lim: &TensionLimits) -> bool {
    solve(j, w, lim).unwrap().feasible
}

#[derive(Default, Debug)]
struct Tally {
    cases: usize,
    /// No s ≥ 0 feasible.
    none: usize,
    /// Feasible at rest.
    rest: usize,
    /// Feasible only from some s_lo > 0 on.
    lifted: usize,
    max_rel_diff: f64,
    clarabel_unknown: usize,
    /// The rest verdict differs from the feasible solve's on a borderline problem.
    borderline: usize,
}

/// s is within `tol`·max(1, s) of the oracle's.
fn close(ours: f64, oracle: f64, tol: f64) -> f64 {
    let d = (ours - oracle).abs() / oracle.abs().max(1.0);
    assert!(d <= tol, "{ours} vs Clarabel {oracle}");
    d
}

fn against_clarabel<const N: usize>(seed: u64, count: usize) -> Tally {
    let mut rng = Rng::new(seed);
    let mut t = Tally::default();
    for case in 0..count {
        let (j, w0, w1, lim) = problem::<N>(&mut rng);
        let Ok(ours) = capacity(&j, &w0, &w1, &lim) else { continue };
        t.cases += 1;
        // The rest verdict is the feasible solve's, but for problems on the edge.
        if ours.rest_feasible() != feasible(&j, &w0, &lim) {
            let d = 1e-7 * lim.max;
            let loose = TensionLimits { min: lim.min - d, max: lim.max + d };
            let tight = TensionLimits { min: lim.min + d, max: lim.max - d };
            assert!(
                feasible(&j, &w0, &loose) && !feasible(&j, &w0, &tight),
                "N = {N}, case {case}: rest verdict {ours:?} is not the solve's"
            );
            t.borderline += 1;
        }
        let (top, bottom) =
            (clarabel_capacity(&j, &w0, &w1, &lim, 1.0, 1e-11), clarabel_capacity(&j, &w0, &w1, &lim, -1.0, 1e-11));
        match (top, bottom, ours.range) {
            (Lp::Optimal(hi), Lp::Optimal(lo), Some((a, b))) => {
                let d = close(b, hi, 1e-6).max(close(a, lo, 1e-6));
                t.max_rel_diff = t.max_rel_diff.max(d);
                if a == 0.0 { t.rest += 1 } else { t.lifted += 1 }
            }
            (Lp::Infeasible, _, None) => t.none += 1,
            (Lp::Unknown(_), _, _) | (_, Lp::Unknown(_), _) => t.clarabel_unknown += 1,
            (top, bottom, range) => {
                panic!("N = {N}, case {case}: Clarabel max {top:?}, min {bottom:?}; ours {range:?}")
            }
        }
    }
    eprintln!("N = {N}: {t:?}");
    assert!(t.rest * 5 >= t.cases, "too few rest-feasible cases to mean anything: {t:?}");
    assert!(t.none > 0 && t.lifted > 0, "a kind of case is missing: {t:?}");
    assert!(t.clarabel_unknown * 50 <= t.cases, "Clarabel failed too often: {t:?}");
    assert!(t.borderline * 100 <= t.cases, "too many borderline rest verdicts: {t:?}");
    t
}

#[test]
fn capacity_matches_clarabel_n4() {
    against_clarabel::<4>(41, cases(300, 3000));
}

#[test]
fn capacity_matches_clarabel_n6() {
    against_clarabel::<6>(61, cases(300, 3000));
}

#[test]
fn capacity_matches_clarabel_n8() {
    against_clarabel::<8>(81, cases(150, 1500));
}

/// Feasible at every s in [s_lo, s*] (s_lo = 0 where the rest wrench is feasible: then at
/// every s below the capacity), infeasible just outside; nowhere when there is no range.
fn monotone<const N: usize>(seed: u64) {
    let mut rng = Rng::new(seed);
    let (mut rest, mut lifted) = (0, 0);
    for _ in 0..cases(200, 1000) {
        let (j, w0, w1, lim) = problem::<N>(&mut rng);
        let Ok(c) = capacity(&j, &w0, &w1, &lim) else { continue };
        let Some((lo, hi)) = c.range else {
            for s in [0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 16.0] {
                assert!(!feasible(&j, &(w0 + w1 * s), &lim), "N = {N}: feasible at s = {s}, capacity says none");
            }
            continue;
        };
        assert!(hi.is_finite() && lo <= hi);
        for k in 0..=20 {
            let s = lo + (hi - lo) * k as f64 / 20.0;
            let s = s.clamp(lo * (1.0 + 1e-9), hi * (1.0 - 1e-9));
            assert!(feasible(&j, &(w0 + w1 * s), &lim), "N = {N}: infeasible at s = {s} in [{lo}, {hi}]");
        }
        let above = hi * (1.0 + 1e-6) + 1e-9;
        assert!(!feasible(&j, &(w0 + w1 * above), &lim), "N = {N}: feasible at s = {above} > capacity {hi}");
        if lo > 0.0 {
            let below = lo * (1.0 - 1e-6) - 1e-9;
            assert!(below < 0.0 || !feasible(&j, &(w0 + w1 * below), &lim), "N = {N}: feasible at {below} < {lo}");
            lifted += 1;
        } else {
            rest += 1;
        }
    }
    assert!(rest > 20 && lifted > 0, "rest-feasible {rest}, lifted {lifted}");
}

#[test]
fn capacity_is_monotone_n4() {
    monotone::<4>(42);
}

#[test]
fn capacity_is_monotone_n6() {
    monotone::<6>(62);
}

#[test]
fn capacity_is_monotone_n7() {
    monotone::<7>(72);
}

#[test]
fn zero_cut_has_infinite_capacity() {
    let mut rng = Rng::new(9);
    let (j, w0, _, lim) = problem::<4>(&mut rng);
    let (j6, w06, _, lim6) = problem::<6>(&mut rng);
    for (rest, cap) in [
        (feasible(&j, &w0, &lim), capacity(&j, &w0, &Wrench::zeros(), &lim).unwrap()),
        (feasible(&j6, &w06, &lim6), capacity(&j6, &w06, &Wrench::zeros(), &lim6).unwrap()),
    ] {
        assert_eq!(cap.range, rest.then_some((0.0, f64::INFINITY)));
    }
}

/// eq. (25) of the map (sgn = +1) equals the contact the simulation computes on the paper's
/// path while it cuts, divided by F_c.
#[test]
fn contact_direction_is_the_simulations() {
    let sim = Simulation::paper();
    let p = &sim.params;
    let mut cutting = 0;
    for k in 0..=1000 {
        let t = k as f64 * 0.01;
        let tip = sim.planned_tip(t);
        let contact = p.contact.contact(&tip, PAPER_ENERGY);
        if !contact.active {
            continue;
        }
        cutting += 1;
        let rc = nalgebra::Rotation2::new(tip.phi) * p.tool.tip_offset();
        let c = contact_direction(p.contact.workpiece().slope(), p.contact.cutting().thrust_ratio(), &rc);
        assert!((c - contact.c).amax() < 1e-14, "t = {t}: {c} vs {}", contact.c);
        let cut = StaticCut::new(p, tip.phi, PAPER_ENERGY);
        assert!((cut.w1 + contact.wrench()).amax() < 1e-9);
        assert!((cut.cut_force - 1600.0).abs() < 1e-9);
    }
    assert_eq!(cutting, 385);
}

/// Where the paper run is feasible (everywhere), its tip lies in the s = 1 region of the map
/// at the sample's angle, and the map's capacity there agrees with the dynamic margin: the
/// run's wrench differs from the static one only by the small inertia term M ẍ.
#[test]
fn paper_path_lies_in_the_feasible_region() {
    let steps = common::run(Simulation::paper());
    let params = Scenario::default().params::<4>().unwrap();
    let map0 = StaticCut::new(&params, 0.0, PAPER_ENERGY);
    let mut least = f64::INFINITY;
    for step in steps.iter().filter(|s| s.contact.active) {
        assert!(step.solution.feasible);
        let cut = StaticCut::new(&params, step.tip.phi, PAPER_ENERGY);
        let here = cut.evaluate(step.tip.pos);
        assert!(here.feasible && here.capacity.capacity() >= 1.0, "t = {}: {here:?}", step.time);
        least = least.min(here.capacity.capacity());
        // The map at the path's start angle (φ = 0; the run turns by at most 2°).
        let flat = map0.evaluate(step.tip.pos);
        assert!(flat.feasible, "t = {}: outside the φ = 0 map's s = 1 region: {flat:?}", step.time);
        // Static vs dynamic peak tension: within 1 % (inertia is a few newtons).
        let dyn_peak = step.solution.tensions.max();
        assert!((here.max_tension - dyn_peak).abs() <= 0.01 * dyn_peak, "t = {}", step.time);
    }
    // 70 kN over a 21.6 kN peak: the cut could be about 3× as hard somewhere on the path.
    assert!(least > 2.0 && least < 5.0, "least capacity on the path {least}");
    eprintln!("least capacity along the paper's cut: {least:.4}");
}

/// The grid spans the anchors' box, edges included, row-major from the lowest y.
#[test]
fn grid_spans_the_frame() {
    let params = Scenario::default().params::<4>().unwrap();
    let g = grid(&params.machine, 5);
    assert_eq!(g.len(), 25);
    assert_eq!(g[0], Vec2::new(-1.0, -0.75));
    assert_eq!(g[4], Vec2::new(1.0, -0.75));
    assert_eq!(g[24], Vec2::new(1.0, 0.75));
    assert_eq!(g[5], Vec2::new(-1.0, -0.375));
}

/// `check`'s verdict per material of Table 1 (min and max u_t, sharp and dull) is the full
/// run's: the same feasibility at every sample, so the same first infeasible time and count;
/// and its least capacity s* is where the full run, with u_t scaled by s*, turns infeasible.
#[test]
fn path_check_agrees_with_full_runs() {
    use cablecut::model::cutting::MATERIALS;
    use cablecut::model::pathcheck::check_path;
    use cablecut::model::scenario::{EnergyLevel, EnergySpec};
    let mut failing = 0;
    for m in &MATERIALS {
        for level in [EnergyLevel::Min, EnergyLevel::Max] {
            for dull in [false, true] {
                let mut s = Scenario::default();
                s.material.name = m.key.into();
                s.material.specific_energy = EnergySpec::Level(level);
                s.material.dull_tool = dull;
                let params = s.params::<4>().unwrap();
                let u = s.specific_energy().unwrap();
                let check = check_path(&params, s.simulation.sample_times(), u).unwrap();
                let mut sim = Simulation::new(params.clone());
                let (mut bad, mut first) = (0, None);
                for t in s.simulation.sample_times() {
                    let step = sim.evaluate(t, &sim.planned_tip(t), u, &Wrench::zeros()).unwrap();
                    if !step.solution.feasible {
                        bad += 1;
                        first.get_or_insert(t);
                    }
                    sim.commit(&step);
                }
                let case = format!("{} {level:?} dull {dull}", m.key);
                assert_eq!(check.feasible, bad == 0, "{case}");
                assert_eq!(check.infeasible_samples, bad, "{case}");
                assert_eq!(check.first_infeasible, first, "{case}");
                assert_eq!(check.samples, 1001);
                assert_eq!(check.cut_samples, 385);
                assert_eq!(check.feasible, check.least_capacity >= 1.0, "{case}: {check:?}");
                failing += usize::from(!check.feasible);
                // At the least-capacity sample, the full model with u_t × s* is on the edge.
                let at = |scale: f64| {
                    let sim = Simulation::new(params.clone());
                    let t = check.least_time;
                    sim.evaluate(t, &sim.planned_tip(t), u * scale, &Wrench::zeros()).unwrap().solution.feasible
                };
                let s_star = check.least_capacity;
                assert!(at(s_star * (1.0 - 1e-7)) && !at(s_star * (1.0 + 1e-7)), "{case}: s* = {s_star}");
            }
        }
    }
    // Aluminium and magnesium pass, except aluminium at max with a dull tool (s* = 0.943).
    assert_eq!(failing, 33);
}
