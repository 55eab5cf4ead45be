//! Scenario files (TOML): which FMUs, how they are named and parameterised, how fast, how long,
//! with which master, and what to analyse and write.
//!
//! The entry points are [`Scenario::from_file`] and [`Scenario::builtin_default`] (the EN 50318
//! reference case at 320 km/h with our FMUs). `examples/scenarios/en50318-320.toml` is the
//! annotated example; relative paths in a file are relative to the file's directory, those of
//! the built-in default to the current directory.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use contactline_engine::coupling::names::{CatenaryNames, PantographNames};
use contactline_engine::input_file;
pub use contactline_engine::master::settings::{Hold, Iteration, MasterKind};
use serde::{Deserialize, Serialize};

use crate::stats::band::FilterKind;

pub mod overrides;
pub mod track;

/// Why a scenario cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file cannot be read.
    #[error("scenario {path}: cannot read: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The TOML is invalid or has unknown/missing keys.
    #[error("scenario {path}: {source}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The TOML error (with line and column).
        source: toml::de::Error,
    },
    /// A value is out of range or inconsistent.
    #[error("scenario {origin}: {problem}")]
    Invalid {
        /// The file or "built-in default".
        origin: String,
        /// What is wrong.
        problem: String,
    },
}

/// Time, speed and master.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Train speed, km/h (> 0).
    pub speed_kmh: f64,
    /// Start time, s.
    #[serde(default)]
    pub start_time_s: f64,
    /// Stop time, s; (stop − start) must be a whole number of steps.
    pub stop_time_s: f64,
    /// Communication step, s.
    #[serde(default = "default_step")]
    pub step_s: f64,
    /// Master algorithm.
    #[serde(default)]
    pub master: MasterKind,
    /// Input hold of the Jacobi and Gauss-Seidel masters.
    #[serde(default)]
    pub hold: Hold,
    /// Iterative-master settings.
    #[serde(default)]
    pub iteration: Iteration,
}

/// The communication step defaults to the catenary's internal time step.
fn default_step() -> f64 {
    catenary::parameters::TIME_STEP.default
}

/// A parameter value (number, integer, boolean or string such as the catenary `line`).
pub use contactline_engine::fmi::Value as ParameterValue;

/// The catenary FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Catenary {
    /// Path of the FMU.
    pub fmu: PathBuf,
    /// Parameters set before initialisation (name → value).
    #[serde(default)]
    pub parameters: BTreeMap<String, ParameterValue>,
    /// Interface variable names.
    #[serde(default)]
    pub variables: CatenaryNames,
}

/// One pantograph FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pantograph {
    /// Name in reports.
    pub name: String,
    /// Path of the FMU.
    pub fmu: PathBuf,
    /// Distance behind the leading pantograph along the track, m (0 for the leading one,
    /// increasing down the list); default: its index times `[train] pantograph_spacing_m`.
    #[serde(default)]
    pub behind_m: Option<f64>,
    /// A parameter set file (TOML, `[parameters]` name = value): its values are set before
    /// those of `parameters`, which override them.
    #[serde(default)]
    pub parameter_file: Option<PathBuf>,
    /// Parameters set before initialisation.
    #[serde(default)]
    pub parameters: BTreeMap<String, ParameterValue>,
    /// Interface variable names.
    #[serde(default)]
    pub variables: PantographNames,
}

/// A pantograph parameter set file: what it is and the values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterFile {
    /// What the set is and where its values come from.
    pub description: String,
    /// The FMU parameters (name → value).
    pub parameters: BTreeMap<String, ParameterValue>,
}

/// Where the pantographs are on the train and where the train starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Train {
    /// Distance between consecutive pantographs that do not give `behind_m`, m.
    pub pantograph_spacing_m: f64,
    /// Track x of the leading pantograph at the start time, m; default: the rearmost
    /// pantograph starts at x = 0 (the start of our lines).
    pub leading_start_m: Option<f64>,
}

impl Default for Train {
    fn default() -> Self {
        Self {
            pantograph_spacing_m: DEFAULT_PANTOGRAPH_SPACING_M,
            leading_start_m: None,
        }
    }
}

