//! PlatformVibration's exports called in process, as a host does: a smoke run, FMU state
//! get/set/serialize reproducing a run bit for bit, Get after Set without DoStep per the
//! declared dependencies, warnings and discards of an unstable K, invalid parameters. (The
//! generic misuse suite runs against every model's exports through `fmi2_host`.)

use fmi2_export::types::fmi2Status::{self, *};
use fmi2_host::{Api, Instance, Log};
use platform_vibration::variables::table;
use platform_vibration::vibration::{Inertia, Vec2, modes, surface_normal, tip_deviation};
use platform_vibration::{GUID, model::paper};

static API: Api = fmi2_host::in_process!(platform_vibration_fmi2::ffi);

fn vr(name: &str) -> u32 {
    fmi2_host::vr(&table(), name)
}

fn instance() -> Instance<'static> {
    Instance::instantiate(&API, "vib", GUID, true, Log::new()).expect("fmi2Instantiate")
}

const DEV: [&str; 6] =
    ["deviation.x", "deviation.y", "deviation.phi", "deviation.vx", "deviation.vy", "deviation.omega"];
const TIP: [&str; 4] = ["deviation.tip.x", "deviation.tip.y", "deviation.normal", "deviation.depth"];

fn get(f: &Instance, names: &[&str]) -> Vec<f64> {
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let (s, v) = f.reals(&vrs);
    assert_eq!(s, fmi2OK);
    v
}

fn set(f: &Instance, name: &str, v: f64) {
    assert_eq!(f.set_real(vr(name), v), fmi2OK, "set {name}");
}

fn k_paper() -> nalgebra::Matrix3<f64> {
    let s = paper::STIFFNESS;
    nalgebra::Matrix3::new(s[0], s[1], s[2], s[1], s[3], s[4], s[2], s[4], s[5])
}

/// Unconnected, the FMU holds the paper's K at t = 0 and stays at rest; under an excitation
/// it settles to K⁻¹w, and the tip outputs follow from it and the start geometry.
#[test]
fn smoke_run_settles_to_the_static_deviation() {
    let f = instance();
    f.init(0.0, Some(10.0));
    assert!(get(&f, &DEV).iter().all(|v| *v == 0.0));
    assert_eq!(f.do_step(0.0, 1e-3), fmi2OK);
    assert!(get(&f, &DEV).iter().chain(&get(&f, &TIP)).all(|v| *v == 0.0), "no excitation, no motion");
    let w = nalgebra::Vector3::new(100.0, -200.0, 5.0);
    for (n, x) in ["excitation.Fx", "excitation.Fy", "excitation.Mz"].into_iter().zip(w.iter()) {
        set(&f, n, *x);
    }
    let h = 1e-3;
    for n in 1..4000 {
        assert_eq!(f.do_step(n as f64 * h, h), fmi2OK);
    }
    let dq = get(&f, &DEV);
    let exact = k_paper().lu().solve(&w).unwrap();
    let got = nalgebra::Vector3::new(dq[0], dq[1], dq[2]);
    assert!((got - exact).norm() <= 1e-9 * exact.norm(), "{got} vs {exact}");
    let r = Vec2::from(paper::TOOL) - Vec2::from(paper::PLATFORM);
    let tip = tip_deviation(&got, &r);
    let n = surface_normal(&Vec2::from(paper::W1), &Vec2::from(paper::W2));
    let t = get(&f, &TIP);
    assert_eq!((t[0], t[1]), (tip.x, tip.y));
    assert_eq!(t[2], tip.dot(&n));
    assert_eq!(t[3], -t[2], "deviation.depth = -deviation.normal");
    assert_eq!(f.terminate(), fmi2OK);
    f.assert_log_clean();
}

/// Drives an instance from t0 over `steps` with a changing excitation and a K that changes
/// once; returns every output after every step.
fn drive(f: &Instance, t0: f64, steps: usize) -> Vec<Vec<f64>> {
    let h = 7e-4;
    let all: Vec<&str> = DEV.iter().chain(&TIP).copied().collect();
    let mut out = Vec::new();
    for n in 0..steps {
        let t = t0 + n as f64 * h;
        set(f, "excitation.Fx", 300.0 * (50.0 * t).sin());
        set(f, "excitation.Fy", -900.0 + 100.0 * (170.0 * t).cos());
        set(f, "tool.x", paper::TOOL[0] + 0.01 * t);
        if (t - 0.05).abs() < h / 2.0 {
            set(f, "stiffness.phiphi", paper::STIFFNESS[5] * 1.3);
        }
        assert_eq!(f.do_step(t, h), fmi2OK);
        out.push(get(f, &all));
    }
    out
}

/// fmi2GetFMUstate/SetFMUstate and Serialize/DeSerialize (also into a fresh instance)
/// reproduce the run from the saved point bit for bit.
#[test]
fn state_round_trips_reproduce_the_run_bit_for_bit() {
    let h = 7e-4;
    let f = instance();
    f.init(0.0, None);
    drive(&f, 0.0, 40);
    let t1 = 40.0 * h;
    let mut snap = std::ptr::null_mut();
    assert_eq!(f.get_state(&mut snap), fmi2OK);
    let bytes = f.serialize();
    assert_eq!(&bytes[..8], b"PLATVIBR");
    let reference = drive(&f, t1, 120);

    assert_eq!(f.set_state(snap), fmi2OK);
    assert_eq!(drive(&f, t1, 120), reference, "SetFMUstate");
    assert_eq!(f.free_state(&mut snap), fmi2OK);

    assert_eq!(f.restore_bytes(&bytes), fmi2OK);
    assert_eq!(drive(&f, t1, 120), reference, "DeSerializeFMUstate");

    let fresh = instance();
    assert_eq!(fresh.restore_bytes(&bytes), fmi2OK);
    assert_eq!(drive(&fresh, t1, 120), reference, "in a fresh instance");

    // Truncated or corrupted bytes are refused, never a crash.
    for cut in [0, 8, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(fresh.deserialize(&bytes[..cut]).0, fmi2Error);
    }
    let mut bad = bytes.clone();
    bad[bytes.len() / 2] ^= 1;
    assert_eq!(fresh.deserialize(&bad).0, fmi2Error);
}

