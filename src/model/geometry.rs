//! The machine: anchors, platform attachment points, platform inertia and spools.

use super::math::{PerWire, Vec2, unit};

/// Anchors a_i, attachments (r_Bi/P, θ_i), platform and spools of an n-wire planar
/// manipulator (Section 2.1). `N ≥ 4` gives redundancy r = N − 3.
#[derive(Clone, Debug, PartialEq)]
pub struct Machine<const N: usize> {
    /// Anchor positions a_i in the base frame (m).
    pub anchors: [Vec2; N],
    /// Distance r_Bi/P from P to attachment B_i (m).
    pub attach_radius: PerWire<N>,
    /// Orientation θ_i of r_Bi/P in the platform frame (rad).
    pub attach_angle: PerWire<N>,
    /// Platform mass m (kg).
    pub mass: f64,
    /// Platform moment of inertia I_z about P (kg·m²).
    pub inertia: f64,
    /// Spool radius r_pi (m).
    pub spool_radius: PerWire<N>,
    /// Spool moment of inertia I_pi (kg·m²).
    pub spool_inertia: PerWire<N>,
    /// Viscous damping c_mi at the motor shaft (N·m·s).
    pub spool_damping: PerWire<N>,
    /// Gravitational acceleration g (m/s²), acting along −Y (eq. 2).
    pub gravity: f64,
}

impl<const N: usize> Machine<N> {
    /// Degree of actuation redundancy r = n − m with m = 3 (Section 2.4).
    pub const REDUNDANCY: usize = {
        assert!(N >= 4, "a planar wire-actuated manipulator needs at least 4 wires");
        assert!(N <= super::tensions::MAX_WIRES, "too many wires");
        N - 3
    };

    /// Attachment vectors r_Bi/P [cos θ_i, sin θ_i]ᵀ in the platform frame.
    pub fn body_attachments(&self) -> [Vec2; N] {
        std::array::from_fn(|i| unit(self.attach_angle[i]) * self.attach_radius[i])
    }

    /// Attachment vector R(φ) r_Bi/P in the base frame for platform orientation φ.
    #[inline]
    pub fn attachment(&self, i: usize, phi: f64) -> Vec2 {
        unit(phi + self.attach_angle[i]) * self.attach_radius[i]
    }
}

impl Machine<4> {
    /// The paper's machine of Section 3 (the defaults of [`crate::model::Scenario`]).
    pub fn paper() -> Self {
        crate::model::Scenario::default().params::<4>().expect("the default scenario is valid (tested)").machine
    }
}