/// What is analysed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Analysis {
    /// Start of the analysis section (pantograph position), m.
    pub start_m: f64,
    /// End of the analysis section, m.
    pub end_m: f64,
    /// Filter kind for every band.
    #[serde(default)]
    pub filter: FilterKind,
    /// Span length for marking supports when the catenary gives no support positions, m.
    #[serde(default)]
    pub span_length_m: Option<f64>,
    /// Position of the first support for those marks, m.
    #[serde(default)]
    pub first_support_m: f64,
}

/// Where results go.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// Output directory.
    pub dir: PathBuf,
}

/// A complete scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Title for reports.
    pub title: String,
    /// Time, speed, master.
    pub simulation: Simulation,
    /// The catenary FMU.
    pub catenary: Catenary,
    /// Pantograph FMUs, leading first.
    #[serde(rename = "pantograph")]
    pub pantographs: Vec<Pantograph>,
    /// Pantograph spacing and start position.
    #[serde(default)]
    pub train: Train,
    /// Analysis section and filter.
    pub analysis: Analysis,
    /// Output directory.
    pub output: Output,
    /// Reference tables to print beside the statistics, by name: the names are those of the
    /// reference comparisons above this module, which check them before a run starts.
    #[serde(default)]
    pub compare: Option<String>,
}

/// The built-in default (EN 50318 reference case at 320 km/h), paths relative to the current
/// directory.
pub const BUILTIN_DEFAULT: &str = include_str!("scenario/default.toml");

/// Largest scenario file read, bytes (1 MiB; ours are a few kB).
pub const MAX_SCENARIO_BYTES: u64 = 1 << 20;

/// Most communication steps a run may have: 2 000 000 (1000 s at the default 0.5 ms step,
/// hours of wall time, and a record of the order of 10^8 values; the EN 50318 case has 8000).
pub const MAX_STEPS: usize = 2_000_000;

/// Catenary parameter naming the line (a built-in name or a path to a line TOML file).
pub const LINE_PARAMETER: &str = "line";

/// Default distance between consecutive pantographs, m (EN 50318 double-pantograph case;
/// a recalled, unverified value: an assumption).
pub const DEFAULT_PANTOGRAPH_SPACING_M: f64 = 200.0;

impl Scenario {
    /// Reads a scenario file; relative paths become relative to its directory.
    ///
    /// # Errors
    /// [`ScenarioError`] for unreadable, malformed or inconsistent files.
    pub fn from_file(path: &Path) -> Result<Self, ScenarioError> {
        let read_error = |source| ScenarioError::Read {
            path: path.to_path_buf(),
            source,
        };
        // Regular files only, read with a cap: a FIFO or /dev/zero is refused, not waited on.
        let text = input_file::read_text(path, MAX_SCENARIO_BYTES).map_err(read_error)?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::from_toml(&text, path, base)
    }

    /// Parses scenario text as if read from `path`; relative paths become relative to `base`.
    ///
    /// # Errors
    /// [`ScenarioError`] for malformed or inconsistent text.
    pub fn from_toml(text: &str, path: &Path, base: &Path) -> Result<Self, ScenarioError> {
        let mut scenario: Scenario =
            toml::from_str(text).map_err(|source| ScenarioError::Parse {
                path: path.to_path_buf(),
                source,
            })?;
        scenario.rebase(base);
        scenario.load_parameter_files()?;
        scenario.validate(&path.display().to_string())?;
        Ok(scenario)
    }

    /// The scenario file at `path`, or the built-in default (see [`Scenario::builtin_default`])
    /// when no file is given: what every command taking an optional scenario runs.
    ///
    /// # Errors
    /// As [`Scenario::from_file`].
    pub fn from_file_or_builtin(path: Option<&Path>) -> Result<Self, ScenarioError> {
        match path {
            Some(path) => Self::from_file(path),
            None => Self::builtin_default(),
        }
    }

