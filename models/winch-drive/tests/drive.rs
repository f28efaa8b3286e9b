//! The drive's physics against independent derivations: the energy balance of eq. (1) on the
//! paper run, the sampled loop's first-order design, exactness for any communication step,
//! the limits and the `saturated` flag, anti-windup, and the default motor's capacity.

use std::f64::consts::{SQRT_2, TAU};

use winch_drive::drive::{CHANNELS, Channel, Controller, Demand, Drives, Params};

fn controller() -> Controller {
    Params::default().controller().expect("the defaults are valid")
}

/// The paper run's spool torques and speeds (tests/reference/paper.csv, 10 ms).
fn paper() -> Vec<(f64, [Demand; CHANNELS])> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/reference/paper.csv");
    let text = std::fs::read_to_string(path).expect("tests/reference/paper.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"));
    let (t, torque, speed): (usize, Vec<usize>, Vec<usize>) = (
        col("time_s"),
        (1..=4).map(|i| col(&format!("torque_{i}_nm"))).collect(),
        (1..=4).map(|i| col(&format!("spool_speed_{i}_rad_per_s"))).collect(),
    );
    lines
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (f[t], std::array::from_fn(|k| Demand { torque: f[torque[k]], speed: f[speed[k]] }))
        })
        .collect()
}

/// What the paper run gave.
struct PaperRun {
    drives: Drives,
    peak_current: [f64; CHANNELS],
    peak_voltage: f64,
    /// Largest |T − T*| over the run, and T at the step of the largest |T*|.
    torque_at_peak_demand: [(f64, f64); CHANNELS],
    /// (step start, wire, current limited) of the steps with `saturated`.
    saturated_steps: Vec<(f64, usize, bool)>,
    /// ∫T* ω dt of the demand (rectangle rule over the held 1 ms steps).
    demanded_work: [f64; CHANNELS],
}

/// The paper's demands held (ZOH) over 1 ms communication steps, 0 … 10 s.
fn paper_run() -> PaperRun {
    let c = controller();
    let rows = paper();
    let mut d = Drives::new(0.0);
    let h = 1e-3;
    let mut run = PaperRun {
        drives: d,
        peak_current: [0.0; CHANNELS],
        peak_voltage: 0.0,
        torque_at_peak_demand: [(0.0, 0.0); CHANNELS],
        saturated_steps: Vec::new(),
        demanded_work: [0.0; CHANNELS],
    };
    let steps = ((rows.last().unwrap().0) / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        let demand = rows[k / 10].1;
        d.advance(&c, t, (k + 1) as f64 * h, &demand).unwrap();
        for (w, ch) in d.channels.iter().enumerate() {
            run.peak_current[w] = run.peak_current[w].max(ch.current.abs());
            run.peak_voltage = run.peak_voltage.max(ch.voltage.abs());
            if ch.saturated {
                run.saturated_steps.push((
                    t,
                    w,
                    (demand[w].torque / (c.params.gear_ratio * c.params.motor.torque_constant)).abs()
                        > c.params.current_limit,
                ));
            }
            run.demanded_work[w] += demand[w].torque * demand[w].speed * h;
            if demand[w].torque.abs() > run.torque_at_peak_demand[w].0.abs() {
                run.torque_at_peak_demand[w] = (demand[w].torque, ch.torque(&c.params));
            }
        }
    }
    run.drives = d;
    run
}

/// ∫v i dt − ∫T ω dt − ∫R i² dt − L i²/2 (from i = 0).
fn residual(ch: &Channel, p: &Params) -> f64 {
    ch.energy.electrical - ch.energy.mechanical - ch.energy.copper - ch.magnetic_energy(p)
}

#[test]
fn paper_run_energy_balance_per_channel() {
    let p = Params::default();
    let run = paper_run();
    for (w, ch) in run.drives.channels.iter().enumerate() {
        let e = &ch.energy;
        let r = residual(ch, &p);
        let scale = e.electrical.abs().max(e.copper);
        println!(
            "drive[{}]: ∫vi {:.6} J, ∫Tω {:.6} J, ∫Ri² {:.6} J, Li²/2 {:.3e} J, residual {r:.3e} J ({:.1e} relative), demanded ∫T*ω {:.6} J",
            w + 1,
            e.electrical,
            e.mechanical,
            e.copper,
            ch.magnetic_energy(&p),
            r / scale,
            run.demanded_work[w]
        );
        assert!(r.abs() <= 1e-12 * scale, "drive[{}]: residual {r} J of {scale} J", w + 1);
        assert!(e.copper > 0.0);
        // The delivered work is the demanded work, but for the loop's lag of ~1/ω_c.
        assert!(
            (e.mechanical - run.demanded_work[w]).abs() <= 2e-3 * run.demanded_work[w].abs().max(1.0),
            "drive[{}]: delivered {} J, demanded {} J",
            w + 1,
            e.mechanical,
            run.demanded_work[w]
        );
    }
}

