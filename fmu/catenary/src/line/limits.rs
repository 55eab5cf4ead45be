//! The size check of a line: its estimated unknowns and memory against its [`SizeLimits`]
//! (`[limits]` of the line file). The mesher runs it before it allocates anything, so that
//! a line too large for the machine fails with the numbers instead of an allocation abort.

use super::error::LineError;
use super::model::{Line, SizeLimits};
use super::size::estimate_size;

const GIB: f64 = (1u64 << 30) as f64;

/// Refuses a line whose model would exceed its size limits ([`Line::limits`]).
///
/// # Errors
/// [`LineError::TooBig`] with the estimate and the limits.
pub fn check_size(line: &Line) -> Result<(), LineError> {
    let size = estimate_size(line);
    let SizeLimits {
        max_unknowns,
        max_memory_gib,
    } = line.limits;
    let memory_gib = size.bytes as f64 / GIB;
    if size.unknowns > max_unknowns as u64 || memory_gib > max_memory_gib {
        return Err(LineError::TooBig {
            file: line.origin.clone(),
            unknowns: size.unknowns,
            memory_gib,
            max_unknowns,
            max_memory_gib,
        });
    }
    Ok(())
}
