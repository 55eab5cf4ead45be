//! Study files (`examples/studies/*.toml`): a base scenario and the parameters to vary, and
//! their expansion into cases. Every case is a complete scenario (plus its own line file when
//! a line value varies), checked before any case runs.
//!
//! A parameter is a dotted key path into the base scenario file (`train.pantograph_spacing_m`,
//! `pantograph.1.parameters.static_force`, numbers index arrays of tables) or, with the prefix
//! `line.`, into the line file the scenario's catenary `line` parameter names
//! (`line.wires.messenger.tension`). The key must be set in that file, so a misspelt name is an
//! error rather than a silently ignored value.

use std::path::{Path, PathBuf};

use contactline_engine::input_file;
use serde::Deserialize;

use crate::number::{Compact, short};
use crate::reference::{StudyComparison, sweep378::Role};
use crate::scenario::{LINE_PARAMETER, Scenario};

/// Most cases a study may have unless its file raises the limit with `max_cases`: 1000
/// (examples/studies/chengdu-chongqing-378.toml has 54, and a case of the nonlinear catenary
/// takes minutes of CPU). Checked before the cases are expanded, so a typo like `to = 1e15` is
/// refused at once.
pub const DEFAULT_MAX_CASES: usize = 1000;

/// Highest `max_cases` a study file may set: 1 000 000 (each case is checked, and gets a
/// folder, before any runs).
pub const MAX_CASES_CEILING: usize = 1_000_000;

/// Largest magnitude of an axis value and of its displayed value: 1e15 (plot ranges and
/// tables stay finite; no physical parameter of a case comes near it in SI units).
pub const MAX_AXIS_MAGNITUDE: f64 = 1e15;

/// Why a study cannot run (all found before any case runs).
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The study file cannot be read or parsed.
    #[error("study {path}: {message}")]
    File {
        /// The study file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// An axis names no value of the base scenario or line, or has no values.
    #[error("study {path}: axis {axis} ({parameter}): {message}")]
    Axis {
        /// The study file.
        path: PathBuf,
        /// 1-based axis number.
        axis: usize,
        /// The parameter.
        parameter: String,
        /// What is wrong.
        message: String,
    },
    /// A case is impossible (its scenario, line or track fails the checks).
    #[error("study {path}: case {case} ({values}) is impossible: {message}")]
    Case {
        /// The study file.
        path: PathBuf,
        /// Case identifier.
        case: String,
        /// Its parameter values.
        values: String,
        /// The reason.
        message: String,
    },
}

/// One axis as written in the study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisSpec {
    /// Dotted key path (see the module doc).
    pub parameter: String,
    /// Name in tables and plots (default: the parameter).
    #[serde(default)]
    pub label: Option<String>,
    /// Unit of the values (SI as in the files).
    #[serde(default)]
    pub unit: Option<String>,
    /// The values, or `from`, `to`, `step`.
    #[serde(default)]
    pub values: Option<Vec<f64>>,
    /// First value of a range.
    #[serde(default)]
    pub from: Option<f64>,
    /// Last value of a range (included when on the step grid).
    #[serde(default)]
    pub to: Option<f64>,
    /// Step of a range (> 0).
    #[serde(default)]
    pub step: Option<f64>,
    /// Unit shown in plots and tables, e.g. "kN".
    #[serde(default)]
    pub display_unit: Option<String>,
    /// Factor from the value to the display unit, e.g. 0.001 for N → kN.
    #[serde(default)]
    pub display_factor: Option<f64>,
    /// What the axis is in the reference comparison the study asks for (`compare`; the roles
    /// of [`crate::reference::sweep378::Role`]); refused without `compare`.
    #[serde(default)]
    pub role: Option<Role>,
}

/// The study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    title: String,
    scenario: PathBuf,
    /// Values every case gets (dotted keys of the base scenario, e.g.
    /// `"catenary.parameters.model" = "linearised"`), applied before the axes.
    #[serde(default)]
    set: toml::Table,
    #[serde(rename = "axis")]
    axes: Vec<AxisSpec>,
    /// Most cases (default [`DEFAULT_MAX_CASES`], at most [`MAX_CASES_CEILING`]).
    #[serde(default)]
    max_cases: Option<usize>,
    /// The reference comparison beside the study ([`StudyComparison::named`]), none by default.
    #[serde(default)]
    compare: Option<String>,
}