/// Wire 2's 1078.6 N·m peak is within the drive's reach: delivered within 0.1 %, the current
/// limit never hit, the motor below its 3,000 rpm rated speed. The voltage limit is reached
/// only once: at the cut's end, where the paper's demand on wire 4 drops by 881 N·m within
/// one sample of the CSV (16 A, 334 V of K_p step on top of −140 V back-EMF).
#[test]
fn default_motor_delivers_the_paper_peak_torque() {
    let c = controller();
    let p = &c.params;
    let run = paper_run();
    let (demand, delivered) = run.torque_at_peak_demand[1];
    assert!((demand - 1078.6).abs() < 0.1, "peak demand {demand} N·m on wire 2");
    assert!((delivered - demand).abs() <= 1e-3 * demand, "delivered {delivered} N·m");
    let peak_torque_capacity = p.gear_ratio * p.motor.torque_constant * p.current_limit;
    assert!(peak_torque_capacity >= 1.08e3 * 1.5, "{peak_torque_capacity} N·m at the spool");
    let steps: Vec<(i64, usize, bool)> =
        run.saturated_steps.iter().map(|&(t, w, i)| ((t * 1e3).round() as i64, w, i)).collect();
    assert_eq!(steps, [(6930, 3, false)], "limits active in the paper run (ms, wire index, current limited)");
    let peak_current = run.peak_current.iter().cloned().fold(0.0, f64::max);
    assert!(peak_current < 0.7 * p.current_limit, "peak current {peak_current} A");
    let speed = paper().iter().flat_map(|r| r.1.map(|d| d.speed.abs())).fold(0.0, f64::max);
    let motor_rpm = p.gear_ratio * speed * 60.0 / TAU;
    assert!(motor_rpm < 3000.0, "{motor_rpm} rpm");
    assert!(run.peak_voltage <= c.voltage_limit);
    println!(
        "peak demand {demand:.2} N·m, delivered {delivered:.2} N·m; peak current {peak_current:.3} A of {} A; peak motor speed {motor_rpm:.0} rpm; peak voltage {:.1} V of {:.1} V",
        p.current_limit, run.peak_voltage, c.voltage_limit
    );
}

/// One channel from rest under a constant demand, read every `h`.
fn trace(c: &Controller, demand: Demand, h: f64, steps: usize) -> Vec<Channel> {
    let mut d = Drives::new(0.0);
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        d.advance(c, k as f64 * h, (k + 1) as f64 * h, &[demand; CHANNELS]).unwrap();
        out.push(d.channels[0]);
    }
    out
}

/// At the samples, the loop's step response is the design's i*(1 − p^k), p = e^(−ω_c T_s),
/// at rest and (back-EMF fed forward) at the paper's top speed. Between samples the current
/// rises almost linearly under the held voltage, so its 63 % point lies a fraction of a
/// sample after 1/ω_c: within 3 % (0.4 of a sample at 1 kHz and 16 kHz).
#[test]
fn current_step_follows_the_first_order_design() {
    let c = controller();
    let p = &c.params;
    let ts = p.control_period;
    let torque = 300.0;
    let target = torque / (p.gear_ratio * p.motor.torque_constant);
    for speed in [0.0, 4.1, -4.1] {
        let samples = trace(&c, Demand { torque, speed }, ts, 64);
        for (k, ch) in samples.iter().enumerate() {
            let design = target * (1.0 - c.loop_pole.powi(k as i32 + 1));
            assert!((ch.current - design).abs() <= 1e-11 * target, "ω {speed}, sample {}: {}", k + 1, ch.current);
        }
    }
    let sub = 64;
    let fine = trace(&c, Demand { torque, speed: 0.0 }, ts / sub as f64, 16 * sub);
    let k = fine.iter().position(|ch| ch.current >= (1.0 - (-1.0f64).exp()) * target).unwrap();
    let (before, after) = (fine[k - 1].current, fine[k].current);
    let frac = ((1.0 - (-1.0f64).exp()) * target - before) / (after - before);
    let t63 = (k as f64 + frac) * ts / sub as f64;
    let design = 1.0 / p.angular_bandwidth();
    println!(
        "63 % rise time {:.2} us, design 1/ω_c {:.2} us ({:+.2} %)",
        t63 * 1e6,
        design * 1e6,
        (t63 / design - 1.0) * 1e2
    );
    assert!((t63 / design - 1.0).abs() < 0.03, "t63 {t63} s, 1/ω_c {design} s");
}