/// Get after Set without DoStep: the tip outputs follow the geometry inputs at once; the
/// states, and everything else, do not move for a new K or excitation until the next step.
#[test]
fn get_after_set_follows_the_declared_dependencies() {
    let f = instance();
    f.init(0.0, None);
    set(&f, "excitation.Mz", 50.0);
    set(&f, "excitation.Fy", -400.0);
    let h = 1e-3;
    for n in 0..20 {
        assert_eq!(f.do_step(n as f64 * h, h), fmi2OK);
    }
    let (dev0, tip0) = (get(&f, &DEV), get(&f, &TIP));
    assert!(dev0[2] != 0.0);
    // Stiffness and excitation: no direct feedthrough to any output.
    set(&f, "stiffness.xx", paper::STIFFNESS[0] * 3.0);
    set(&f, "stiffness.phiphi", paper::STIFFNESS[5] * 2.0);
    set(&f, "excitation.Fx", 5000.0);
    set(&f, "excitation.Mz", -70.0);
    assert_eq!((get(&f, &DEV), get(&f, &TIP)), (dev0.clone(), tip0.clone()));
    // The geometry: the tip outputs change at once, the states do not.
    set(&f, "tool.x", paper::TOOL[0] + 0.1);
    set(&f, "platform.y", paper::PLATFORM[1] - 0.05);
    assert_eq!(get(&f, &DEV), dev0);
    let tip1 = get(&f, &TIP);
    let dq = nalgebra::Vector3::new(dev0[0], dev0[1], dev0[2]);
    let r = Vec2::new(paper::TOOL[0] + 0.1 - paper::PLATFORM[0], paper::TOOL[1] - (paper::PLATFORM[1] - 0.05));
    let tip = tip_deviation(&dq, &r);
    assert_eq!((tip1[0], tip1[1]), (tip.x, tip.y));
    assert!(tip1[0] != tip0[0] && tip1[1] != tip0[1]);
    // The new K and w act from the next step on.
    assert_eq!(f.do_step(20.0 * h, h), fmi2OK);
    assert!(get(&f, &DEV) != dev0);
}

/// A K that is not positive definite: a warning once (fmi2Warning for every such step),
/// integrated as it is; the deviation's overflow later is a discard, and the FMU asks to
/// stop.
#[test]
fn unstable_k_warns_then_discards_on_overflow() {
    let f = instance();
    f.init(0.0, None);
    set(&f, "stiffness.phiphi", -2e3);
    let m = modes(&k_with_phiphi(-2e3), &Inertia { mass: paper::MASS, inertia: paper::INERTIA }).unwrap();
    assert!(!m.stable());
    set(&f, "excitation.Mz", 1.0);
    f.clear_log();
    assert_eq!(f.do_step(0.0, 1e-3), fmi2Warning);
    assert_eq!(f.do_step(1e-3, 1e-3), fmi2Warning);
    assert_eq!(f.logged(fmi2Warning).len(), 1, "warned once: {:?}", f.logged(fmi2Warning));
    f.assert_logged(fmi2Warning, &["not positive definite"]);
    let phi = get(&f, &["deviation.phi"])[0];
    assert!(phi != 0.0 && phi.is_finite());
    assert_eq!(f.do_step(2e-3, 1e5), fmi2Discard);
    f.assert_logged(fmi2Discard, &["no longer finite"]);
    assert!(f.terminated());
    assert_eq!(get(&f, &["deviation.phi"])[0], phi, "the last good outputs stay");
}

fn k_with_phiphi(v: f64) -> nalgebra::Matrix3<f64> {
    let mut k = k_paper();
    k[(2, 2)] = v;
    k
}

/// Parameters out of their domain are errors that name the FMI variable.
#[test]
fn invalid_parameters_are_refused_by_name() {
    let cases: [(&[(&str, f64)], &str); 3] = [
        (&[("platform.mass", 0.0)], "platform.mass"),
        (&[("platform.inertia", -1.0)], "platform.inertia"),
        (&[("workpiece.W2.x", paper::W1[0]), ("workpiece.W2.y", paper::W1[1])], "workpiece.W2.x, workpiece.W2.y"),
    ];
    for (sets, name) in cases {
        let f = instance();
        assert_eq!(f.setup(0.0, None), fmi2OK);
        for (n, v) in sets {
            set(&f, n, *v);
        }
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.exit_init(), fmi2Error);
        f.assert_logged(fmi2Error, &[name]);
    }
    // The damping ratio is tunable, and a negative one is refused between steps.
    let f = instance();
    f.init(0.0, None);
    assert_eq!(f.set_real(vr("platform.dampingRatio"), 0.1), fmi2OK);
    assert_eq!(f.set_real(vr("platform.dampingRatio"), -0.1), fmi2Error);
    assert_eq!(get(&f, &["platform.dampingRatio"])[0], 0.1);
    // Mass is fixed after initialization.
    let f = instance();
    f.init(0.0, None);
    let s: fmi2Status = f.set_real(vr("platform.mass"), 3.0);
    assert_eq!(s, fmi2Error);
}
