//! Tool tip kinematics and path planning (eqs. 7–16, Section 3).

use super::math::{Pose, Twist, Vec2, angle_0_2pi, unit};

/// The cutting tool on the platform (Figure 5): mount C_1 and tip C_2.
#[derive(Clone, Debug, PartialEq)]
pub struct Tool {
    /// |r_C1/P|: distance from P to the tool mount C_1 (m).
    pub mount_radius: f64,
    /// θ_c1: orientation of r_C1/P in the platform frame (rad).
    pub mount_angle: f64,
    /// |r_C2/C1|: tool length from C_1 to the tip C_2 (m).
    pub length: f64,
    /// θ_c2: orientation of r_C2/C1 measured from the direction of r_C1/P (rad).
    pub angle: f64,
}

impl Tool {
    /// The paper's tool: 0.12 m at 240°, then 0.12 m turned by 50° (SPEC-NOTES 2), as in the
    /// defaults of [`crate::model::Scenario`].
    pub fn paper() -> Self {
        crate::model::Scenario::default().params::<4>().expect("the default scenario is valid (tested)").tool
    }

    /// r_C2/P = r_C1/P + r_C2/C1 in the platform frame, at φ = 0 (eq. 8).
    pub fn tip_offset(&self) -> Vec2 {
        unit(self.mount_angle) * self.mount_radius + unit(self.mount_angle + self.angle) * self.length
    }

    /// |r_C2/P| and θ_PC2 at φ = 0, in [0, 2π) (eq. 10).
    pub fn polar(&self) -> (f64, f64) {
        let r = self.tip_offset();
        (r.norm(), angle_0_2pi(&r))
    }
}

/// Position, velocity and acceleration of the tool tip C_2 and of the platform angle φ.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ToolPath {
    pub pos: Vec2,
    pub vel: Vec2,
    pub acc: Vec2,
    pub phi: f64,
    pub omega: f64,
    pub alpha: f64,
}

impl ToolPath {
    /// All fields finite.
    pub fn is_finite(&self) -> bool {
        [self.pos.x, self.pos.y, self.vel.x, self.vel.y, self.acc.x, self.acc.y, self.phi, self.omega, self.alpha]
            .iter()
            .all(|v| v.is_finite())
    }

    /// Second-order Taylor extrapolation over `h` with the acceleration held.
    pub fn extrapolate(&self, h: f64) -> Self {
        Self {
            pos: self.pos + self.vel * h + self.acc * (0.5 * h * h),
            vel: self.vel + self.acc * h,
            acc: self.acc,
            phi: self.phi + self.omega * h + 0.5 * self.alpha * h * h,
            omega: self.omega + self.alpha * h,
            alpha: self.alpha,
        }
    }
}

/// Platform pose, velocity and acceleration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlatformMotion {
    pub pose: Pose,
    pub twist: Twist,
    pub accel: Twist,
}

/// Platform motion for a tool-tip path (eqs. 9, 11, 12), with θ_PC2 = θ_PC2(0) + φ.
pub fn platform_motion(tool: &Tool, tip: &ToolPath) -> PlatformMotion {
    let (r, theta0) = tool.polar();
    let (s, c) = (theta0 + tip.phi).sin_cos();
    let w = tip.omega;
    PlatformMotion {
        // eq. (9)
        pose: Pose::new(tip.pos.x - r * c, tip.pos.y - r * s, tip.phi),
        // eq. (11)
        twist: Twist::new(tip.vel.x + r * w * s, tip.vel.y - r * w * c, w),
        // eq. (12)
        accel: Twist::new(
            tip.acc.x + r * tip.alpha * s + r * w * w * c,
            tip.acc.y - r * tip.alpha * c + r * w * w * s,
            tip.alpha,
        ),
    }
}

/// Eqs. (9), (11), (12) with r_C2/P = r [cos θ_PC2, sin θ_PC2]ᵀ given as the base-frame
/// vector `rc` = R(φ) r_C2/P(0), so the step needs no trigonometry of its own.
#[inline]
pub fn platform_motion_from(rc: &Vec2, tip: &ToolPath) -> PlatformMotion {
    let (w, al) = (tip.omega, tip.alpha);
    // r sin θ = rc.y, r cos θ = rc.x
    PlatformMotion {
        pose: Pose::new(tip.pos.x - rc.x, tip.pos.y - rc.y, tip.phi),
        twist: Twist::new(tip.vel.x + w * rc.y, tip.vel.y - w * rc.x, w),
        accel: Twist::new(tip.acc.x + al * rc.y + w * w * rc.x, tip.acc.y - al * rc.x + w * w * rc.y, al),
    }
}

/// Fifth-order polynomial q(t) on [t0, t0 + T] meeting position, velocity and
/// acceleration at both ends; held at the end values outside the interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quintic {
    t0: f64,
    duration: f64,
    c: [f64; 6],
    end: (f64, f64, f64),
}

impl Quintic {
    /// `start` and `end` are (q, q̇, q̈).
    pub fn new(t0: f64, duration: f64, start: (f64, f64, f64), end: (f64, f64, f64)) -> Self {
        let t = duration;
        let (q0, v0, a0) = start;
        let (q1, v1, a1) = end;
        let (t2, t3, t4, t5) = (t * t, t * t * t, t * t * t * t, t * t * t * t * t);
        let c3 = (20.0 * (q1 - q0) - (8.0 * v1 + 12.0 * v0) * t - (3.0 * a0 - a1) * t2) / (2.0 * t3);
        let c4 = (-30.0 * (q1 - q0) + (14.0 * v1 + 16.0 * v0) * t + (3.0 * a0 - 2.0 * a1) * t2) / (2.0 * t4);
        let c5 = (12.0 * (q1 - q0) - 6.0 * (v1 + v0) * t - (a0 - a1) * t2) / (2.0 * t5);
        Self { t0, duration, c: [q0, v0, a0 / 2.0, c3, c4, c5], end }
    }

