//! `AllTypes`: a self-test FMU with variables of every type the glue supports.
//!
//! `integral' = gain·u + offset` (exact for held inputs), counted steps, a Boolean switch, a
//! String label whose length is a calculated parameter (the label `panic` panics, to test the
//! glue's `catch_unwind`), the resource directory as a calculated
//! String, and a termination request when `steps` reaches `limit`.

use std::path::Path;

use fmi_export::{
    DefaultExperiment, Model, ModelError, StepOutcome, Unit, ValueReference, Variable,
};
use serde::{Deserialize, Serialize};

const U: u32 = 1;
const INTEGRAL: u32 = 2;
const GAIN: u32 = 3;
const OFFSET: u32 = 4;
const LIMIT: u32 = 5;
const STEPS: u32 = 6;
const ENABLED: u32 = 7;
const LIMIT_REACHED: u32 = 8;
const LABEL: u32 = 9;
const LABEL_LENGTH: u32 = 10;
const RESOURCE_DIRECTORY: u32 = 11;

/// The self-test model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AllTypes {
    u: f64,
    integral: f64,
    gain: f64,
    offset: i32,
    limit: i32,
    steps: i32,
    enabled: bool,
    label: String,
    resource_directory: String,
}

impl Model for AllTypes {
    const MODEL_IDENTIFIER: &'static str = "AllTypes";
    const DESCRIPTION: &'static str = "fmi-export self-test: one variable of every supported type";
    const VARIABLES: &'static [Variable] = &[
        Variable::float64(U, "u", "input rate")
            .input()
            .start_f64(0.0)
            .unit("1/s"),
        Variable::float64(INTEGRAL, "integral", "integral of gain*u + offset")
            .output()
            .start_f64(0.0),
        Variable::float64(GAIN, "gain", "tunable gain")
            .tunable()
            .start_f64(1.0)
            .min(-10.0)
            .max(10.0),
        Variable::int32(OFFSET, "offset", "integer input added to the rate")
            .input()
            .start_i32(0),
        Variable::int32(
            LIMIT,
            "limit",
            "steps after which the model asks to terminate",
        )
        .parameter()
        .start_i32(1_000_000)
        .min(1.0)
        .max(1e9),
        Variable::int32(STEPS, "steps", "completed steps")
            .output()
            .start_i32(0),
        Variable::boolean(ENABLED, "enabled", "integrate only when true")
            .parameter()
            .start_bool(true),
        Variable::boolean(LIMIT_REACHED, "limit_reached", "steps >= limit")
            .output()
            .start_bool(false),
        Variable::string(LABEL, "label", "a label with <xml> & \"quotes\"")
            .parameter()
            .start_str("self-test"),
        Variable::int32(LABEL_LENGTH, "label_length", "length of label in bytes")
            .calculated_parameter(),
        Variable::string(
            RESOURCE_DIRECTORY,
            "resource_directory",
            "resources/ as parsed by the glue",
        )
        .calculated_parameter(),
    ];
    const UNITS: &'static [Unit] = &[Unit::si("1/s", 0, 0, -1)];
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.01,
    };
    type State = AllTypes;

    fn instantiate(resources: Option<&Path>) -> Result<Self, ModelError> {
        Ok(AllTypes {
            u: 0.0,
            integral: 0.0,
            gain: 1.0,
            offset: 0,
            limit: 1_000_000,
            steps: 0,
            enabled: true,
            label: "self-test".to_owned(),
            resource_directory: resources.map_or(String::new(), |p| p.display().to_string()),
        })
    }

    fn get_f64(&self, vr: ValueReference) -> Result<f64, ModelError> {
        match vr {
            U => Ok(self.u),
            INTEGRAL => Ok(self.integral),
            GAIN => Ok(self.gain),
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn set_f64(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        match vr {
            U => self.u = value,
            GAIN => self.gain = value,
            _ => return Err(ModelError::UnknownValueReference(vr)),
        }
        Ok(())
    }

    fn get_i32(&self, vr: ValueReference) -> Result<i32, ModelError> {
        match vr {
            OFFSET => Ok(self.offset),
            LIMIT => Ok(self.limit),
            STEPS => Ok(self.steps),
            LABEL_LENGTH => i32::try_from(self.label.len())
                .map_err(|_| ModelError::Failed("label too long".to_owned())),
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn set_i32(&mut self, vr: ValueReference, value: i32) -> Result<(), ModelError> {
        match vr {
            OFFSET => self.offset = value,
            LIMIT => self.limit = value,
            _ => return Err(ModelError::UnknownValueReference(vr)),
        }
        Ok(())
    }

    fn get_bool(&self, vr: ValueReference) -> Result<bool, ModelError> {
        match vr {
            ENABLED => Ok(self.enabled),
            LIMIT_REACHED => Ok(self.steps >= self.limit),
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn set_bool(&mut self, vr: ValueReference, value: bool) -> Result<(), ModelError> {
        match vr {
            ENABLED => self.enabled = value,
            _ => return Err(ModelError::UnknownValueReference(vr)),
        }
        Ok(())
    }

    fn get_string(&self, vr: ValueReference) -> Result<String, ModelError> {
        match vr {
            LABEL => Ok(self.label.clone()),
            RESOURCE_DIRECTORY => Ok(self.resource_directory.clone()),
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn set_string(&mut self, vr: ValueReference, value: &str) -> Result<(), ModelError> {
        match vr {
            // Lets the tests check that a panic in a model never crosses the C ABI.
            LABEL if value == "panic" => {
                panic!("deliberate panic of the self-test (label = \"panic\")")
            }
            LABEL if value.is_empty() => Err(ModelError::InvalidValue {
                name: "label".to_owned(),
                reason: "must not be empty".to_owned(),
            }),
            LABEL => {
                self.label = value.to_owned();
                Ok(())
            }
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64) -> Result<StepOutcome, ModelError> {
        if self.enabled {
            self.integral += (self.gain * self.u + f64::from(self.offset)) * step;
        }
        self.steps += 1;
        if self.steps >= self.limit {
            return Ok(StepOutcome::Terminate {
                reason: format!("{} steps done", self.steps),
            });
        }
        Ok(StepOutcome::Completed)
    }

    fn save_state(&self) -> AllTypes {
        self.clone()
    }

    fn restore_state(&mut self, state: &AllTypes) -> Result<(), ModelError> {
        *self = state.clone();
        Ok(())
    }
}

fmi_export::export_fmu!(AllTypes);