/// A sinusoidal demand at f_bw, set at every sample: the sampled response's amplitude is the
/// discrete first order's |H(e^(jωT_s))| = (1 − p)/|e^(jωT_s) − p| to round-off, and that is
/// −3 dB within 1 % (the sampling's effect at ω_c T_s = 0.39).
#[test]
fn bandwidth_is_minus_3_db_at_the_design_frequency() {
    let c = controller();
    let p = &c.params;
    let (ts, w) = (p.control_period, p.angular_bandwidth());
    let amplitude = 5.0;
    let scale = p.gear_ratio * p.motor.torque_constant;
    let mut d = Drives::new(0.0);
    let periods = 40;
    let per_period = (1.0 / (p.bandwidth * ts)).round() as usize;
    assert_eq!(per_period, 16);
    let (mut s, mut co) = (0.0, 0.0);
    for k in 0..periods * per_period {
        let t = k as f64 * ts;
        let demand = Demand { torque: scale * amplitude * (w * t).sin(), speed: 0.0 };
        d.advance(&c, t, t + ts, &[demand; CHANNELS]).unwrap();
        // i at sample k + 1 responds to the reference samples up to k: fit against the input's phase at k + 1.
        if k >= (periods - 20) * per_period {
            let phase = w * (t + ts);
            s += d.channels[0].current * phase.sin();
            co += d.channels[0].current * phase.cos();
        }
    }
    let n = (20 * per_period) as f64;
    let gain = 2.0 * (s * s + co * co).sqrt() / n / amplitude;
    let q = c.loop_pole;
    let theta = w * ts;
    let design = (1.0 - q) / (1.0 - 2.0 * q * theta.cos() + q * q).sqrt();
    println!(
        "gain at f_bw {gain:.6} ({:.3} dB), discrete design {design:.6}, 1/√2 = {:.6}",
        20.0 * gain.log10(),
        1.0 / SQRT_2
    );
    assert!((gain - design).abs() < 1e-6, "{gain} vs {design}");
    assert!((gain * SQRT_2 - 1.0).abs() < 0.01, "{gain}");
}

/// The samples fall on the absolute grid origin + k T_s, and eq. (1) is integrated exactly
/// between any two instants: one 1 ms step equals 16 steps of T_s, and also any uneven split,
/// within 1e-12; a 1 s step is stable and ends where 16,000 short steps end.
#[test]
fn result_does_not_depend_on_the_communication_step() {
    let c = controller();
    let demand: [Demand; CHANNELS] =
        std::array::from_fn(|k| Demand { torque: [300.0, 1078.6, -200.0, 2500.0][k], speed: [1.0, -4.1, 0.0, 3.0][k] });
    let run = |splits: &[f64]| {
        let mut d = Drives::new(0.0);
        let mut t = 0.0;
        for &h in splits {
            d.advance(&c, t, t + h, &demand).unwrap();
            t += h;
        }
        d
    };
    let close = |a: &Drives, b: &Drives, tol: f64| {
        for (x, y) in a.channels.iter().zip(&b.channels) {
            for (u, v) in [
                (x.current, y.current),
                (x.voltage, y.voltage),
                (x.integrator, y.integrator),
                (x.energy.electrical, y.energy.electrical),
                (x.energy.copper, y.energy.copper),
                (x.energy.mechanical, y.energy.mechanical),
            ] {
                assert!((u - v).abs() <= tol * u.abs().max(v.abs()).max(1e-9), "{u} vs {v}");
            }
        }
    };
    let one = run(&[1e-3]);
    let sixteen = run(&[62.5e-6; 16]);
    close(&one, &sixteen, 1e-12);
    let mut uneven = vec![1e-5, 3.3e-5, 0.2e-3, 62.5e-6, 1e-6, 7.77e-5];
    uneven.push(1e-3 - uneven.iter().sum::<f64>());
    close(&one, &run(&uneven), 1e-12);

    let long = run(&[1.0]);
    let short = run(&[62.5e-6; 16_000]);
    close(&long, &short, 1e-9);
    let p = &c.params;
    for (ch, d) in long.channels.iter().zip(&demand) {
        let reference = (d.torque / (p.gear_ratio * p.motor.torque_constant)).clamp(-p.current_limit, p.current_limit);
        assert!((ch.current - reference).abs() <= 1e-9 * reference.abs(), "{} vs {reference}", ch.current);
        assert!(residual(ch, p).abs() <= 1e-12 * ch.energy.electrical.abs().max(ch.energy.copper));
    }
}

