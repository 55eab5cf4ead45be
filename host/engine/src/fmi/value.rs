//! Scalar values for parameters of any FMI type, and setting them by name.

use std::ffi::CString;

use serde::{Deserialize, Serialize};

use super::error::FmuError;
use super::instance::FmuInstance;
use super::loaded::Functions;
use super::model_description::ValueType;

/// A parameter value: boolean, integer, real or text (e.g. the catenary `line`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Value {
    /// Boolean.
    Bool(bool),
    /// Integer.
    Integer(i64),
    /// Real number.
    Real(f64),
    /// Text.
    Text(String),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Bool(v) => write!(f, "{v}"),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Real(v) => write!(f, "{v}"),
            Value::Text(v) => write!(f, "\"{v}\""),
        }
    }
}

impl FmuInstance {
    /// Sets the variable `name` to `value`, converting to the variable's declared type
    /// (an integer is accepted for a real; a real only for a real).
    ///
    /// # Errors
    /// Unknown name, a value that does not fit the type, phase or status errors.
    pub fn set_value(&mut self, name: &str, value: &Value) -> Result<(), FmuError> {
        let variable = self.variable(name)?.clone();
        let reference = [variable.value_reference];
        let mismatch = |expected: &str| FmuError::ValueType {
            fmu: self.name().to_string(),
            name: name.to_string(),
            value: value.to_string(),
            expected: expected.to_string(),
        };
        let type_name = match &variable.value_type {
            ValueType::Float64 => "Float64".to_string(),
            ValueType::Other(t) => t.clone(),
        };
        let functions = &self.loaded().functions;
        let (status, function) = match (functions, type_name.as_str(), value) {
            (_, "Float64", Value::Real(_) | Value::Integer(_)) => {
                let real = match value {
                    Value::Real(v) => *v,
                    Value::Integer(v) => *v as f64,
                    _ => unreachable!(),
                };
                return self.set_f64(&reference, &[real]);
            }
            (Functions::V2(api), "Integer" | "Enumeration", Value::Integer(v)) => {
                let v = i32::try_from(*v).map_err(|_| mismatch("a 32-bit integer"))?;
                // SAFETY: one reference, one value, live handle.
                let status = unsafe { (api.set_integer)(self.handle(), reference.as_ptr(), 1, &v) };
                (status, "fmi2SetInteger")
            }
            (Functions::V2(api), "Boolean", Value::Bool(v)) => {
                let v = *v as i32;
                // SAFETY: as above.
                let status = unsafe { (api.set_boolean)(self.handle(), reference.as_ptr(), 1, &v) };
                (status, "fmi2SetBoolean")
            }
            (Functions::V2(api), "String", Value::Text(v)) => {
                let text = CString::new(v.as_str()).map_err(|_| mismatch("text without NUL"))?;
                let pointer = text.as_ptr();
                // SAFETY: as above; the string lives until after the call.
                let status =
                    unsafe { (api.set_string)(self.handle(), reference.as_ptr(), 1, &pointer) };
                (status, "fmi2SetString")
            }
            (Functions::V3(api), "Int32" | "Enumeration", Value::Integer(v)) => {
                let v = i32::try_from(*v).map_err(|_| mismatch("a 32-bit integer"))?;
                // SAFETY: one reference, one value, live handle.
                let status =
                    unsafe { (api.set_int32)(self.handle(), reference.as_ptr(), 1, &v, 1) };
                (status, "fmi3SetInt32")
            }
            (Functions::V3(api), "Int64", Value::Integer(v)) => {
                // SAFETY: as above.
                let status = unsafe { (api.set_int64)(self.handle(), reference.as_ptr(), 1, v, 1) };
                (status, "fmi3SetInt64")
            }
            (Functions::V3(api), "UInt32", Value::Integer(v)) => {
                let v = u32::try_from(*v).map_err(|_| mismatch("an unsigned 32-bit integer"))?;
                // SAFETY: as above.
                let status =
                    unsafe { (api.set_uint32)(self.handle(), reference.as_ptr(), 1, &v, 1) };
                (status, "fmi3SetUInt32")
            }
            (Functions::V3(api), "UInt64", Value::Integer(v)) => {
                let v = u64::try_from(*v).map_err(|_| mismatch("an unsigned 64-bit integer"))?;
                // SAFETY: as above.
                let status =
                    unsafe { (api.set_uint64)(self.handle(), reference.as_ptr(), 1, &v, 1) };
                (status, "fmi3SetUInt64")
            }
            (Functions::V3(api), "Boolean", Value::Bool(v)) => {
                // SAFETY: as above.
                let status =
                    unsafe { (api.set_boolean)(self.handle(), reference.as_ptr(), 1, v, 1) };
                (status, "fmi3SetBoolean")
            }
            (Functions::V3(api), "String", Value::Text(v)) => {
                let text = CString::new(v.as_str()).map_err(|_| mismatch("text without NUL"))?;
                let pointer = text.as_ptr();
                // SAFETY: as above; the string lives until after the call.
                let status =
                    unsafe { (api.set_string)(self.handle(), reference.as_ptr(), 1, &pointer, 1) };
                (status, "fmi3SetString")
            }
            (_, other, _) => return Err(mismatch(&format!("a value for a {other} variable"))),
        };
        self.check_status(function, status)
    }
}
