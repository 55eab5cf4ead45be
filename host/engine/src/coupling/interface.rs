//! The two FMU interfaces of design.md (pantograph; catenary with N pantographs), checked
//! against a model description and resolved to value references.

use super::names::{CatenaryNames, PantographNames};
use crate::fmi::model_description::{Causality, ModelDescription, ValueType, Variable};

/// An FMU lacks part of the interface it is used for.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum InterfaceError {
    /// A required variable is absent.
    #[error(
        "FMU {fmu} does not have the {interface} interface: no variable '{name}' ({meaning}); \
         map the name in the scenario's [..variables] table if it is called differently"
    )]
    Missing {
        /// FMU label.
        fmu: String,
        /// "pantograph" or "catenary".
        interface: &'static str,
        /// The expected name.
        name: String,
        /// What it should be.
        meaning: &'static str,
    },
    /// The variable exists with the wrong causality.
    #[error(
        "FMU {fmu}: variable '{name}' has causality {found:?}, the {interface} interface needs {expected:?}"
    )]
    Causality {
        /// FMU label.
        fmu: String,
        /// Interface name.
        interface: &'static str,
        /// Variable name.
        name: String,
        /// Causality found.
        found: Causality,
        /// Causality required.
        expected: Causality,
    },
    /// The variable is not a Float64 / Real.
    #[error(
        "FMU {fmu}: variable '{name}' is {found}, the {interface} interface needs Float64 (Real)"
    )]
    NotFloat64 {
        /// FMU label.
        fmu: String,
        /// Interface name.
        interface: &'static str,
        /// Variable name.
        name: String,
        /// Type found.
        found: String,
    },
    /// Two interface variables are the same value (FMI 2 aliases sharing a value reference).
    #[error(
        "FMU {fmu}: '{first}' and '{second}' share valueReference {reference} (FMI 2 aliases of \
         one value), but the {interface} interface needs them as separate variables"
    )]
    SharedReference {
        /// FMU label.
        fmu: String,
        /// Interface name.
        interface: &'static str,
        /// The first variable.
        first: String,
        /// The second variable.
        second: String,
        /// The shared value reference.
        reference: u32,
    },
}

/// Refuses two interface variables (name, reference) that share a reference.
fn distinct(
    fmu: &str,
    interface: &'static str,
    ports: &[(&str, u32)],
) -> Result<(), InterfaceError> {
    for (i, (first, reference)) in ports.iter().enumerate() {
        if let Some((second, _)) = ports[i + 1..].iter().find(|(_, r)| r == reference) {
            return Err(InterfaceError::SharedReference {
                fmu: fmu.to_string(),
                interface,
                first: first.to_string(),
                second: second.to_string(),
                reference: *reference,
            });
        }
    }
    Ok(())
}

/// Value references of one pantograph FMU's interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PantographPorts {
    /// Input contact force.
    pub contact_force: u32,
    /// Output head position.
    pub head_position: u32,
    /// Output head velocity.
    pub head_velocity: u32,
}

/// Value references of one pantograph's slot in the catenary FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct CatenarySlot {
    /// Input head position (name, reference).
    pub head_position: (String, u32),
    /// Input head velocity.
    pub head_velocity: (String, u32),
    /// Output contact force.
    pub contact_force: (String, u32),
    /// Optional output wire height at the contact point.
    pub wire_height: Option<(String, u32)>,
    /// Optional output contact-point position.
    pub position: Option<(String, u32)>,
    /// Optional offset parameter name.
    pub offset: Option<String>,
    /// Optional static-force parameter name (the catenary's initial equilibrium force).
    pub static_force: Option<String>,
}

/// Resolved catenary interface.
#[derive(Debug, Clone, PartialEq)]
pub struct CatenaryPorts {
    /// One slot per pantograph, leading first.
    pub slots: Vec<CatenarySlot>,
    /// Support uplift outputs `support[j].uplift` found, in order (name, reference).
    pub support_uplifts: Vec<(String, u32)>,
    /// Support position variables found (name), in order.
    pub support_positions: Vec<String>,
    /// Name of the pantograph-count parameter if present.
    pub pantograph_count: Option<String>,
    /// Name of the speed parameter if present.
    pub speed: Option<String>,
    /// Name of the internal time-step parameter if present.
    pub time_step: Option<String>,
}

fn check(
    md: &ModelDescription,
    fmu: &str,
    interface: &'static str,
    name: &str,
    meaning: &'static str,
    expected: Causality,
) -> Result<u32, InterfaceError> {
    let variable = md.variable(name).ok_or_else(|| InterfaceError::Missing {
        fmu: fmu.to_string(),
        interface,
        name: name.to_string(),
        meaning,
    })?;
    check_variable(variable, fmu, interface, expected)
}