/// A value every case of a study gets.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedValue {
    /// The dotted key as written.
    pub key: String,
    /// Its path segments.
    pub path: Vec<String>,
    /// The value.
    pub value: toml::Value,
}

/// Sets `value` at `path`, creating tables on the way; refuses to replace a table or to go
/// through a value that is not a table.
fn set_value(root: &mut toml::Value, path: &[String], value: toml::Value) -> Result<(), String> {
    let (last, parents) = path.split_last().ok_or("an empty key")?;
    let mut node = root;
    for key in parents {
        let toml::Value::Table(table) = node else {
            return Err(format!("`{key}` is inside a value that is not a table"));
        };
        node = table
            .entry(key.clone())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    }
    let toml::Value::Table(table) = node else {
        return Err(format!("`{last}` is inside a value that is not a table"));
    };
    if matches!(table.get(last), Some(toml::Value::Table(_))) {
        return Err(format!("`{last}` is a table, not a value"));
    }
    table.insert(last.clone(), value);
    Ok(())
}

/// An axis with its values expanded.
#[derive(Debug, Clone)]
pub struct Axis {
    /// The specification.
    pub spec: AxisSpec,
    /// Path segments (without the `line.` prefix).
    pub path: Vec<String>,
    /// Whether the key is in the line file.
    pub in_line: bool,
    /// The values.
    pub values: Vec<f64>,
    /// The value the base files have (for line plots at the base value of the other axes).
    pub base_value: f64,
}

impl Axis {
    /// Name in tables and plots.
    pub fn label(&self) -> &str {
        self.spec.label.as_deref().unwrap_or(&self.spec.parameter)
    }

    /// A value in the display unit.
    pub fn display(&self, value: f64) -> f64 {
        value * self.spec.display_factor.unwrap_or(1.0)
    }

    /// The display unit.
    pub fn display_unit(&self) -> &str {
        self.spec
            .display_unit
            .as_deref()
            .or(self.spec.unit.as_deref())
            .unwrap_or("")
    }

    /// CSV column name.
    pub fn column(&self) -> String {
        self.spec.parameter.clone()
    }
}

/// One case: its index, identifier and the value on every axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// 0-based index (the first axis varies slowest).
    pub index: usize,
    /// Folder name under `cases/`.
    pub id: String,
    /// One value per axis.
    pub values: Vec<f64>,
}

/// A parsed, expanded study.
#[derive(Debug, Clone)]
pub struct Study {
    /// The study file.
    pub path: PathBuf,
    /// Title.
    pub title: String,
    /// The base scenario file.
    pub scenario_path: PathBuf,
    /// Its text.
    pub scenario_text: String,
    /// The base line file, if the scenario names one.
    pub line_path: Option<PathBuf>,
    /// Its text.
    pub line_text: Option<String>,
    /// Values every case gets (`[set]`), applied before the axes.
    pub fixed: Vec<FixedValue>,
    /// Axes in order.
    pub axes: Vec<Axis>,
    /// Every case.
    pub cases: Vec<Case>,
    /// Pantograph names of the base scenario, leading first.
    pub pantographs: Vec<String>,
    /// The reference comparison the study asks for (`compare`), beside its own statistics.
    pub compare: Option<StudyComparison>,
}