    /// The built-in EN 50318 reference scenario at 320 km/h.
    ///
    /// # Errors
    /// Never for the shipped text (a test checks it); kept fallible for symmetry.
    pub fn builtin_default() -> Result<Self, ScenarioError> {
        let scenario: Scenario =
            toml::from_str(BUILTIN_DEFAULT).map_err(|source| ScenarioError::Parse {
                path: PathBuf::from("(built-in default)"),
                source,
            })?;
        scenario.validate("(built-in default)")?;
        Ok(scenario)
    }

    fn rebase(&mut self, base: &Path) {
        let join = |p: &mut PathBuf| {
            if p.is_relative() {
                *p = base.join(&*p);
            }
        };
        join(&mut self.catenary.fmu);
        for pantograph in &mut self.pantographs {
            join(&mut pantograph.fmu);
            if let Some(file) = &mut pantograph.parameter_file {
                join(file);
            }
        }
        join(&mut self.output.dir);
        // A catenary `line` given as a relative path to a TOML file is relative to the
        // scenario file too (a built-in line name is left alone).
        if let Some(ParameterValue::Text(line)) = self.catenary.parameters.get_mut(LINE_PARAMETER)
            && line.ends_with(".toml")
            && Path::new(line.as_str()).is_relative()
        {
            *line = base.join(line.as_str()).display().to_string();
        }
    }

    /// Merges every pantograph's `parameter_file` under its explicit `parameters`.
    fn load_parameter_files(&mut self) -> Result<(), ScenarioError> {
        for pantograph in &mut self.pantographs {
            let Some(path) = pantograph.parameter_file.clone() else {
                continue;
            };
            let text =
                input_file::read_text(&path, input_file::MAX_TEXT_BYTES).map_err(|source| {
                    ScenarioError::Read {
                        path: path.clone(),
                        source,
                    }
                })?;
            let file: ParameterFile =
                toml::from_str(&text).map_err(|source| ScenarioError::Parse {
                    path: path.clone(),
                    source,
                })?;
            for (name, value) in file.parameters {
                pantograph.parameters.entry(name).or_insert(value);
            }
        }
        Ok(())
    }

    /// Number of communication steps, checked to be a whole number.
    pub fn step_count(&self) -> usize {
        let s = &self.simulation;
        ((s.stop_time_s - s.start_time_s) / s.step_s).round() as usize
    }

    /// Distance of pantograph `index` behind the leading one, m.
    pub fn behind_m(&self, index: usize) -> f64 {
        self.pantographs[index]
            .behind_m
            .unwrap_or(index as f64 * self.train.pantograph_spacing_m)
    }

    /// Track x of the leading pantograph at the start time, m.
    pub fn leading_start_m(&self) -> f64 {
        self.train.leading_start_m.unwrap_or_else(|| {
            (0..self.pantographs.len())
                .map(|i| self.behind_m(i))
                .fold(0.0, f64::max)
        })
    }

    /// Track x of every pantograph at the start time, m, leading first (what the catenary
    /// gets as `pantograph[i].offset`).
    pub fn start_positions_m(&self) -> Vec<f64> {
        let leading = self.leading_start_m();
        (0..self.pantographs.len())
            .map(|i| leading - self.behind_m(i))
            .collect()
    }

    /// Track x of every pantograph at the stop time, m, leading first.
    pub fn stop_positions_m(&self) -> Vec<f64> {
        let travel =
            self.speed_m_s() * (self.simulation.stop_time_s - self.simulation.start_time_s);
        self.start_positions_m()
            .into_iter()
            .map(|x| x + travel)
            .collect()
    }