    /// Rest-to-rest profile from `q0` to `q1`, as in Section 3.
    pub fn rest_to_rest(t0: f64, duration: f64, q0: f64, q1: f64) -> Self {
        Self::new(t0, duration, (q0, 0.0, 0.0), (q1, 0.0, 0.0))
    }

    /// (q, q̇, q̈) at time `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let tau = t - self.t0;
        if tau <= 0.0 {
            return (self.c[0], self.c[1], 2.0 * self.c[2]);
        }
        if tau >= self.duration {
            return self.end;
        }
        let c = &self.c;
        let q = c[0] + tau * (c[1] + tau * (c[2] + tau * (c[3] + tau * (c[4] + tau * c[5]))));
        let v = c[1] + tau * (2.0 * c[2] + tau * (3.0 * c[3] + tau * (4.0 * c[4] + tau * 5.0 * c[5])));
        let a = 2.0 * c[2] + tau * (6.0 * c[3] + tau * (12.0 * c[4] + tau * 20.0 * c[5]));
        (q, v, a)
    }
}

/// The oblique cut of Figure 5: surface W1–W2, cutting line W3–W4 at depth d_ct,
/// start W5 and end W6 of the tool tip (eqs. 13–15).
#[derive(Clone, Debug, PartialEq)]
pub struct Workpiece {
    pub w1: Vec2,
    pub w2: Vec2,
    /// Depth of cut d_ct (m).
    pub depth: f64,
    /// r_W5/W3: approach distance before the cut (m).
    pub approach: f64,
    /// r_W6/W4: retract distance after the cut (m).
    pub retract: f64,
}

/// The derived points W3…W6 and the slope φ_w.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CutPoints {
    pub slope: f64,
    pub w3: Vec2,
    pub w4: Vec2,
    pub w5: Vec2,
    pub w6: Vec2,
}

impl Workpiece {
    /// The paper's workpiece (Section 3), as in the defaults of [`crate::model::Scenario`].
    pub fn paper() -> Self {
        crate::model::Scenario::default()
            .params::<4>()
            .expect("the default scenario is valid (tested)")
            .contact
            .workpiece()
            .clone()
    }

    /// Slope φ_w of the surface from W1 to W2 (SPEC-NOTES 1).
    pub fn slope(&self) -> f64 {
        let d = self.w2 - self.w1;
        d.y.atan2(d.x)
    }

    /// W3…W6 by eqs. (13)–(15).
    pub fn points(&self) -> CutPoints {
        let phi_w = self.slope();
        let (s, c) = phi_w.sin_cos();
        let down = Vec2::new(self.depth * s, -self.depth * c); // eq. (13)
        let w3 = self.w1 + down;
        let w4 = self.w2 + down;
        let w5 = w3 - Vec2::new(c, s) * self.approach; // eq. (14)
        let w6 = w4 + Vec2::new(c, s) * self.retract; // eq. (15)
        CutPoints { slope: phi_w, w3, w4, w5, w6 }
    }

    /// Depth of `tip` below the surface W1–W2 while it lies within the surface's extent,
    /// else `None` (SPEC-NOTES 4: the tool cuts while its tip is in the material).
    pub fn depth_at(&self, tip: &Vec2) -> Option<f64> {
        let d = self.w2 - self.w1;
        let len = d.norm();
        let t = d / len;
        let rel = tip - self.w1;
        let along = rel.dot(&t);
        let below = -(t.x * rel.y - t.y * rel.x);
        (along >= 0.0 && along <= len && below > 0.0).then_some(below)
    }
}

/// The planned path of Section 3: the tip moves along the line W5 → W6 (eq. 16) with a
/// rest-to-rest quintic, while φ follows its own quintic (SPEC-NOTES 5).
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedPath {
    pub w5: Vec2,
    pub w6: Vec2,
    /// Fraction σ ∈ [0, 1] of the way from W5 to W6; x_C2 = x_W5 + σ (x_W6 − x_W5).
    pub progress: Quintic,
    pub orientation: Quintic,
}

impl PlannedPath {
    /// The path over `[t0, t0 + duration]`, φ from `phi0` to `phi1`.
    pub fn new(points: &CutPoints, t0: f64, duration: f64, phi0: f64, phi1: f64) -> Self {
        Self {
            w5: points.w5,
            w6: points.w6,
            progress: Quintic::rest_to_rest(t0, duration, 0.0, 1.0),
            orientation: Quintic::rest_to_rest(t0, duration, phi0, phi1),
        }
    }

    /// Tool tip and orientation at time `t`. The tip stays on the line of eq. (16).
    pub fn at(&self, t: f64) -> ToolPath {
        let (s, sd, sdd) = self.progress.eval(t);
        let (phi, omega, alpha) = self.orientation.eval(t);
        let d = self.w6 - self.w5;
        ToolPath { pos: self.w5 + d * s, vel: d * sd, acc: d * sdd, phi, omega, alpha }
    }
}