fn expand(spec: &AxisSpec, max_values: usize) -> Result<Vec<f64>, String> {
    let too_many = |count: String| {
        format!(
            "{count} values, more than the limit of {max_values} cases (set `max_cases = N` in \
             the study file to raise it, up to {MAX_CASES_CEILING})"
        )
    };
    let values = match (&spec.values, spec.from, spec.to, spec.step) {
        (Some(values), None, None, None) => {
            if values.len() > max_values {
                return Err(too_many(values.len().to_string()));
            }
            values.clone()
        }
        (None, Some(from), Some(to), Some(step)) => {
            let (from_, to_, step_) = (Compact(from), Compact(to), Compact(step));
            if !(step.is_finite() && step > 0.0 && from.is_finite() && to.is_finite()) {
                return Err(format!(
                    "from = {from_}, to = {to_}, step = {step_}: step must be positive, bounds \
                     finite"
                ));
            }
            let count = ((to - from) / step + 1e-9).floor();
            if count < 0.0 {
                return Err(format!("from = {from_} is after to = {to_}: no values"));
            }
            // Counted before anything is allocated: `to = 1e15, step = 1` is 10^15 values.
            if count >= max_values as f64 {
                return Err(too_many(format!(
                    "from = {from_}, to = {to_}, step = {step_} gives {}",
                    Compact(count + 1.0)
                )));
            }
            (0..=count as usize)
                .map(|k| from + k as f64 * step)
                .collect()
        }
        _ => {
            return Err("give either `values` or all of `from`, `to`, `step`".into());
        }
    };
    if values.is_empty() {
        return Err("the axis has no values".into());
    }
    if let Some(v) = values
        .iter()
        .find(|v| !(v.is_finite() && v.abs() <= MAX_AXIS_MAGNITUDE))
    {
        return Err(format!(
            "value {} is not a finite number of magnitude at most {}",
            Compact(*v),
            Compact(MAX_AXIS_MAGNITUDE)
        ));
    }
    let mut sorted = values.clone();
    sorted.sort_by(f64::total_cmp);
    if let Some(pair) = sorted.windows(2).find(|p| p[0] == p[1]) {
        return Err(format!("value {} is given twice", Compact(pair[0])));
    }
    if let Some(factor) = spec.display_factor {
        if !(factor.is_finite()
            && factor != 0.0
            && (1.0 / MAX_AXIS_MAGNITUDE..=MAX_AXIS_MAGNITUDE).contains(&factor.abs()))
        {
            return Err(format!(
                "display_factor = {} must be a finite number of magnitude {} to {}",
                Compact(factor),
                Compact(1.0 / MAX_AXIS_MAGNITUDE),
                Compact(MAX_AXIS_MAGNITUDE)
            ));
        }
        if let Some(v) = values
            .iter()
            .find(|v| (*v * factor).abs() > MAX_AXIS_MAGNITUDE)
        {
            return Err(format!(
                "value {} shown with display_factor = {} is {}, above the largest shown \
                 magnitude {}",
                Compact(*v),
                Compact(factor),
                Compact(v * factor),
                Compact(MAX_AXIS_MAGNITUDE)
            ));
        }
    }
    Ok(values)
}

fn lookup<'a>(root: &'a toml::Value, path: &[String]) -> Option<&'a toml::Value> {
    path.iter().try_fold(root, |node, key| match node {
        toml::Value::Table(t) => t.get(key),
        toml::Value::Array(a) => key.parse::<usize>().ok().and_then(|i| a.get(i)),
        _ => None,
    })
}

fn lookup_mut<'a>(root: &'a mut toml::Value, path: &[String]) -> Option<&'a mut toml::Value> {
    path.iter().try_fold(root, |node, key| match node {
        toml::Value::Table(t) => t.get_mut(key),
        toml::Value::Array(a) => key.parse::<usize>().ok().and_then(|i| a.get_mut(i)),
        _ => None,
    })
}

/// Sets the number at `path`, keeping an integer an integer when the value is whole.
fn set_number(root: &mut toml::Value, path: &[String], value: f64) -> Result<(), String> {
    let slot = lookup_mut(root, path).ok_or_else(|| "no such key".to_string())?;
    *slot = match slot {
        toml::Value::Integer(_) if value.fract() == 0.0 => toml::Value::Integer(value as i64),
        toml::Value::Integer(_) | toml::Value::Float(_) => toml::Value::Float(value),
        other => {
            return Err(format!(
                "the key holds a {}, not a number",
                other.type_str()
            ));
        }
    };
    Ok(())
}

fn parse_toml(path: &Path, text: &str) -> Result<toml::Value, String> {
    toml::from_str::<toml::Table>(text)
        .map(toml::Value::Table)
        .map_err(|e| format!("{}: {e}", path.display()))
}

