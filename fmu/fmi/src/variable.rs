//! The variable table: one [`Variable`] per FMI scalar variable, written as a `const` slice.
//!
//! The table is the single source of truth for the model interface. The glue derives from it the
//! set permissions (which variable may be set in which state), the `nValues` bookkeeping, the type
//! checks, the min/max checks on `set`, both `modelDescription.xml` files and the token.
//!
//! Entry point: the typed constructors [`Variable::float64`], [`Variable::int32`],
//! [`Variable::boolean`], [`Variable::string`], then one causality builder
//! ([`Variable::parameter`], [`Variable::input`], [`Variable::output`],
//! [`Variable::calculated_parameter`]), then the optional attributes.

/// An FMI value reference (`fmi2ValueReference` / `fmi3ValueReference`).
pub type ValueReference = u32;

/// Value reference the glue reserves for the independent variable `time` (models must not use it).
pub const TIME_VALUE_REFERENCE: ValueReference = 0;

/// FMI `causality` of a model variable (`independent` is the glue's own `time`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before (fixed) or during (tunable) the simulation; needs a start value.
    Parameter,
    /// Computed by the model from parameters during initialisation; no start value.
    CalculatedParameter,
    /// Set by the master at every communication point; needs a start value.
    Input,
    /// Read by the master at every communication point.
    Output,
}

impl Causality {
    /// The XML spelling.
    pub const fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI `variability` of a model variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Settable only before `ExitInitializationMode`.
    Fixed,
    /// Settable between steps as well (the model must accept the change in `set_*`).
    Tunable,
    /// Changes only at communication points (every non-Float64 input/output).
    Discrete,
    /// Changes continuously in time (Float64 inputs and outputs only).
    Continuous,
}

impl Variability {
    /// The XML spelling.
    pub const fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI `initial` attribute, derived from causality and start value by [`Variable::initial`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is used as given.
    Exact,
    /// The model computes the value during initialisation (no start value).
    Calculated,
}

impl Initial {
    /// The XML spelling.
    pub const fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// The type of a variable as the C API sees it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VariableType {
    /// FMI 2 `Real`, FMI 3 `Float64`.
    Float64,
    /// FMI 2 `Integer`, FMI 3 `Int32`.
    Int32,
    /// FMI 2 `Boolean` (C `int`), FMI 3 `Boolean` (C `bool`).
    Boolean,
    /// FMI 2 and FMI 3 `String` (UTF-8, no interior NUL).
    String,
}

/// A start value in the table. Its type must match the variable's [`VariableType`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// Start of a Float64 variable.
    Float64(f64),
    /// Start of an Int32 variable.
    Int32(i32),
    /// Start of a Boolean variable.
    Boolean(bool),
    /// Start of a String variable.
    String(&'static str),
}

/// One FMI scalar variable.
///
/// Build it with the `const fn` builders so that tables read like the model description:
/// ```
/// use fmi_export::Variable;
/// const MASS: Variable = Variable::float64(3, "m1", "lower frame mass")
///     .parameter()
///     .start_f64(6.0)
///     .unit("kg")
///     .min(1e-3);
/// assert_eq!(MASS.value_reference, 3);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// Variable name (`variableNamingConvention="structured"`: `a.b`, `a[1].b` allowed).
    pub name: &'static str,
    /// Value reference; unique in the table and never [`TIME_VALUE_REFERENCE`].
    pub value_reference: ValueReference,
    /// One-line description shown by tools.
    pub description: &'static str,
    /// C type.
    pub ty: VariableType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value (required for parameters and inputs; optional for outputs).
    pub start: Option<Start>,
    /// Unit name (must be declared in [`crate::Model::UNITS`]); Float64 only.
    pub unit: Option<&'static str>,
    /// Display unit name (declared under its unit); Float64 only.
    pub display_unit: Option<&'static str>,
    /// Inclusive lower bound, enforced by the glue on `set` (Float64 and Int32).
    pub min: Option<f64>,
    /// Inclusive upper bound, enforced by the glue on `set` (Float64 and Int32).
    pub max: Option<f64>,
    /// Outputs only: value references of the inputs this output depends on *directly* at a
    /// communication point. Empty (the default) means no direct feedthrough, which is what
    /// lets masters couple two FMUs without an algebraic loop.
    pub dependencies: &'static [ValueReference],
}

impl Variable {
    const fn new(
        ty: VariableType,
        value_reference: ValueReference,
        name: &'static str,
        description: &'static str,
    ) -> Self {
        Variable {
            name,
            value_reference,
            description,
            ty,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            start: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            dependencies: &[],
        }
    }

    /// A Float64 variable (defaults to a fixed parameter until a causality builder is called).
    pub const fn float64(
        value_reference: ValueReference,
        name: &'static str,
        description: &'static str,
    ) -> Self {
        Self::new(VariableType::Float64, value_reference, name, description)
    }

    /// An Int32 (FMI 2 Integer) variable.
    pub const fn int32(
        value_reference: ValueReference,
        name: &'static str,
        description: &'static str,
    ) -> Self {
        Self::new(VariableType::Int32, value_reference, name, description)
    }

