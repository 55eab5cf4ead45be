//! FMI status codes (identical numbering in FMI 2 and FMI 3) and the worst-of rule.

use crate::model::ModelError;

/// `fmi2Status` / `fmi3Status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Suspicious but usable.
    Warning = 1,
    /// The step was not completed; the previous state is intact.
    Discard = 2,
    /// The call failed; the instance needs a restored state or a reset.
    Error = 3,
    /// The instance is broken; only free it.
    Fatal = 4,
}

impl Status {
    /// The C value.
    pub fn code(self) -> i32 {
        self as i32
    }

    /// The log category a message with this status is filed under.
    pub fn category(self) -> &'static str {
        match self {
            Status::Ok => "logEvents",
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
        }
    }
}

impl From<&ModelError> for Status {
    fn from(error: &ModelError) -> Self {
        match error {
            ModelError::StepDiscarded(_) => Status::Discard,
            _ => Status::Error,
        }
    }
}

/// The log categories every FMU declares (`<LogCategories>`), with their descriptions.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "life-cycle events and informational messages"),
    ("logStatusWarning", "calls that returned Warning"),
    ("logStatusDiscard", "calls that returned Discard"),
    ("logStatusError", "calls that returned Error"),
    ("logStatusFatal", "calls that returned Fatal"),
    ("logAll", "all of the above"),
];