impl Study {
    /// Reads and expands a study file; checks every axis against the base files.
    ///
    /// # Errors
    /// [`StudyError`] naming the file, the axis and the problem.
    pub fn from_file(path: &Path) -> Result<Self, StudyError> {
        // Case scenarios live in other folders: every path they get is made absolute.
        let absolute = std::path::absolute(path);
        let path = absolute.as_deref().unwrap_or(path);
        let file_error = |message: String| StudyError::File {
            path: path.to_path_buf(),
            message,
        };
        let read = |p: &Path| input_file::read_text(p, input_file::MAX_TEXT_BYTES);
        let text = read(path).map_err(|e| file_error(format!("cannot read: {e}")))?;
        let file: StudyFile = toml::from_str(&text).map_err(|e| file_error(e.to_string()))?;
        if file.axes.is_empty() {
            return Err(file_error("at least one [[axis]] is needed".into()));
        }
        if let Some(problem) = crate::escape::title_problem(&file.title) {
            return Err(file_error(format!("title {:?} {problem}", file.title)));
        }
        let compare = file
            .compare
            .as_deref()
            .map(StudyComparison::named)
            .transpose()
            .map_err(file_error)?;
        let max_cases = file.max_cases.unwrap_or(DEFAULT_MAX_CASES);
        if !(1..=MAX_CASES_CEILING).contains(&max_cases) {
            return Err(file_error(format!(
                "max_cases = {max_cases} must be 1 to {MAX_CASES_CEILING}"
            )));
        }
        let dir = path.parent().unwrap_or(Path::new("."));
        let scenario_path = dir.join(&file.scenario);
        let scenario_text = read(&scenario_path).map_err(|e| {
            file_error(format!(
                "base scenario {}: cannot read: {e}",
                scenario_path.display()
            ))
        })?;
        let scenario_raw = parse_toml(&scenario_path, &scenario_text).map_err(file_error)?;
        let base = Scenario::from_file(&scenario_path).map_err(|e| file_error(e.to_string()))?;
        crate::reference::check(&base).map_err(|e| file_error(e.to_string()))?;
        let line_path = match base.catenary.parameters.get(LINE_PARAMETER) {
            Some(crate::scenario::ParameterValue::Text(line)) if line.ends_with(".toml") => {
                Some(PathBuf::from(line))
            }
            _ => None,
        };
        let line_text =
            match &line_path {
                Some(p) => Some(read(p).map_err(|e| {
                    file_error(format!("line file {}: cannot read: {e}", p.display()))
                })?),
                None => None,
            };
        let line_raw = match (&line_path, &line_text) {
            (Some(p), Some(t)) => Some(parse_toml(p, t).map_err(file_error)?),
            _ => None,
        };
        let mut fixed = Vec::new();
        for (key, value) in file.set {
            let path: Vec<String> = key.split('.').map(str::to_string).collect();
            if key.starts_with("line.") || key == "output.dir" || path.iter().any(String::is_empty)
            {
                return Err(file_error(format!(
                    "[set] `{key}`: only keys of the base scenario can be set (not line. keys, \
                     not output.dir; the sweep chooses each case's folder)"
                )));
            }
            if matches!(value, toml::Value::Table(_)) {
                return Err(file_error(format!(
                    "[set] `{key}`: give a value, not a table (dotted keys in quotes, e.g. \
                     \"catenary.parameters.model\" = \"linearised\")"
                )));
            }
            set_value(&mut scenario_raw.clone(), &path, value.clone())
                .map_err(|e| file_error(format!("[set] `{key}`: {e}")))?;
            fixed.push(FixedValue { key, path, value });
        }
        let mut axes = Vec::new();
        for (k, spec) in file.axes.into_iter().enumerate() {
            let axis_error = |message: String| StudyError::Axis {
                path: path.to_path_buf(),
                axis: k + 1,
                parameter: spec.parameter.clone(),
                message,
            };
            if compare.is_none()
                && let Some(role) = spec.role
            {
                return Err(axis_error(format!(
                    "role = {:?} ties the axis to a reference comparison's conclusions, but the \
                     study asks for none (set `compare = \"{}\"` in the study file, or remove \
                     the role)",
                    role.name(),
                    StudyComparison::Seed378.name()
                )));
            }
            let values = expand(&spec, max_cases).map_err(axis_error)?;
            let (in_line, rest) = match spec.parameter.strip_prefix("line.") {
                Some(rest) => (true, rest),
                None => (false, spec.parameter.as_str()),
            };
            let segments: Vec<String> = rest.split('.').map(str::to_string).collect();
            let root = if in_line {
                line_raw.as_ref().ok_or_else(|| {
                    axis_error(
                        "a line. parameter needs the base scenario's catenary `line` to be a \
                         line file (*.toml)"
                            .into(),
                    )
                })?
            } else {
                &scenario_raw
            };
            let where_ = if in_line {
                format!("line file {}", line_path.as_ref().unwrap().display())
            } else {
                format!("base scenario {}", scenario_path.display())
            };
            let base_value = match lookup(root, &segments) {
                Some(toml::Value::Float(v)) => *v,
                Some(toml::Value::Integer(v)) => *v as f64,
                Some(other) => {
                    return Err(axis_error(format!(
                        "unknown parameter: the {where_} holds a {} there, not a number",
                        other.type_str()
                    )));
                }
                None => {
                    return Err(axis_error(format!(
                        "unknown parameter: the {where_} does not set `{rest}` (an axis can only \
                         vary a value its base file sets)"
                    )));
                }
            };
            if axes
                .iter()
                .any(|a: &Axis| a.spec.parameter == spec.parameter)
            {
                return Err(axis_error("the parameter is varied by two axes".into()));
            }
            if fixed.iter().any(|f| f.key == spec.parameter) {
                return Err(axis_error(
                    "the parameter is also fixed in [set]; vary it or fix it".into(),
                ));
            }
            axes.push(Axis {
                spec,
                path: segments,
                in_line,
                values,
                base_value,
            });
        }
        let sizes: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
        let total = sizes
            .iter()
            .try_fold(1usize, |n, &k| n.checked_mul(k).filter(|&n| n <= max_cases))
            .ok_or_else(|| {
                let product: f64 = sizes.iter().map(|&k| k as f64).product();
                file_error(format!(
                    "{} cases ({}), more than the limit of {max_cases} (set `max_cases = N` in \
                     the study file to raise it, up to {MAX_CASES_CEILING})",
                    Compact(product),
                    sizes
                        .iter()
                        .map(usize::to_string)
                        .collect::<Vec<_>>()
                        .join(" × ")
                ))
            })?;
        let mut cases = Vec::with_capacity(total);
        for index in 0..total {
            let mut rest = index;
            let mut values = vec![0.0; axes.len()];
            for (k, axis) in axes.iter().enumerate().rev() {
                values[k] = axis.values[rest % axis.values.len()];
                rest /= axis.values.len();
            }
            cases.push(Case {
                index,
                id: format!("case-{index:03}"),
                values,
            });
        }
        Ok(Self {
            path: path.to_path_buf(),
            title: file.title,
            scenario_path,
            scenario_text,
            line_path,
            line_text,
            fixed,
            axes,
            cases,
            pantographs: base.pantographs.iter().map(|p| p.name.clone()).collect(),
            compare,
        })
    }

