//! Platform and actuator dynamics (eqs. 2–6).

use super::geometry::Machine;
use super::math::{PerWire, Twist, Wrench};

/// The wrench the wires must exert, Jᵀτ = M ẍ − g − W (eqs. 2, 24), with g = [0, −m g, 0]ᵀ
/// and W the external wrench on the platform.
pub fn required_wrench<const N: usize>(machine: &Machine<N>, accel: &Twist, external: &Wrench) -> Wrench {
    let m = machine.mass;
    Wrench::new(m * accel.x, m * accel.y + m * machine.gravity, machine.inertia * accel.z) - external
}

/// Spool speeds β̇_i = −l̇_i / r_pi (eq. 4).
pub fn spool_speeds<const N: usize>(machine: &Machine<N>, length_rates: &PerWire<N>) -> PerWire<N> {
    -length_rates.component_div(&machine.spool_radius)
}

/// Spool angles β_i = −(l_i − l_i(t₀)) / r_pi, zero at the start (Section 3).
pub fn spool_angles<const N: usize>(machine: &Machine<N>, lengths: &PerWire<N>, initial: &PerWire<N>) -> PerWire<N> {
    -(lengths - initial).component_div(&machine.spool_radius)
}

/// Motor torques T = r_p τ + c_m β̇ + I_p β̈ (eq. 3; with eqs. 4–5 this is eq. 6).
pub fn motor_torques<const N: usize>(
    machine: &Machine<N>,
    tensions: &PerWire<N>,
    speeds: &PerWire<N>,
    accels: &PerWire<N>,
) -> PerWire<N> {
    machine.spool_radius.component_mul(tensions)
        + machine.spool_damping.component_mul(speeds)
        + machine.spool_inertia.component_mul(accels)
}

/// The tensions drives with torques T deliver: eq. (3) solved for τ,
/// τ = (T − c_m β̇ − I_p β̈) / r_p.
pub fn delivered_tensions<const N: usize>(
    machine: &Machine<N>,
    torques: &PerWire<N>,
    speeds: &PerWire<N>,
    accels: &PerWire<N>,
) -> PerWire<N> {
    (torques - machine.spool_damping.component_mul(speeds) - machine.spool_inertia.component_mul(accels))
        .component_div(&machine.spool_radius)
}

/// The largest tension each motor can hold with torque `torque_max` after its own inertia and
/// damping: eq. (3) solved for τ at T_i = T_max, τ_max,i = (T_max − c_m β̇_i − I_p β̈_i) / r_p.
/// β̇ and β̈ come from the kinematics, so the bound is known before the tensions are solved.
/// Below τ_min (a motor that cannot even hold the least tension) the sample is infeasible.
pub fn motor_tension_bound<const N: usize>(
    machine: &Machine<N>,
    torque_max: f64,
    speeds: &PerWire<N>,
    accels: &PerWire<N>,
) -> PerWire<N> {
    delivered_tensions(machine, &PerWire::repeat(torque_max), speeds, accels)
}

/// How β̈ is obtained.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SpoolAcceleration {
    /// β̈(t_k) = (β̇(t_k) − β̇(t_{k−1})) / Δt (eq. 5), zero at the first sample (SPEC-NOTES 6).
    #[default]
    BackwardDifference,
    /// β̈ = −l̈ / r_p = (J̇ẋ + Jẍ) / r_p.
    Analytic,
}
