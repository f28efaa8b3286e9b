//! Zero heap allocations per step after initialization (issue 4), counted by a global
//! allocator: for the model step (evaluate + commit) and for fmi2DoStep with the
//! fmi2SetReal / fmi2GetReal / fmi2GetBoolean a host makes around it, over the whole paper
//! scenario (cut start and end included), path.source 0, 1 and 2.
//!
//! The counters are thread-local (const-initialized `Cell`s, which never allocate), so tests
//! running in parallel do not see each other's allocations. With `ALLOC_TRACE=1` every
//! allocation inside a counted region prints a backtrace to stderr, naming the line in src/:
//! `ALLOC_TRACE=1 cargo test --test alloc -- --nocapture --test-threads 1`.

#[path = "../benches/common/fmi_host.rs"]
mod fmi_host;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, Ordering};

use cablecut::fmi2::types::fmi2Status;
use cablecut::model::Simulation;
use cablecut::model::math::Wrench;
use fmi_host::{Host, Io, input_values, vr, vrs};

struct Counting;

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
    static BYTES: Cell<usize> = const { Cell::new(0) };
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static IN_HOOK: Cell<bool> = const { Cell::new(false) };
}

static TRACE: AtomicBool = AtomicBool::new(false);

fn note(size: usize) {
    if COUNTING.try_with(|c| c.get()) != Ok(true) || IN_HOOK.try_with(|c| c.get()) != Ok(false) {
        return;
    }
    ALLOCS.with(|c| c.set(c.get() + 1));
    BYTES.with(|c| c.set(c.get() + size));
    if TRACE.load(Ordering::Relaxed) {
        IN_HOOK.with(|c| c.set(true));
        let bt = std::backtrace::Backtrace::force_capture();
        eprintln!("allocation of {size} bytes in a counted region:\n{bt}");
        IN_HOOK.with(|c| c.set(false));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note(layout.size());
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note(layout.size());
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note(new_size);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Runs `f` with this thread's allocations counted; returns (allocations, bytes).
fn counted(f: impl FnOnce()) -> (usize, usize) {
    TRACE.store(std::env::var_os("ALLOC_TRACE").is_some(), Ordering::Relaxed);
    let before = (ALLOCS.with(Cell::get), BYTES.with(Cell::get));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    (ALLOCS.with(Cell::get) - before.0, BYTES.with(Cell::get) - before.1)
}

const ENERGY: f64 = 4e8;

#[test]
fn the_counter_sees_allocations() {
    let (n, bytes) = counted(|| {
        let v: Vec<u64> = Vec::with_capacity(3);
        std::hint::black_box(&v);
        let s = format!("{}", std::hint::black_box(12345));
        std::hint::black_box(&s);
    });
    assert!(n >= 2 && bytes >= 24 + 5, "{n} allocations, {bytes} bytes");
}

/// The paper's scenario at Δt = `dt`: after the first sample (initialization: β = 0, no
/// history), every evaluate + commit allocates nothing. Also checks the cut starts and ends.
fn model_steps(dt: f64) {
    let steps = (10.0 / dt).round() as u64;
    let mut sim = Simulation::<4>::paper();
    let first = sim.evaluate(0.0, &sim.planned_tip(0.0), ENERGY, &Wrench::zeros()).expect("t = 0");
    sim.commit(&first);
    let mut changes = 0;
    let mut cutting = first.contact.active;
    let (n, bytes) = counted(|| {
        for k in 1..=steps {
            let t = k as f64 * dt;
            let step = sim.evaluate(t, &sim.planned_tip(t), ENERGY, &Wrench::zeros()).expect("paper sample");
            sim.commit(&step);
            if step.contact.active != cutting {
                cutting = step.contact.active;
                changes += 1;
            }
        }
    });
    assert_eq!(changes, 2, "the run should contain the cut's start and end");
    assert_eq!((n, bytes), (0, 0), "{n} allocations ({bytes} bytes) in {steps} model steps");
}

#[test]
fn model_step_allocates_nothing_1000_steps() {
    model_steps(0.01);
}

#[test]
fn model_step_allocates_nothing_10000_steps() {
    model_steps(0.001);
}

/// The FMU over the paper scenario at Δt = `dt` with `source` = path.source; after
/// initialization, each step is (inputs set) + fmi2DoStep + outputs read. Returns the
/// allocation count (asserting zero is the caller's).
fn fmu_steps(source: i32, dt: f64) -> (usize, usize) {
    fmu_steps_with(source, 0, dt)
}

/// [`fmu_steps`] with `tensions.objective` = `objective`.
fn fmu_steps_with(source: i32, objective: i32, dt: f64) -> (usize, usize) {
    let host = Host::new("alloc");
    let io = Io::new();
    let xy_phi = vrs(["toolPath.x", "toolPath.y", "toolPath.phi"]);
    if source != 0 {
        assert_eq!(host.set_int(vr("path.source"), source), fmi2Status::fmi2OK);
    }
    if objective != 0 {
        assert_eq!(host.set_int(vr("tensions.objective"), objective), fmi2Status::fmi2OK);
    }
    host.init(0.0, Some(10.0));
    let steps = (10.0 / dt).round() as u64;
    let path = Simulation::<4>::paper();
    let inputs: Vec<[f64; 10]> = (0..steps).map(|k| input_values(&path.planned_tip(k as f64 * dt), ENERGY)).collect();
    let mut out = [0.0; 8];
    let mut worst = fmi2Status::fmi2OK;
    let mut changes = 0;
    let mut cutting = false;
    let cut_active = vr("cut.active");
    let counts = counted(|| {
        for k in 0..steps {
            let x = &inputs[k as usize];
            match source {
                1 => worst = worst.max(host.set_reals(&io.inputs, x)),
                2 => worst = worst.max(host.set_reals(&xy_phi, &x[..3])),
                _ => {}
            }
            worst = worst.max(host.do_step(k as f64 * dt, dt));
            worst = worst.max(host.get_reals(&io.outputs, &mut out));
            assert_eq!(host.get_bool(io.feasible), 1);
            let c = host.get_bool(cut_active) == 1;
            if c != cutting {
                cutting = c;
                changes += 1;
            }
        }
    });
    assert_eq!(worst, fmi2Status::fmi2OK);
    assert_eq!(host.log.not_ok(), 0, "the FMU logged warnings or errors");
    assert_eq!(changes, 2, "the run should contain the cut's start and end");
    counts
}

#[test]
fn fmi2_do_step_allocates_nothing_path_source_0() {
    for dt in [0.01, 0.001] {
        let (n, bytes) = fmu_steps(0, dt);
        assert_eq!((n, bytes), (0, 0), "path.source 0, Δt {dt}: {n} allocations ({bytes} bytes)");
    }
}

#[test]
fn fmi2_do_step_allocates_nothing_path_source_1() {
    for dt in [0.01, 0.001] {
        let (n, bytes) = fmu_steps(1, dt);
        assert_eq!((n, bytes), (0, 0), "path.source 1, Δt {dt}: {n} allocations ({bytes} bytes)");
    }
}

#[test]
fn fmi2_do_step_allocates_nothing_path_source_2() {
    for dt in [0.01, 0.001] {
        let (n, bytes) = fmu_steps(2, dt);
        assert_eq!((n, bytes), (0, 0), "path.source 2, Δt {dt}: {n} allocations ({bytes} bytes)");
    }
}

/// The tension objectives (`tensions.objective` 1 max-margin, 2 min-max) allocate nothing
/// either, in the model and through the FMU.
#[test]
fn objectives_allocate_nothing() {
    use cablecut::model::tensions::Objective;
    for objective in [Objective::MaxMargin, Objective::MinMax] {
        let mut sim = Simulation::<4>::paper();
        sim.params.objective = objective;
        let first = sim.evaluate(0.0, &sim.planned_tip(0.0), ENERGY, &Wrench::zeros()).expect("t = 0");
        sim.commit(&first);
        let (n, bytes) = counted(|| {
            for k in 1..=1000u64 {
                let t = k as f64 * 0.01;
                let step = sim.evaluate(t, &sim.planned_tip(t), ENERGY, &Wrench::zeros()).expect("paper sample");
                sim.commit(&step);
            }
        });
        assert_eq!((n, bytes), (0, 0), "{objective:?}: {n} allocations ({bytes} bytes) in model steps");
        for source in [0, 1] {
            let (n, bytes) = fmu_steps_with(source, objective.code() as i32, 0.01);
            assert_eq!((n, bytes), (0, 0), "{objective:?}, path.source {source}: {n} allocations ({bytes} bytes)");
        }
    }
}

#[test]
fn the_counter_sees_the_fmus_allocations() {
    // fmi2Instantiate allocates the instance, its two output buffers, the scenario's strings
    // and the logger's name (the variable table and the rope catalogue are built once per
    // process, maybe on another thread): all of it must be counted.
    let mut host = None;
    let (n, bytes) = counted(|| host = Some(Host::new("counted")));
    drop(host);
    assert!(n >= 10 && bytes >= 2_000, "instantiation: {n} allocations, {bytes} bytes");
}
