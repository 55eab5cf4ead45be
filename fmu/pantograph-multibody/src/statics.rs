//! Static set-up: the working angle, the uplift moment $M_0$ and the equilibrium state.
//!
//! The entry point is [`StaticSetup::try_new`]. Order: (1) find the rising angle $\alpha_w$ at
//! which the head joint E is at the working height; (2) choose $M_0$ so that, without wind,
//! the frame holds head weight plus the static contact force there:
//! $M_0 = G(\alpha_w) + (m_h g + F_0)\,\Delta(\alpha_w)$, and the moment slope $k_u$ so that the
//! frame's equivalent roof stiffness is `frame_stiffness`; (3) choose the suspension offset
//! $h_0 = (m_h g + F_0)/k_h$ so that the head sits at E ($z_h = z_E$) in that state. Because
//! the aerodynamic uplift acts on the head, the same state is in equilibrium at any speed
//! under the contact force $F_0 + F_a(v)$.

use thiserror::Error;

use crate::equations::{FrameTerms, PantographState, Preload};
use crate::kinematics::ClosureError;
use crate::parameters::PantographParameters;

/// The static set-up cannot be made.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StaticError {
    /// No assembled, rising configuration reaches the working height.
    #[error(
        "working height {height} m is not reachable: the frame reaches {lowest} m to {highest} m"
    )]
    WorkingHeightUnreachable {
        /// Requested working height (m).
        height: f64,
        /// Lowest head-joint height found (m).
        lowest: f64,
        /// Highest head-joint height found (m).
        highest: f64,
    },
    /// The frame does not raise the head at the working angle ($\Delta \le 0$).
    #[error(
        "the head does not rise with the frame at rising angle {alpha} rad (dz_E/dalpha = {lever} m/rad)"
    )]
    NotRising {
        /// Rising angle (rad).
        alpha: f64,
        /// $\Delta$ (m/rad).
        lever: f64,
    },
    /// Loop closure failed.
    #[error(transparent)]
    Closure(#[from] ClosureError),
}

/// Constants of the static set-up and the equilibrium state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticSetup {
    /// Rising angle at the working height $\alpha_w$ (rad).
    pub working_angle: f64,
    /// $M_0$ and $h_0$.
    pub preload: Preload,
    /// The equilibrium state at the working height (at rest).
    pub equilibrium: PantographState,
}

/// Scan step over the rising angle when bracketing the working height (rad).
const SCAN_STEP: f64 = 0.002;

impl StaticSetup {
    /// Makes the static set-up for `p`.
    ///
    /// # Errors
    /// [`StaticError`] when the working height is out of reach or the frame folds there.
    pub fn try_new(p: &PantographParameters) -> Result<Self, StaticError> {
        let working_angle = working_angle(p)?;
        let terms = FrameTerms::try_at(p, working_angle)?;
        if terms.head_lever <= 0.0 {
            return Err(StaticError::NotRising {
                alpha: working_angle,
                lever: terms.head_lever,
            });
        }
        let carried = p.head_mass * p.gravity + p.static_force;
        // frame stiffness at E: (G' + carried·Δ' + k_u)/Δ² = frame_stiffness
        let lever2 = terms.head_lever * terms.head_lever;
        let uplift_moment_stiffness = p.frame_stiffness * lever2
            - terms.gravity_moment_slope
            - carried * terms.head_lever_slope;
        let preload = Preload {
            uplift_moment: terms.gravity_moment + carried * terms.head_lever,
            uplift_moment_stiffness,
            working_angle,
            spring_offset: carried / p.head_stiffness,
        };
        let equilibrium = PantographState {
            alpha: working_angle,
            head_height: terms.head_joint_height,
            alpha_rate: 0.0,
            head_rate: 0.0,
        };
        Ok(Self {
            working_angle,
            preload,
            equilibrium,
        })
    }
}

/// Contact force that holds the pantograph at rest at rising angle `alpha` (N): the
/// frame's vertical force at E, $(M(\alpha) - G)/\Delta$, minus head weight, plus aerodynamic uplift.
///
/// # Errors
/// [`ClosureError`] when the frame cannot be assembled at `alpha`.
pub fn static_contact_force(
    p: &PantographParameters,
    preload: &Preload,
    alpha: f64,
) -> Result<f64, ClosureError> {
    let terms = FrameTerms::try_at(p, alpha)?;
    Ok(
        (preload.uplift_moment_at(alpha) - terms.gravity_moment) / terms.head_lever
            - p.head_mass * p.gravity
            + p.aerodynamic_uplift(),
    )
}

/// The rising angle at which the head joint is at the working height, on the rising branch.
fn working_angle(p: &PantographParameters) -> Result<f64, StaticError> {
    let target = p.working_height;
    let height_error =
        |alpha: f64| FrameTerms::try_at(p, alpha).map(|t| t.head_joint_height - target);
    let (mut lowest, mut highest) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut previous: Option<(f64, f64)> = None;
    let steps = (std::f64::consts::FRAC_PI_2 / SCAN_STEP) as usize;
    for i in 1..steps {
        let alpha = i as f64 * SCAN_STEP;
        let Ok(error) = height_error(alpha) else {
            previous = None;
            continue;
        };
        lowest = lowest.min(error + target);
        highest = highest.max(error + target);
        if let Some((alpha_before, error_before)) = previous
            && error_before < 0.0
            && error >= 0.0
        {
            return bisect(&height_error, alpha_before, alpha).map_err(StaticError::from);
        }
        previous = Some((alpha, error));
    }
    Err(StaticError::WorkingHeightUnreachable {
        height: target,
        lowest,
        highest,
    })
}

/// Bisection to rounding on a bracket with f(lo) < 0 ≤ f(hi).
fn bisect(
    f: &impl Fn(f64) -> Result<f64, ClosureError>,
    mut lo: f64,
    mut hi: f64,
) -> Result<f64, ClosureError> {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid)? < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}
