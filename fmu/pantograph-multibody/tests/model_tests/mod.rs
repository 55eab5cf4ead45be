mod closure;
mod energy;
mod lagrange;
mod modes;
mod statics;
mod stepping;

use pantograph_multibody::kinematics::FrameKinematics;
use pantograph_multibody::{MultibodyPantograph, PantographParameters};

/// Default pantograph at the given speed (km/h).
pub fn pantograph_at(speed_kmh: f64) -> MultibodyPantograph {
    MultibodyPantograph::try_new(PantographParameters {
        speed: speed_kmh / 3.6,
        ..PantographParameters::default()
    })
    .expect("default parameters build")
}

/// Positions (x, z) of the body centres, E, and body angles from the *values* of the
/// closure only (no jet derivatives): the independent path for finite-difference checks.
pub struct Configuration {
    pub centres: [(f64, f64); 3],
    pub angles: [f64; 3],
    pub head_joint: (f64, f64),
}

pub fn configuration(p: &PantographParameters, alpha: f64) -> Configuration {
    let k = FrameKinematics::try_at(p, alpha).expect("assembled");
    let point = |q: pantograph_multibody::kinematics::PlanePoint| (q.x.value, q.z.value);
    Configuration {
        centres: [
            point(k.lower_arm_centre),
            point(k.lower_link_centre),
            point(k.upper_arm_centre),
        ],
        angles: [
            k.alpha.value,
            k.beta.value,
            std::f64::consts::PI - k.gamma.value,
        ],
        head_joint: point(k.e),
    }
}