fn check_variable(
    variable: &Variable,
    fmu: &str,
    interface: &'static str,
    expected: Causality,
) -> Result<u32, InterfaceError> {
    if variable.causality != expected {
        return Err(InterfaceError::Causality {
            fmu: fmu.to_string(),
            interface,
            name: variable.name.clone(),
            found: variable.causality,
            expected,
        });
    }
    if let ValueType::Other(found) = &variable.value_type {
        return Err(InterfaceError::NotFloat64 {
            fmu: fmu.to_string(),
            interface,
            name: variable.name.clone(),
            found: found.clone(),
        });
    }
    Ok(variable.value_reference)
}

/// Checks and resolves the pantograph interface of `md` under the names `names`.
///
/// # Errors
/// [`InterfaceError`] naming the first missing or mistyped variable.
pub fn resolve_pantograph(
    md: &ModelDescription,
    fmu: &str,
    names: &PantographNames,
) -> Result<PantographPorts, InterfaceError> {
    const P: &str = "pantograph";
    let ports = PantographPorts {
        contact_force: check(
            md,
            fmu,
            P,
            &names.contact_force,
            "input contact force, N",
            Causality::Input,
        )?,
        head_position: check(
            md,
            fmu,
            P,
            &names.head_position,
            "output head position, m",
            Causality::Output,
        )?,
        head_velocity: check(
            md,
            fmu,
            P,
            &names.head_velocity,
            "output head velocity, m/s",
            Causality::Output,
        )?,
    };
    distinct(
        fmu,
        P,
        &[
            (&names.contact_force, ports.contact_force),
            (&names.head_position, ports.head_position),
            (&names.head_velocity, ports.head_velocity),
        ],
    )?;
    Ok(ports)
}

/// `pattern` with `key` (`{i}` or `{j}`) replaced by the 1-based `index`.
pub fn indexed(pattern: &str, key: &str, index: usize) -> String {
    pattern.replace(key, &index.to_string())
}

fn optional_output(
    md: &ModelDescription,
    fmu: &str,
    name: String,
) -> Result<Option<(String, u32)>, InterfaceError> {
    match md.variable(&name) {
        None => Ok(None),
        Some(v) => Ok(Some((
            name,
            check_variable(v, fmu, "catenary", Causality::Output)?,
        ))),
    }
}

/// Checks and resolves the catenary interface for `pantographs` pantographs.
///
/// # Errors
/// [`InterfaceError`] naming the first missing or mistyped variable (a catenary with fewer
/// pantograph slots than requested fails on the first missing slot).
pub fn resolve_catenary(
    md: &ModelDescription,
    fmu: &str,
    names: &CatenaryNames,
    pantographs: usize,
) -> Result<CatenaryPorts, InterfaceError> {
    const C: &str = "catenary";
    let mut slots = Vec::with_capacity(pantographs);
    for i in 1..=pantographs {
        let name = |pattern: &str| indexed(pattern, "{i}", i);
        let head_position = name(&names.head_position);
        let head_velocity = name(&names.head_velocity);
        let contact_force = name(&names.contact_force);
        slots.push(CatenarySlot {
            head_position: (
                head_position.clone(),
                check(
                    md,
                    fmu,
                    C,
                    &head_position,
                    "input collector displacement, m",
                    Causality::Input,
                )?,
            ),
            head_velocity: (
                head_velocity.clone(),
                check(
                    md,
                    fmu,
                    C,
                    &head_velocity,
                    "input collector velocity, m/s",
                    Causality::Input,
                )?,
            ),
            contact_force: (
                contact_force.clone(),
                check(
                    md,
                    fmu,
                    C,
                    &contact_force,
                    "output contact force, N",
                    Causality::Output,
                )?,
            ),
            wire_height: optional_output(md, fmu, name(&names.wire_height))?,
            position: optional_output(md, fmu, name(&names.position))?,
            offset: Some(name(&names.offset)).filter(|n| md.variable(n).is_some()),
            static_force: Some(name(&names.static_force)).filter(|n| md.variable(n).is_some()),
        });
    }
    let mut support_uplifts = Vec::new();
    let mut support_positions = Vec::new();
    for j in 1.. {
        match optional_output(md, fmu, indexed(&names.support_uplift, "{j}", j))? {
            Some(port) => support_uplifts.push(port),
            None => break,
        }
        let position = indexed(&names.support_position, "{j}", j);
        if md.variable(&position).is_some() {
            support_positions.push(position);
        }
    }
    let mut coupled: Vec<(&str, u32)> = Vec::new();
    for slot in &slots {
        for (name, reference) in [
            &slot.head_position,
            &slot.head_velocity,
            &slot.contact_force,
        ] {
            coupled.push((name, *reference));
        }
    }
    distinct(fmu, C, &coupled)?;
    let present = |name: &str| Some(name.to_string()).filter(|n| md.variable(n).is_some());
    Ok(CatenaryPorts {
        slots,
        support_uplifts,
        support_positions,
        pantograph_count: present(&names.pantograph_count),
        speed: present(&names.speed),
        time_step: present(&names.time_step),
    })
}
