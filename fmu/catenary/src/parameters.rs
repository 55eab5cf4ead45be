//! Every user-settable catenary parameter, once: name, unit, range, default and meaning.
//!
//! The Catenary FMU's variable table (crate `catenary-fmu`), the host's monolithic run and the
//! validation read these; nothing else writes a catenary default. [`CatenaryParameters`] holds
//! the values of one run and turns them into a [`crate::simulation::SimulationConfig`]
//! (`CatenaryParameters::config`, in [`crate::simulation`]); [`CatenaryParameters::set`] sets one by its name, so the
//! FMU and the host accept the same names with the same checks.

use serde::{Deserialize, Serialize};

/// A real parameter: its name (as in the FMU), unit, default and valid range (inclusive).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RealParameter {
    /// Name, as in the FMU's variable table and the scenario files.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Default value (in `unit`).
    pub default: f64,
    /// Smallest valid value.
    pub min: f64,
    /// Largest valid value.
    pub max: f64,
    /// What it is and where the default comes from.
    pub description: &'static str,
}

impl RealParameter {
    /// `value` if it is finite and inside the range, else why not.
    ///
    /// # Errors
    /// [`ParameterError::OutOfRange`] naming the parameter and its range.
    pub fn check(&self, value: f64) -> Result<f64, ParameterError> {
        if value.is_finite() && (self.min..=self.max).contains(&value) {
            Ok(value)
        } else {
            Err(ParameterError::OutOfRange {
                name: self.name,
                value,
                min: self.min,
                max: self.max,
                unit: self.unit,
            })
        }
    }
}

/// Train speed (m/s); 320 km/h is the EN 50318 reference case. Must be > 0: FMI bounds are
/// inclusive, so the smallest positive `f64` stands for it. The upper bound is the line's
/// contact-wire wave speed, checked when the line is known
/// (`crate::simulation::SimulationError::Supercritical`).
pub const SPEED: RealParameter = RealParameter {
    name: "speed",
    unit: "m/s",
    default: 320.0 / 3.6,
    min: f64::MIN_POSITIVE,
    max: f64::MAX,
    description: "train speed, > 0 and below the contact-wire wave speed",
};

/// Penalty contact stiffness (N/m).
pub const CONTACT_STIFFNESS: RealParameter = RealParameter {
    name: "contact_stiffness",
    unit: "N/m",
    default: 50e3,
    min: 1.0,
    max: f64::MAX,
    description: "penalty contact stiffness (50 kN/m recalled for the benchmark; the seed uses 200 kN/m)",
};

/// Contact-wire tension override (N); 0 keeps the line file's value.
pub const CONTACT_WIRE_TENSION: RealParameter = RealParameter {
    name: "contact_wire_tension",
    unit: "N",
    default: 0.0,
    min: 0.0,
    max: f64::MAX,
    description: "contact-wire tension override, 0 = the line file's value",
};

/// Messenger-wire tension override (N); 0 keeps the line file's value.
pub const MESSENGER_WIRE_TENSION: RealParameter = RealParameter {
    name: "messenger_wire_tension",
    unit: "N",
    default: 0.0,
    min: 0.0,
    max: f64::MAX,
    description: "messenger-wire tension override, 0 = the line file's value",
};

/// Mass-proportional Rayleigh damping α (1/s).
pub const RAYLEIGH_ALPHA: RealParameter = RealParameter {
    name: "rayleigh_alpha",
    unit: "1/s",
    default: 0.0125,
    min: 0.0,
    max: f64::MAX,
    description: "mass-proportional Rayleigh damping (0.0125 1/s: benchmark value as recalled, unverified)",
};

/// Stiffness-proportional Rayleigh damping β (s).
pub const RAYLEIGH_BETA: RealParameter = RealParameter {
    name: "rayleigh_beta",
    unit: "s",
    default: 1e-4,
    min: 0.0,
    max: f64::MAX,
    description: "stiffness-proportional Rayleigh damping (1e-4 s: benchmark value as recalled, unverified)",
};