    /// "param = value, …" of a case.
    pub fn describe(&self, case: &Case) -> String {
        self.axes
            .iter()
            .zip(&case.values)
            .map(|(a, v)| format!("{} = {}", a.spec.parameter, short(*v)))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// "STUDY TITLE: case-NNN, label value unit, …": the title of a case's scenario, so its
    /// report names the case and not the base scenario it was made from.
    pub fn case_title(&self, case: &Case) -> String {
        let values = self
            .axes
            .iter()
            .zip(&case.values)
            .map(|(a, &v)| format!("{} {} {}", a.label(), short(a.display(v)), a.display_unit()))
            .map(|text| text.trim_end().to_string())
            .collect::<Vec<_>>()
            .join(", ");
        format!("{}: {}, {values}", self.title, case.id)
    }

    /// The case's input files (scenario, and line when the study varies it) as text, with
    /// every path absolute and the output directory `out`. Deterministic: the fingerprint
    /// of a sweep folder is computed from these.
    ///
    /// # Errors
    /// A message when a value cannot be set.
    pub fn case_inputs(
        &self,
        case: &Case,
        line_file: &Path,
        out: &Path,
    ) -> Result<(String, Option<String>), String> {
        let dir = self.scenario_path.parent().unwrap_or(Path::new("."));
        self.inputs_resolved_against(case, line_file, out, dir)
    }

    /// [`Study::case_inputs`] with the base scenario's relative paths resolved against `dir`
    /// (the fingerprint passes a placeholder, so a moved checkout keeps its fingerprint).
    fn inputs_resolved_against(
        &self,
        case: &Case,
        line_file: &Path,
        out: &Path,
        dir: &Path,
    ) -> Result<(String, Option<String>), String> {
        let mut scenario = parse_toml(&self.scenario_path, &self.scenario_text)?;
        let mut line = match (&self.line_path, &self.line_text) {
            (Some(p), Some(t)) => Some(parse_toml(p, t)?),
            _ => None,
        };
        let line_varies = self.axes.iter().any(|a| a.in_line);
        for f in &self.fixed {
            set_value(&mut scenario, &f.path, f.value.clone())
                .map_err(|e| format!("[set] {}: {e}", f.key))?;
        }
        for (axis, &value) in self.axes.iter().zip(&case.values) {
            let root = if axis.in_line {
                line.as_mut().expect("checked when the study was read")
            } else {
                &mut scenario
            };
            set_number(root, &axis.path, value)
                .map_err(|e| format!("{}: {e}", axis.spec.parameter))?;
        }
        let absolute = |p: &str| -> String {
            let path = Path::new(p);
            if path.is_relative() {
                dir.join(path).display().to_string()
            } else {
                p.to_string()
            }
        };
        let toml::Value::Table(table) = &mut scenario else {
            unreachable!("parsed as a table")
        };
        let set_path = |value: Option<&mut toml::Value>| {
            if let Some(toml::Value::String(p)) = value {
                *p = absolute(p);
            }
        };
        if let Some(toml::Value::Table(catenary)) = table.get_mut("catenary") {
            set_path(catenary.get_mut("fmu"));
            if let Some(toml::Value::Table(parameters)) = catenary.get_mut("parameters") {
                if line_varies {
                    parameters.insert(
                        LINE_PARAMETER.into(),
                        toml::Value::String(line_file.display().to_string()),
                    );
                } else if let Some(toml::Value::String(p)) = parameters.get_mut(LINE_PARAMETER)
                    && p.ends_with(".toml")
                {
                    *p = absolute(p);
                }
            }
        }
        if let Some(toml::Value::Array(pantographs)) = table.get_mut("pantograph") {
            for p in pantographs {
                if let toml::Value::Table(p) = p {
                    set_path(p.get_mut("fmu"));
                    set_path(p.get_mut("parameter_file"));
                }
            }
        }
        table.insert("title".into(), toml::Value::String(self.case_title(case)));
        let mut output = toml::Table::new();
        output.insert("dir".into(), toml::Value::String(out.display().to_string()));
        table.insert("output".into(), toml::Value::Table(output));
        let scenario_text = toml::to_string(&scenario).map_err(|e| e.to_string())?;
        let line_text = if line_varies {
            Some(toml::to_string(line.as_ref().expect("line varies")).map_err(|e| e.to_string())?)
        } else {
            None
        };
        Ok((scenario_text, line_text))
    }

    /// Writes the case's inputs into `dir` (`scenario.toml`, `line.toml` when the line
    /// varies), reads them back as a scenario with output directory `out`, and checks the
    /// scenario, the line and the track.
    ///
    /// # Errors
    /// [`StudyError::Case`] with the reason.
    pub fn prepare(&self, case: &Case, dir: &Path, out: &Path) -> Result<Scenario, StudyError> {
        let case_error = |message: String| StudyError::Case {
            path: self.path.clone(),
            case: case.id.clone(),
            values: self.describe(case),
            message,
        };
        std::fs::create_dir_all(dir)
            .map_err(|e| case_error(format!("cannot create {}: {e}", dir.display())))?;
        let line_file = dir.join("line.toml");
        let (scenario_text, line_text) = self
            .case_inputs(case, &line_file, out)
            .map_err(case_error)?;
        let scenario_file = dir.join("scenario.toml");
        std::fs::write(&scenario_file, scenario_text)
            .map_err(|e| case_error(format!("cannot write {}: {e}", scenario_file.display())))?;
        if let Some(text) = line_text {
            std::fs::write(&line_file, text)
                .map_err(|e| case_error(format!("cannot write {}: {e}", line_file.display())))?;
        }
        let scenario =
            Scenario::from_file(&scenario_file).map_err(|e| case_error(e.to_string()))?;
        crate::scenario::track::check_section(&scenario).map_err(|e| case_error(e.to_string()))?;
        if let Some(crate::scenario::ParameterValue::Text(line)) =
            scenario.catenary.parameters.get(LINE_PARAMETER)
        {
            let line = catenary::line::resolve_line(line).map_err(|e| case_error(e.to_string()))?;
            if let Some((first, last)) =
                crate::scenario::track::line_extent(line.supports.iter().map(|s| s.x))
            {
                crate::scenario::track::check_line(&scenario, first, last)
                    .map_err(|e| case_error(e.to_string()))?;
            }
        }
        Ok(scenario)
    }

    /// Prepares every case in a temporary folder: the first impossible case is the error.
    ///
    /// # Errors
    /// [`StudyError::Case`].
    pub fn check_all(&self) -> Result<(), StudyError> {
        let scratch = tempfile::tempdir().map_err(|e| StudyError::File {
            path: self.path.clone(),
            message: format!("cannot create a temporary folder: {e}"),
        })?;
        for case in &self.cases {
            let dir = scratch.path().join(&case.id);
            self.prepare(case, &dir, &dir)?;
        }
        Ok(())
    }

    /// Fingerprint of everything that defines the cases' results (their input files, with a
    /// placeholder for the output folder and for the base scenario's folder, which the case
    /// scenarios' relative paths are resolved against, so a moved output folder or a moved
    /// checkout is still recognised): a folder started by one study is never continued by
    /// another. The base line file is part of it whether an axis varies it or not; the FMU
    /// binaries are not (docs/study-378.md, section 5).
    pub fn fingerprint(&self) -> String {
        let mut hash = Fnv1a::default();
        for case in &self.cases {
            let case_dir = Path::new("OUT").join("cases").join(&case.id);
            let (scenario, line) = self
                .inputs_resolved_against(
                    case,
                    &case_dir.join("line.toml"),
                    &case_dir,
                    Path::new("SCENARIO_DIR"),
                )
                .unwrap_or_default();
            hash.update(case.id.as_bytes());
            hash.update(scenario.as_bytes());
            hash.update(line.unwrap_or_default().as_bytes());
        }
        // The base line file's text: the case scenarios only name it when no axis varies it.
        hash.update(self.line_text.as_deref().unwrap_or_default().as_bytes());
        for p in self.parameter_files() {
            hash.update(input_file::read_bytes(&p, input_file::MAX_TEXT_BYTES).unwrap_or_default());
        }
        format!("fnv1a64:{:016x}", hash.0)
    }

    fn parameter_files(&self) -> Vec<PathBuf> {
        Scenario::from_file(&self.scenario_path)
            .map(|s| {
                s.pantographs
                    .into_iter()
                    .filter_map(|p| p.parameter_file)
                    .collect()
            })
            .unwrap_or_default()
    }
}

/// 64-bit FNV-1a: a stable content hash (std's `DefaultHasher` may change between Rust
/// releases; this is an identity check of the inputs, not a security measure).
struct Fnv1a(u64);

impl Default for Fnv1a {
    fn default() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv1a {
    fn update(&mut self, bytes: impl AsRef<[u8]>) {
        for &b in bytes.as_ref() {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
        // Separates consecutive inputs ("ab" + "c" differs from "a" + "bc").
        self.0 = (self.0 ^ 0xff).wrapping_mul(0x0100_0000_01b3);
    }
}
