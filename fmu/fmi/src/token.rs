//! The `guid` / `instantiationToken`, derived from the variable table.
//!
//! The token is a 128-bit FNV-1a hash of a canonical text of the model identifier and every
//! variable (name, value reference, type, causality, variability, start bits, unit, display unit,
//! min, max, dependencies), formatted as `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`. Any change of
//! the interface changes the token, so an XML file written for an older table no longer
//! instantiates the new binary. Descriptions do not enter the hash.

use std::fmt::Write as _;

use crate::variable::{Start, Variable};

const FNV_OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
const FNV_PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;

fn fnv1a_128(bytes: &[u8]) -> u128 {
    bytes.iter().fold(FNV_OFFSET, |hash, &byte| {
        (hash ^ u128::from(byte)).wrapping_mul(FNV_PRIME)
    })
}

fn canonical_text(model_identifier: &str, variables: &[Variable]) -> String {
    let mut text = format!("fmi-export token v1|{model_identifier}\n");
    for variable in variables {
        let start = match variable.start {
            None => "-".to_owned(),
            Some(Start::Float64(v)) => format!("f{:016x}", v.to_bits()),
            Some(Start::Int32(v)) => format!("i{v}"),
            Some(Start::Boolean(v)) => format!("b{v}"),
            Some(Start::String(v)) => format!("s{v:?}"),
        };
        let bound = |b: Option<f64>| b.map_or("-".to_owned(), |v| format!("{:016x}", v.to_bits()));
        let _ = writeln!(
            text,
            "{:?}|{}|{:?}|{:?}|{:?}|{}|{:?}|{:?}|{}|{}|{:?}",
            variable.name,
            variable.value_reference,
            variable.ty,
            variable.causality,
            variable.variability,
            start,
            variable.unit,
            variable.display_unit,
            bound(variable.min),
            bound(variable.max),
            variable.dependencies,
        );
    }
    text
}

/// The token of a model with this identifier and variable table.
pub fn token(model_identifier: &str, variables: &[Variable]) -> String {
    let hash = fnv1a_128(canonical_text(model_identifier, variables).as_bytes());
    let hex = format!("{hash:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &[Variable] = &[Variable::float64(1, "u", "input").input().start_f64(0.0)];

    #[test]
    fn token_is_a_braced_uuid_and_changes_with_the_table() {
        let a = token("M", TABLE);
        assert_eq!(a.len(), 38);
        assert!(a.starts_with('{') && a.ends_with('}'));
        assert_eq!(a, token("M", TABLE), "deterministic");
        let changed = [Variable::float64(1, "u", "input").input().start_f64(1.0)];
        assert_ne!(a, token("M", &changed), "start value enters the token");
        assert_ne!(a, token("N", TABLE), "identifier enters the token");
        let redescribed = [Variable::float64(1, "u", "other words")
            .input()
            .start_f64(0.0)];
        assert_eq!(a, token("M", &redescribed), "descriptions do not");
    }

    #[test]
    fn fnv_matches_reference_vector() {
        // FNV-1a 128 of the empty string is the offset basis; of "a" a published vector.
        assert_eq!(fnv1a_128(b""), FNV_OFFSET);
        assert_eq!(fnv1a_128(b"a"), 0xd228_cb69_6f1a_8caf_7891_2b70_4e4a_8964);
    }
}