/// Internal time step (s); 0.5 ms = 2 kHz, the step of the seed and of docs/validation.md.
/// At most 2 ms: measured on the EN 50318 line at 320 km/h (one pantograph, monolithic and
/// co-simulated, 2 s), 2, 3 and 4 ms run; at 5 ms the iteration matrix
/// $K + M/(\beta\Delta t^2)$ stops being positive definite after 0.5–1 s and at 10–50 ms after
/// 0.2 s (slack droppers and the moving contact make $K$ indefinite, and the mass term that
/// outweighs it falls as $1/\Delta t^2$). The contact-force statistics need far shorter steps
/// anyway (docs/cosimulation.md compares 0.25–1 ms).
pub const TIME_STEP: RealParameter = RealParameter {
    name: "time_step",
    unit: "s",
    default: 5e-4,
    min: 1e-6,
    max: 2e-3,
    description: "internal time step; the communication step must be a whole multiple of it",
};

/// Static contact force of a pantograph (N): the catenary starts in equilibrium under it. The
/// default is the EN 50318 reference pantograph's 169 N.
pub const STATIC_FORCE: RealParameter = RealParameter {
    name: "static_force",
    unit: "N",
    default: 169.0,
    min: 0.0,
    max: f64::MAX,
    description: "static contact force: the catenary starts in equilibrium under it (match the pantograph)",
};

/// Absolute track x of a pantograph's contact point at the start time (m).
pub const OFFSET: RealParameter = RealParameter {
    name: "offset",
    unit: "m",
    default: 0.0,
    min: f64::MIN,
    max: f64::MAX,
    description: "absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)",
};

/// Relative residual tolerance of the nonlinear model's Newton iteration (dimensionless), times
/// the largest inertia, damping or net force of the step. 1e-3 moves none of the EN 50318
/// statistics by 0.01 N against 1e-8 (docs/performance.md, lever 1); 1e-8 is the tight
/// reference.
pub const NEWTON_RELATIVE_TOLERANCE: RealParameter = RealParameter {
    name: "newton_relative_tolerance",
    unit: "1",
    default: 1e-3,
    min: 0.0,
    max: 1.0,
    description: "relative residual tolerance of the nonlinear model's Newton iteration, times the largest inertia, damping or net force (1e-8 for a tight reference); unused by the linearised model",
};

/// Default line: the EN 50318 reference catenary (built in).
pub const DEFAULT_LINE: &str = "en50318";

/// Name of the text parameter choosing the catenary model ([`CatenaryModel::name`]).
pub const MODEL: &str = "model";

/// Default catenary model: the nonlinear model, the one validated against seed Table 2 (the
/// linearised model misses the 0.5 % accuracy target on Fmin, docs/performance.md).
pub const DEFAULT_MODEL: CatenaryModel = CatenaryModel::Nonlinear;

/// Which catenary model a [`crate::simulation::CatenarySimulation`] integrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CatenaryModel {
    /// Linearised about the form-found static equilibrium, one factorisation for the run,
    /// moving contacts and slack droppers as local low-rank corrections
    /// ([`crate::linearised::LinearisedStepper`]): about one mass product and one solve per
    /// step (accuracy against the nonlinear model in docs/performance.md).
    Linearised,
    /// The full nonlinear ANCF model, (modified) Newton every step
    /// ([`crate::dynamics::Stepper`], tolerance `dynamics.relative_tolerance`): the reference
    /// and the default ([`DEFAULT_MODEL`]).
    Nonlinear,
    /// The same nonlinear model split into its linearisation about the static state (solved
    /// with the linearised model's one factorisation and low-rank events) and the nonlinear
    /// remainder, iterated every step to the nonlinear model's residual tolerance
    /// ([`crate::linearised::LinearisedStepper::try_new_with`]).
    Split,
}

impl Default for CatenaryModel {
    fn default() -> Self {
        DEFAULT_MODEL
    }
}

impl CatenaryModel {
    /// Every model, in the order of [`Self::name`]'s list.
    pub const ALL: [Self; 3] = [Self::Linearised, Self::Nonlinear, Self::Split];

    /// The name used by the FMU parameter `model` and `contactline run --catenary-model`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Linearised => "linearised",
            Self::Nonlinear => "nonlinear",
            Self::Split => "split",
        }
    }

    /// The model of a name of [`Self::name`].
    ///
    /// # Errors
    /// A message listing the names.
    pub fn from_name(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                format!("unknown catenary model '{name}': expected linearised, nonlinear or split")
            })
    }
}

impl std::fmt::Display for CatenaryModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The real parameters that [`CatenaryParameters::set`] accepts by name.
pub const REAL_PARAMETERS: [RealParameter; 8] = [
    SPEED,
    CONTACT_STIFFNESS,
    CONTACT_WIRE_TENSION,
    MESSENGER_WIRE_TENSION,
    RAYLEIGH_ALPHA,
    RAYLEIGH_BETA,
    TIME_STEP,
    NEWTON_RELATIVE_TOLERANCE,
];