/// A demand far beyond the limits (and one at half the current limit), reversed every 5 ms,
/// at speeds up to the paper's: at every
/// sample |i| ≤ I_max and |v| ≤ V_dc/√2 < V_dc, and `saturated` (with one sample per step)
/// is true exactly when the reference was clamped or the voltage sits at its limit.
#[test]
fn limits_hold_and_saturated_says_when() {
    let c = controller();
    let p = &c.params;
    let ts = p.control_period;
    let scale = p.gear_ratio * p.motor.torque_constant;
    for (label, peak) in [("beyond", 10.0 * scale * p.current_limit), ("within", 0.5 * scale * p.current_limit)] {
        let mut d = Drives::new(0.0);
        let (mut limited, mut voltage_limited) = (0, 0);
        for k in 0..1600 {
            let t = k as f64 * ts;
            let sign = if (k / 80) % 2 == 0 { 1.0 } else { -1.0 };
            let demand: [Demand; CHANNELS] =
                std::array::from_fn(|w| Demand { torque: sign * peak, speed: 4.1 * (TAU * 7.0 * t + w as f64).sin() });
            d.advance(&c, t, t + ts, &demand).unwrap();
            for (ch, dm) in d.channels.iter().zip(&demand) {
                assert!(ch.current.abs() <= p.current_limit * (1.0 + 1e-9), "{label}: i = {} A", ch.current);
                assert!(ch.voltage.abs() <= c.voltage_limit && c.voltage_limit < p.bus_voltage);
                let at_voltage_limit = ch.voltage.abs() == c.voltage_limit;
                let clamped = (dm.torque / scale).abs() > p.current_limit;
                assert_eq!(ch.saturated, clamped || at_voltage_limit, "{label}, sample {k}");
                limited += ch.saturated as usize;
                voltage_limited += at_voltage_limit as usize;
            }
        }
        println!("{label} the limits: {limited} of 6400 samples limited, {voltage_limited} at the voltage limit");
        match label {
            "beyond" => assert!(limited == 6400 && voltage_limited > 0),
            // Only the voltage, for the few samples after each reversal (33 A swing × K_p ≈ 690 V).
            _ => assert!(limited > 0 && limited < 640 && limited == voltage_limited),
        }
    }
}

/// Near the top of the voltage range (back-EMF 380 V of 424 V) a 30 A step keeps the voltage
/// at its limit for milliseconds. With conditional integration the current then settles
/// without overshoot; without it, the integrator's wound-up volts overshoot the reference by
/// more than 10 %, beyond the current limit.
#[test]
fn anti_windup_prevents_overshoot_after_saturation() {
    let mut params = Params::default();
    let speed = 380.0 / (params.gear_ratio * params.motor.torque_constant);
    let torque = 30.0 * params.gear_ratio * params.motor.torque_constant;
    let mut overshoot = [0.0; 2];
    for (k, anti_windup) in [true, false].into_iter().enumerate() {
        params.anti_windup = anti_windup;
        let c = params.controller().unwrap();
        let samples = trace(&c, Demand { torque, speed }, params.control_period, 1600);
        let saturated = samples.iter().filter(|ch| ch.saturated).count();
        let peak = samples.iter().map(|ch| ch.current).fold(0.0, f64::max);
        overshoot[k] = peak / 30.0 - 1.0;
        let last = samples.last().unwrap().current;
        println!(
            "anti-windup {anti_windup}: {saturated} samples at the voltage limit, peak {peak:.4} A ({:+.2} %), final {last:.6} A",
            overshoot[k] * 1e2
        );
        assert!(saturated > 20, "the voltage limit is active for a while");
        assert!((last - 30.0).abs() < 0.01, "settles at the reference");
    }
    assert!(overshoot[0] <= 1e-9, "with anti-windup: {overshoot:?}");
    assert!(overshoot[1] > 0.1, "without anti-windup the current overshoots: {overshoot:?}");
}

#[test]
fn invalid_parameters_are_named() {
    let mut p = Params::default();
    p.motor.resistance = 0.0;
    assert_eq!(p.controller().unwrap_err().field, "motor.resistance");
    let p = Params { bandwidth: 9000.0, ..Params::default() };
    let e = p.controller().unwrap_err();
    assert_eq!(e.field, "drive.bandwidth");
    assert!(e.to_string().contains("half the sampling rate"), "{e}");
}
