//! The physical role of every coupling connection of an imported package: the catenary's
//! inputs `pantograph[i].head_position` (m) and `.head_velocity` (m/s) and its output
//! `pantograph[i].contact_force` (N) must be joined to pantograph variables of that role. The
//! connection list alone cannot tell: a package that crosses a pantograph's head position and
//! velocity onto the catenary's inputs has the right shape and runs with another meaning
//! (σ 2.2 N instead of 28 N), so each end is checked for its causality, its unit, and, where
//! the pantograph uses the interface's own names, for the name of its role.

use contactline_engine::coupling::interface::indexed;
use contactline_engine::fmi::model_description::{Causality, ModelDescription};

use crate::scenario::{CatenaryNames, PantographNames};

use super::SspError;

/// Checks the catenary–pantograph connections of `found` (pantograph i+1 is slot i+1).
///
/// # Errors
/// [`SspError::Coupling`] naming the connection and the role it breaks.
pub fn check(
    catenary: (&str, &ModelDescription),
    pantographs: &[(&str, &ModelDescription, &PantographNames)],
) -> Result<(), SspError> {
    let names = CatenaryNames::default();
    let roles = PantographNames::default();
    for (i, (pantograph, md, chosen)) in pantographs.iter().enumerate() {
        let slot = i + 1;
        for (role, catenary_template, pantograph_variable, default_name, unit, into_catenary) in [
            (
                "head position",
                &names.head_position,
                &chosen.head_position,
                &roles.head_position,
                "m",
                true,
            ),
            (
                "head velocity",
                &names.head_velocity,
                &chosen.head_velocity,
                &roles.head_velocity,
                "m/s",
                true,
            ),
            (
                "contact force",
                &names.contact_force,
                &chosen.contact_force,
                &roles.contact_force,
                "N",
                false,
            ),
        ] {
            let catenary_variable = indexed(catenary_template, "{i}", slot);
            let (catenary_md, pantograph_md) = (catenary.1, *md);
            let connection = if into_catenary {
                format!(
                    "{pantograph}.{pantograph_variable} -> {}.{catenary_variable}",
                    catenary.0
                )
            } else {
                format!(
                    "{}.{catenary_variable} -> {pantograph}.{pantograph_variable}",
                    catenary.0
                )
            };
            let refuse = |problem: String| {
                Err(SspError::Coupling(format!(
                    "connection {connection} ({role} of pantograph {slot}): {problem}"
                )))
            };
            let (Some(at_catenary), Some(at_pantograph)) = (
                catenary_md.variable(&catenary_variable),
                pantograph_md.variable(pantograph_variable),
            ) else {
                // Missing variables are reported by the interface check.
                continue;
            };
            let (catenary_causality, pantograph_causality) = if into_catenary {
                (Causality::Input, Causality::Output)
            } else {
                (Causality::Output, Causality::Input)
            };
            if at_catenary.causality != catenary_causality
                || at_pantograph.causality != pantograph_causality
            {
                return refuse(format!(
                    "{pantograph}.{pantograph_variable} has causality {:?} and \
                     {}.{catenary_variable} {:?}; the {role} goes from an output to an input",
                    at_pantograph.causality, catenary.0, at_catenary.causality
                ));
            }
            for (owner, variable) in [(catenary.0, at_catenary), (pantograph, at_pantograph)] {
                if let Some(declared) = &variable.unit
                    && declared != unit
                {
                    return refuse(format!(
                        "{owner}.{} has unit '{declared}', a {role} is in {unit}",
                        variable.name
                    ));
                }
            }
            // A pantograph with the interface's own names: each role is its own variable.
            let crossed = [
                &roles.head_position,
                &roles.head_velocity,
                &roles.contact_force,
            ]
            .into_iter()
            .any(|other| other != default_name && pantograph_variable == other);
            if crossed {
                return refuse(format!(
                    "'{pantograph_variable}' is the pantograph interface's name of another role \
                     than the {role} (crossed connections?)"
                ));
            }
        }
    }
    Ok(())
}