/// A parameter that cannot be set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    /// Not a catenary parameter.
    #[error("unknown catenary parameter '{0}' (known: line, model, {known})", known = REAL_PARAMETERS.map(|p| p.name).join(", "))]
    Unknown(String),
    /// Outside its range, or not finite.
    #[error(
        "catenary parameter '{name}' = {value} {unit} is out of range [{min}, {max}] {unit}",
        value = crate::number::Compact(*.value),
        min = crate::number::Compact(*.min),
        max = crate::number::Compact(*.max)
    )]
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Smallest valid value.
        min: f64,
        /// Largest valid value.
        max: f64,
        /// Unit.
        unit: &'static str,
    },
    /// A number given for `line` or text for a number.
    #[error("catenary parameter '{name}' expects {expected}")]
    Type {
        /// Parameter name.
        name: String,
        /// What it expects.
        expected: &'static str,
    },
}

/// A value given for a parameter by name.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue<'a> {
    /// A number.
    Real(f64),
    /// Text (the line, the model).
    Text(&'a str),
}

/// The catenary-wide parameters of one run (the pantograph placements are separate:
/// `simulation::PantographPlacement`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CatenaryParameters {
    /// Built-in line name or path to a line TOML file ([`DEFAULT_LINE`]).
    pub line: String,
    /// [`SPEED`].
    pub speed: f64,
    /// [`CONTACT_STIFFNESS`].
    pub contact_stiffness: f64,
    /// [`CONTACT_WIRE_TENSION`].
    pub contact_wire_tension: f64,
    /// [`MESSENGER_WIRE_TENSION`].
    pub messenger_wire_tension: f64,
    /// [`RAYLEIGH_ALPHA`].
    pub rayleigh_alpha: f64,
    /// [`RAYLEIGH_BETA`].
    pub rayleigh_beta: f64,
    /// [`TIME_STEP`].
    pub time_step: f64,
    /// [`MODEL`] ([`DEFAULT_MODEL`]).
    pub model: CatenaryModel,
    /// [`NEWTON_RELATIVE_TOLERANCE`].
    pub newton_relative_tolerance: f64,
}

impl Default for CatenaryParameters {
    fn default() -> Self {
        Self {
            line: DEFAULT_LINE.to_string(),
            speed: SPEED.default,
            contact_stiffness: CONTACT_STIFFNESS.default,
            contact_wire_tension: CONTACT_WIRE_TENSION.default,
            messenger_wire_tension: MESSENGER_WIRE_TENSION.default,
            rayleigh_alpha: RAYLEIGH_ALPHA.default,
            rayleigh_beta: RAYLEIGH_BETA.default,
            time_step: TIME_STEP.default,
            model: DEFAULT_MODEL,
            newton_relative_tolerance: NEWTON_RELATIVE_TOLERANCE.default,
        }
    }
}

impl CatenaryParameters {
    /// The field of the real parameter `name`, if there is one.
    fn real_mut(&mut self, name: &str) -> Option<(&mut f64, RealParameter)> {
        let spec = REAL_PARAMETERS.into_iter().find(|p| p.name == name)?;
        let slot = match name {
            "speed" => &mut self.speed,
            "contact_stiffness" => &mut self.contact_stiffness,
            "contact_wire_tension" => &mut self.contact_wire_tension,
            "messenger_wire_tension" => &mut self.messenger_wire_tension,
            "rayleigh_alpha" => &mut self.rayleigh_alpha,
            "rayleigh_beta" => &mut self.rayleigh_beta,
            "time_step" => &mut self.time_step,
            "newton_relative_tolerance" => &mut self.newton_relative_tolerance,
            _ => unreachable!("REAL_PARAMETERS and real_mut list the same names"),
        };
        Some((slot, spec))
    }

    /// The value of the real parameter `name`.
    pub fn real(&self, name: &str) -> Option<f64> {
        Some(match name {
            "speed" => self.speed,
            "contact_stiffness" => self.contact_stiffness,
            "contact_wire_tension" => self.contact_wire_tension,
            "messenger_wire_tension" => self.messenger_wire_tension,
            "rayleigh_alpha" => self.rayleigh_alpha,
            "rayleigh_beta" => self.rayleigh_beta,
            "time_step" => self.time_step,
            "newton_relative_tolerance" => self.newton_relative_tolerance,
            _ => return None,
        })
    }