    /// Train speed in m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.simulation.speed_kmh / 3.6
    }

    /// Checks ranges and consistency.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] naming the first problem.
    pub fn validate(&self, origin: &str) -> Result<(), ScenarioError> {
        use crate::number::Compact;
        let invalid = |problem: String| {
            Err(ScenarioError::Invalid {
                origin: origin.to_string(),
                problem,
            })
        };
        let s = &self.simulation;
        if !(s.speed_kmh.is_finite() && s.speed_kmh > 0.0) {
            return invalid(format!(
                "speed_kmh = {} must be positive",
                Compact(s.speed_kmh)
            ));
        }
        if !(s.step_s.is_finite() && s.step_s > 0.0) {
            return invalid(format!("step_s = {} must be positive", Compact(s.step_s)));
        }
        if !is_after(s.stop_time_s, s.start_time_s) {
            return invalid(format!(
                "stop_time_s = {} must be after start_time_s = {}",
                Compact(s.stop_time_s),
                Compact(s.start_time_s)
            ));
        }
        let steps = (s.stop_time_s - s.start_time_s) / s.step_s;
        if steps.is_nan() || steps > MAX_STEPS as f64 {
            return invalid(format!(
                "{} s to {} s at step_s = {} s is {steps:.3e} communication steps, more than \
                 the maximum of {MAX_STEPS} (the run would not end in reasonable time and its \
                 record would not fit in memory); use a larger step, a higher speed or a \
                 shorter run",
                Compact(s.start_time_s),
                Compact(s.stop_time_s),
                Compact(s.step_s)
            ));
        }
        if steps.round() < 1.0 {
            return invalid(format!(
                "stop_time_s - start_time_s = {} s is less than one step_s = {} s",
                s.stop_time_s - s.start_time_s,
                s.step_s
            ));
        }
        if (steps - steps.round()).abs() > 1e-6 * steps.max(1.0) {
            return invalid(format!(
                "(stop_time_s - start_time_s) / step_s = {steps} is not a whole number of steps"
            ));
        }
        if s.iteration.max_iterations == 0
            || s.iteration.relative_tolerance.is_nan()
            || s.iteration.relative_tolerance < 0.0
        {
            return invalid("iteration: max_iterations must be >= 1 and tolerances >= 0".into());
        }
        if self.pantographs.is_empty() {
            return invalid("at least one [[pantograph]] is needed".into());
        }
        if let Some(problem) = crate::escape::title_problem(&self.title) {
            return invalid(format!("title {:?} {problem}", self.title));
        }
        for (i, p) in self.pantographs.iter().enumerate() {
            if let Some(problem) = crate::escape::name_problem(&p.name) {
                return invalid(format!("pantograph name {:?} {problem}", p.name));
            }
            if self.pantographs[..i].iter().any(|q| q.name == p.name) {
                return invalid(format!("two pantographs are named '{}'", p.name));
            }
        }
        let t = &self.train;
        if !(t.pantograph_spacing_m.is_finite() && t.pantograph_spacing_m > 0.0) {
            return invalid(format!(
                "train pantograph_spacing_m = {} must be positive",
                Compact(t.pantograph_spacing_m)
            ));
        }
        if let Some(x) = t.leading_start_m
            && !x.is_finite()
        {
            return invalid(format!("train leading_start_m = {x} must be finite"));
        }
        if let Some(behind) = self.pantographs[0].behind_m
            && behind != 0.0
        {
            return invalid(format!(
                "pantograph '{}' leads, so its behind_m must be 0, not {behind}",
                self.pantographs[0].name
            ));
        }
        for i in 1..self.pantographs.len() {
            let (ahead, this) = (self.behind_m(i - 1), self.behind_m(i));
            if !is_after(this, ahead) {
                return invalid(format!(
                    "pantograph '{}' is {this} m behind the leading one, not behind pantograph \
                     '{}' ({ahead} m): list the pantographs leading first with increasing behind_m",
                    self.pantographs[i].name,
                    self.pantographs[i - 1].name
                ));
            }
        }
        let a = &self.analysis;
        if !is_after(a.end_m, a.start_m) {
            return invalid(format!(
                "analysis end_m = {} must be after start_m = {}",
                Compact(a.end_m),
                Compact(a.start_m)
            ));
        }
        if let Some(span) = a.span_length_m
            && !is_after(span, 0.0)
        {
            return invalid(format!(
                "analysis span_length_m = {} must be positive",
                Compact(span)
            ));
        }
        Ok(())
    }
}

/// `later > earlier`, false when either is NaN.
fn is_after(later: f64, earlier: f64) -> bool {
    later.partial_cmp(&earlier) == Some(std::cmp::Ordering::Greater)
}

#[cfg(test)]
mod tests;
