//! One collector: where it is, how high it is, and the penalty law.

use serde::{Deserialize, Serialize};

/// Collector head height over a step, affine in the contact force $F$:
/// $h(t, F) = h_0 + \dot h_0 (t - t_0) - c\,F$ (m, displacement from the static position,
/// up positive; $F$ positive pushes the head down).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CollectorLaw {
    /// Time the law is anchored at (s).
    pub t0: f64,
    /// Head displacement at `t0` (m).
    pub position: f64,
    /// Head velocity used for the extrapolation (m/s).
    pub velocity: f64,
    /// Compliance of the head over the step (m/N, ≥ 0): 0 in co-simulation.
    pub compliance: f64,
}

impl CollectorLaw {
    /// The head held at its static position.
    pub const STATIC: Self = Self {
        t0: 0.0,
        position: 0.0,
        velocity: 0.0,
        compliance: 0.0,
    };

    /// Head displacement at `t` under a zero contact force (m).
    pub fn free_position(&self, t: f64) -> f64 {
        self.position + self.velocity * (t - self.t0)
    }
}

/// A pantograph's collector moving along the line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Collector {
    /// Design x at t = 0 (m).
    pub x0: f64,
    /// Speed along +x (m/s).
    pub speed: f64,
    /// Height of the collector's static position (m, absolute z): the wire height under the
    /// static force plus the static penetration $F_s / k_c$.
    pub static_height: f64,
    /// Motion of the head over the current step.
    pub law: CollectorLaw,
}

impl Collector {
    /// Design x at time `t` (m).
    pub fn x(&self, t: f64) -> f64 {
        self.x0 + self.speed * t
    }
}

/// Contact quantities of one collector at the last force evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ContactOutput {
    /// Design x of the contact point (m).
    pub x: f64,
    /// Contact force (N, positive = compression).
    pub force: f64,
    /// Contact-wire height at the contact point (m, absolute z).
    pub wire_height: f64,
    /// Head displacement from its static position consistent with `force` (m).
    pub head_position: f64,
    /// In contact (penetration > 0).
    pub in_contact: bool,
    /// Over the line (a contact-wire element under the collector).
    pub on_line: bool,
    /// Contact wires touched (two where the collector passes an overlap and both run low).
    #[serde(default)]
    pub wires_touched: usize,
}

/// Penalty contact force for a penetration $g_0$ at zero force and head compliance $c$:
/// $F = k_c g_0 / (1 + k_c c)$ if $g_0 > 0$, else 0; returns (F, ∂F/∂g₀).
pub(crate) fn penalty_force(stiffness: f64, free_penetration: f64, compliance: f64) -> (f64, f64) {
    if free_penetration > 0.0 {
        let effective = stiffness / (1.0 + stiffness * compliance);
        (effective * free_penetration, effective)
    } else {
        (0.0, 0.0)
    }
}
