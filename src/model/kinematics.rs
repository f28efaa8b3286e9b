//! Inverse kinematics of the wires: vectors, lengths, angles and the Jacobian of eq. (1).

use nalgebra::Rotation2;

use super::geometry::Machine;
use super::math::{Jacobian, PerWire, Pose, Twist, Vec2, cross, perp};

/// Wires shorter than this (m) count as zero length: their direction is round-off.
pub const MIN_WIRE_LENGTH: f64 = 1e-9;

/// The wires at one platform pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Wires<const N: usize> {
    /// l_i = a_i − (x_P + R(φ) r_Bi/P): from attachment B_i to anchor A_i (m).
    pub vectors: [Vec2; N],
    /// Attachment vectors R(φ) r_Bi/P in the base frame (m).
    pub attachments: [Vec2; N],
    /// Wire lengths l_i = |l_i| (m).
    pub lengths: PerWire<N>,
    /// Jacobian J of eq. (1); Jᵀτ is the wrench the tensions τ exert on the platform.
    pub jacobian: Jacobian<N>,
}

impl<const N: usize> Wires<N> {
    /// Wire geometry at `pose`. `None` if a wire has zero length (B_i on A_i, within
    /// [`MIN_WIRE_LENGTH`]), where its direction α_i and so J are undefined.
    pub fn at(machine: &Machine<N>, pose: &Pose) -> Option<Self> {
        Self::with_attachments(machine, &machine.body_attachments(), &Rotation2::new(pose.z), pose)
    }

    /// [`Wires::at`] with the platform-frame attachments `body` (from
    /// [`Machine::body_attachments`]) and the rotation R(φ) already computed.
    pub fn with_attachments(machine: &Machine<N>, body: &[Vec2; N], rot: &Rotation2<f64>, pose: &Pose) -> Option<Self> {
        let p = Vec2::new(pose.x, pose.y);
        let mut vectors = [Vec2::zeros(); N];
        let mut attachments = [Vec2::zeros(); N];
        let mut lengths = PerWire::<N>::zeros();
        let mut jacobian = Jacobian::<N>::zeros();
        for i in 0..N {
            let (l, b, len, u) = wire(machine, body, rot, &p, i)?;
            vectors[i] = l;
            attachments[i] = b;
            lengths[i] = len;
            // eq. (1): [c_i, s_i, −r_B sin(φ + θ_i − α_i)] = [u, b × u].
            jacobian[(i, 0)] = u.x;
            jacobian[(i, 1)] = u.y;
            jacobian[(i, 2)] = cross(&b, &u);
        }
        Some(Self { vectors, attachments, lengths, jacobian })
    }

    /// Wire lengths l_i and length rates l̇ = −J ẋ (eq. 1) at `pose` moving with `twist`,
    /// without the rest of [`Wires`]: all that a history commit needs. The same operations
    /// as [`Wires::with_attachments`] then [`Wires::length_rates`] (J ẋ summed column by
    /// column, as nalgebra's product sums it), so the same values bit for bit (tested).
    #[inline]
    pub fn lengths_and_rates(
        machine: &Machine<N>,
        body: &[Vec2; N],
        rot: &Rotation2<f64>,
        pose: &Pose,
        twist: &Twist,
    ) -> Option<(PerWire<N>, PerWire<N>)> {
        let p = Vec2::new(pose.x, pose.y);
        let mut lengths = PerWire::<N>::zeros();
        let mut rates = PerWire::<N>::zeros();
        for i in 0..N {
            let (_, b, len, u) = wire(machine, body, rot, &p, i)?;
            lengths[i] = len;
            rates[i] = -(u.x * twist.x + u.y * twist.y + cross(&b, &u) * twist.z);
        }
        Some((lengths, rates))
    }

    /// Wire angles α_i, l_i = l_i [cos α_i, sin α_i]ᵀ (rad), in (−π, π].
    pub fn angles(&self) -> PerWire<N> {
        PerWire::from_fn(|i, _| self.vectors[i].y.atan2(self.vectors[i].x))
    }

    /// Wire length rates l̇ = −J ẋ (eq. 1).
    #[inline]
    pub fn length_rates(&self, twist: &Twist) -> PerWire<N> {
        -(self.jacobian * twist)
    }

    /// Wire length accelerations l̈ = −(J̇ ẋ + J ẍ), by differentiating l_i = |l_i| twice.
    pub fn length_accelerations(&self, twist: &Twist, accel: &Twist) -> PerWire<N> {
        let mut out = PerWire::<N>::zeros();
        let v = Vec2::new(twist.x, twist.y);
        let a = Vec2::new(accel.x, accel.y);
        for i in 0..N {
            let b = self.attachments[i];
            let u = self.vectors[i] / self.lengths[i];
            // l̇_vec = −ṗ − φ̇ E b,  l̈_vec = −p̈ − φ̈ E b + φ̇² b  (E: rotation by +90°)
            let ld = -v - perp(&b) * twist.z;
            let ldd = -a - perp(&b) * accel.z + b * (twist.z * twist.z);
            let rate = u.dot(&ld);
            out[i] = u.dot(&ldd) + (ld.norm_squared() - rate * rate) / self.lengths[i];
        }
        out
    }
}

/// Wire `i` at the platform position `p` with rotation `rot`: l_i = a_i − (p + R(φ) r_Bi/P),
/// R(φ) r_Bi/P, |l_i| and the unit vector l_i / |l_i|; `None` if |l_i| ≤ [`MIN_WIRE_LENGTH`].
#[inline(always)]
fn wire<const N: usize>(
    machine: &Machine<N>,
    body: &[Vec2; N],
    rot: &Rotation2<f64>,
    p: &Vec2,
    i: usize,
) -> Option<(Vec2, Vec2, f64, Vec2)> {
    let b = rot * body[i];
    let l = machine.anchors[i] - p - b;
    let len = l.norm();
    if !(len > MIN_WIRE_LENGTH) {
        return None;
    }
    Some((l, b, len, l / len))
}