    /// A Boolean variable.
    pub const fn boolean(
        value_reference: ValueReference,
        name: &'static str,
        description: &'static str,
    ) -> Self {
        Self::new(VariableType::Boolean, value_reference, name, description)
    }

    /// A String variable.
    pub const fn string(
        value_reference: ValueReference,
        name: &'static str,
        description: &'static str,
    ) -> Self {
        Self::new(VariableType::String, value_reference, name, description)
    }

    /// Fixed parameter: settable until `ExitInitializationMode`. Chain [`Self::tunable`] to allow
    /// changes between steps.
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self
    }

    /// Tunable parameter: also settable in step mode.
    pub const fn tunable(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self
    }

    /// Calculated parameter: computed by the model in initialisation, read-only.
    pub const fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self
    }

    /// Input: continuous for Float64, discrete otherwise.
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.variability = self.default_time_variability();
        self
    }

    /// Output: continuous for Float64, discrete otherwise. With a start value it is
    /// `initial="exact"`, without one `initial="calculated"`.
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.variability = self.default_time_variability();
        self
    }

    const fn default_time_variability(&self) -> Variability {
        match self.ty {
            VariableType::Float64 => Variability::Continuous,
            _ => Variability::Discrete,
        }
    }

    /// Float64 start value.
    pub const fn start_f64(mut self, value: f64) -> Self {
        self.start = Some(Start::Float64(value));
        self
    }

    /// Int32 start value.
    pub const fn start_i32(mut self, value: i32) -> Self {
        self.start = Some(Start::Int32(value));
        self
    }

    /// Boolean start value.
    pub const fn start_bool(mut self, value: bool) -> Self {
        self.start = Some(Start::Boolean(value));
        self
    }

    /// String start value.
    pub const fn start_str(mut self, value: &'static str) -> Self {
        self.start = Some(Start::String(value));
        self
    }

    /// Unit (declared in [`crate::Model::UNITS`]).
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// Display unit (declared as a [`crate::DisplayUnit`] of this variable's unit).
    pub const fn display_unit(mut self, display_unit: &'static str) -> Self {
        self.display_unit = Some(display_unit);
        self
    }

    /// Inclusive lower bound.
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    /// Inclusive upper bound.
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    /// Direct-feedthrough inputs of an output (see [`Variable::dependencies`]).
    pub const fn depends_on(mut self, inputs: &'static [ValueReference]) -> Self {
        self.dependencies = inputs;
        self
    }

    /// The `initial` attribute written to the XML (None: attribute omitted, as for inputs).
    pub const fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::CalculatedParameter => Some(Initial::Calculated),
            Causality::Input => None,
            Causality::Output => match self.start {
                Some(_) => Some(Initial::Exact),
                None => Some(Initial::Calculated),
            },
        }
    }

    /// May this variable be set while the instance is in initialisation (or instantiated)?
    pub const fn settable_before_step_mode(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
            && !matches!(self.variability, Variability::Constant)
    }

    /// May this variable be set in step mode (between `doStep` calls)?
    pub const fn settable_in_step_mode(&self) -> bool {
        match self.causality {
            Causality::Input => true,
            Causality::Parameter => matches!(self.variability, Variability::Tunable),
            _ => false,
        }
    }
}

/// A unit with its SI base-unit exponents (`<Unit><BaseUnit kg= m= s= factor=/></Unit>`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Unit name as used in [`Variable::unit`], e.g. `"N"`.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
    /// Display units offered for this unit.
    pub display_units: &'static [DisplayUnit],
}

impl Unit {
    /// Newton, N (force).
    pub const NEWTON: Unit = Unit::si("N", 1, 1, -2);
    /// Metre, m (length).
    pub const METRE: Unit = Unit::si("m", 0, 1, 0);
    /// Metre per second, m/s (velocity), offered in km/h for display.
    pub const METRE_PER_SECOND: Unit =
        Unit::si("m/s", 0, 1, -1).with_display_units(&[DisplayUnit {
            name: "km/h",
            factor: 3.6,
            offset: 0.0,
        }]);

    /// A coherent SI unit `kg^kg · m^m · s^s` (factor 1).
    pub const fn si(name: &'static str, kg: i32, m: i32, s: i32) -> Self {
        Unit {
            name,
            kg,
            m,
            s,
            rad: 0,
            display_units: &[],
        }
    }

    /// Add display units.
    pub const fn with_display_units(mut self, display_units: &'static [DisplayUnit]) -> Self {
        self.display_units = display_units;
        self
    }
}

/// A display unit: `value_display = factor · value + offset` (FMI 2 §2.2.2, FMI 3 §2.4.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    /// Display unit name, e.g. `"km/h"`.
    pub name: &'static str,
    /// Factor from the unit to the display unit (3.6 for m/s → km/h).
    pub factor: f64,
    /// Offset.
    pub offset: f64,
}

/// `<DefaultExperiment>` of the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// Start time in s.
    pub start_time: f64,
    /// Stop time in s.
    pub stop_time: f64,
    /// Suggested communication step in s.
    pub step_size: f64,
}