    /// Sets the parameter `name` (`line`, [`MODEL`] or one of [`REAL_PARAMETERS`]).
    ///
    /// # Errors
    /// [`ParameterError`] naming the parameter: unknown, wrong type or out of range.
    pub fn set(&mut self, name: &str, value: ParameterValue<'_>) -> Result<(), ParameterError> {
        match (name, value) {
            ("line", ParameterValue::Text(text)) => {
                self.line = text.to_string();
                Ok(())
            }
            ("line", ParameterValue::Real(_)) => Err(ParameterError::Type {
                name: name.into(),
                expected: "a built-in line name or a path",
            }),
            (MODEL, ParameterValue::Text(text)) => {
                self.model = CatenaryModel::from_name(text).map_err(|_| ParameterError::Type {
                    name: name.into(),
                    expected: "linearised or nonlinear",
                })?;
                Ok(())
            }
            (MODEL, ParameterValue::Real(_)) => Err(ParameterError::Type {
                name: name.into(),
                expected: "linearised or nonlinear",
            }),
            (_, value) => {
                let (slot, spec) = self
                    .real_mut(name)
                    .ok_or_else(|| ParameterError::Unknown(name.to_string()))?;
                let ParameterValue::Real(v) = value else {
                    return Err(ParameterError::Type {
                        name: name.into(),
                        expected: "a number",
                    });
                };
                *slot = spec.check(v)?;
                Ok(())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_lies_in_its_range() {
        for p in REAL_PARAMETERS.iter().chain([&STATIC_FORCE, &OFFSET]) {
            assert_eq!(p.check(p.default), Ok(p.default), "{}", p.name);
        }
    }

    #[test]
    fn set_by_name_checks_name_type_and_range() {
        let mut p = CatenaryParameters::default();
        p.set("contact_stiffness", ParameterValue::Real(2e5))
            .unwrap();
        assert_eq!(p.contact_stiffness, 2e5);
        assert_eq!(p.real("contact_stiffness"), Some(2e5));
        let unknown = p.set("k9", ParameterValue::Real(1.0)).unwrap_err();
        assert!(
            unknown
                .to_string()
                .contains("unknown catenary parameter 'k9'")
        );
        assert!(unknown.to_string().contains("time_step"), "{unknown}");
        let range = p.set("time_step", ParameterValue::Real(-1.0)).unwrap_err();
        assert!(matches!(
            range,
            ParameterError::OutOfRange {
                name: "time_step",
                ..
            }
        ));
        let nan = p.set("rayleigh_beta", ParameterValue::Real(f64::NAN));
        assert!(nan.is_err());
        assert!(p.set("line", ParameterValue::Real(1.0)).is_err());
        assert!(p.set("speed", ParameterValue::Text("fast")).is_err());
        p.set("line", ParameterValue::Text("short-3span")).unwrap();
        assert_eq!(p.line, "short-3span");
        p.set("model", ParameterValue::Text("linearised")).unwrap();
        assert_eq!(p.model, CatenaryModel::Linearised);
        let model = p.set("model", ParameterValue::Text("stiff")).unwrap_err();
        assert!(
            model.to_string().contains("linearised or nonlinear"),
            "{model}"
        );
        p.set("newton_relative_tolerance", ParameterValue::Real(1e-8))
            .unwrap();
        assert_eq!(p.newton_relative_tolerance, 1e-8);
    }

    #[test]
    fn config_applies_every_parameter() {
        let p = CatenaryParameters {
            contact_wire_tension: 25e3,
            time_step: 2.5e-4,
            rayleigh_alpha: 0.5,
            ..CatenaryParameters::default()
        };
        let line = crate::line::builtin_line("en50318").unwrap();
        let config = p.config(line, Vec::new());
        assert!(
            config
                .line
                .sections
                .iter()
                .all(|s| s.contact_wire.tension == 25e3)
        );
        assert_eq!(config.dynamics.dt, 2.5e-4);
        assert_eq!(config.dynamics.rayleigh.alpha, 0.5);
        assert_eq!(config.dynamics.rayleigh.beta, RAYLEIGH_BETA.default);
        assert_eq!(config.contact_stiffness, CONTACT_STIFFNESS.default);
    }
}
