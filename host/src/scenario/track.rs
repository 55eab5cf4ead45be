//! Where the pantographs are along the track, checked before anything is simulated: every
//! pantograph covers the analysis section within the run, and no pantograph leaves the line.
//!
//! Convention (docs/host.md): the leading pantograph starts at track x = `[train]
//! leading_start_m` (default: the rearmost one starts at x = 0), pantograph i is `behind_m`
//! behind it (default i · `pantograph_spacing_m`), all move at the train speed. The catenary
//! gets the absolute start x of each pantograph as `pantograph[i].offset`.
//!
//! The entry points are [`check_section`] (scenario arithmetic only) and [`check_line`] (with
//! the line's extent from the catenary's support positions).

use crate::number::Compact;
use crate::scenario::Scenario;

/// A run that cannot give the requested statistics or leaves the line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackError {
    /// A pantograph starts inside or after the analysis section.
    #[error(
        "pantograph '{name}' starts at x = {start_m} m ({behind_m} m behind the leading one, \
         which starts at {leading_start_m} m), not before the analysis section {section_start_m} \
         m to {section_end_m} m; start the leading pantograph earlier ([train] \
         leading_start_m) or move the section",
        start_m = Compact(*.start_m),
        behind_m = Compact(*.behind_m),
        leading_start_m = Compact(*.leading_start_m),
        section_start_m = Compact(*.section_start_m),
        section_end_m = Compact(*.section_end_m)
    )]
    StartsInSection {
        /// Pantograph name.
        name: String,
        /// Its start x, m.
        start_m: f64,
        /// Its distance behind the leading pantograph, m.
        behind_m: f64,
        /// Start x of the leading pantograph, m.
        leading_start_m: f64,
        /// Section start, m.
        section_start_m: f64,
        /// Section end, m.
        section_end_m: f64,
    },
    /// A pantograph does not reach the end of the section by the stop time.
    #[error(
        "pantograph '{name}' starts at x = {start_m} m and reaches only {reached_m:.2} m at the \
         stop time {stop_time_s} s, before the end of the analysis section {section_end_m} m; \
         it needs stop_time_s >= {needed_stop_time_s:.4} s",
        start_m = Compact(*.start_m),
        reached_m = Compact(*.reached_m),
        stop_time_s = Compact(*.stop_time_s),
        section_end_m = Compact(*.section_end_m),
        needed_stop_time_s = Compact(*.needed_stop_time_s)
    )]
    SectionNotReached {
        /// Pantograph name.
        name: String,
        /// Its start x, m.
        start_m: f64,
        /// Where it is at the stop time, m.
        reached_m: f64,
        /// Stop time, s.
        stop_time_s: f64,
        /// Section end, m.
        section_end_m: f64,
        /// Stop time that would cover the section, s.
        needed_stop_time_s: f64,
    },
    /// A pantograph would start before the line.
    #[error(
        "pantograph '{name}' would start at x = {start_m} m, before the line starts at \
         {line_start_m} m: {count} pantographs with the rearmost {rear_behind_m} m behind the \
         leading one need the leading one to start at >= {needed_leading_start_m} m",
        start_m = Compact(*.start_m),
        line_start_m = Compact(*.line_start_m),
        rear_behind_m = Compact(*.rear_behind_m),
        needed_leading_start_m = Compact(*.needed_leading_start_m)
    )]
    StartsBeforeLine {
        /// Pantograph name.
        name: String,
        /// Its start x, m.
        start_m: f64,
        /// First support of the line, m.
        line_start_m: f64,
        /// Number of pantographs.
        count: usize,
        /// Distance of the rearmost pantograph behind the leading one, m.
        rear_behind_m: f64,
        /// Smallest leading start that keeps every pantograph on the line, m.
        needed_leading_start_m: f64,
    },
    /// The leading pantograph would run off the end of the line.
    #[error(
        "the line is too short: it ends at {line_end_m} m, but the leading pantograph '{name}' \
         (start {leading_start_m} m) would be at {leading_end_m:.2} m at the stop time \
         {stop_time_s} s, when the rearmost of the {count} pantographs ({rear_behind_m} m behind \
         it) has covered the analysis section {section_start_m} m to {section_end_m} m \
         ({rear_end_m:.2} m); use a line of at least {leading_end_m:.2} m, fewer pantographs, a \
         smaller spacing or an earlier section",
        line_end_m = Compact(*.line_end_m),
        leading_start_m = Compact(*.leading_start_m),
        leading_end_m = Compact(*.leading_end_m),
        stop_time_s = Compact(*.stop_time_s),
        rear_behind_m = Compact(*.rear_behind_m),
        section_start_m = Compact(*.section_start_m),
        section_end_m = Compact(*.section_end_m),
        rear_end_m = Compact(*.rear_end_m)
    )]
    LineTooShort {
        /// Name of the leading pantograph.
        name: String,
        /// Last support of the line, m.
        line_end_m: f64,
        /// Start x of the leading pantograph, m.
        leading_start_m: f64,
        /// Its x at the stop time, m.
        leading_end_m: f64,
        /// Stop time, s.
        stop_time_s: f64,
        /// Number of pantographs.
        count: usize,
        /// Distance of the rearmost pantograph behind the leading one, m.
        rear_behind_m: f64,
        /// x of the rearmost pantograph at the stop time, m.
        rear_end_m: f64,
        /// Section start, m.
        section_start_m: f64,
        /// Section end, m.
        section_end_m: f64,
    },
}

/// Checks that every pantograph starts before the analysis section and has passed its end
/// at the stop time.
///
/// # Errors
/// The first [`TrackError::StartsInSection`] or [`TrackError::SectionNotReached`].
pub fn check_section(scenario: &Scenario) -> Result<(), TrackError> {
    let (section_start_m, section_end_m) = (scenario.analysis.start_m, scenario.analysis.end_m);
    let starts = scenario.start_positions_m();
    let ends = scenario.stop_positions_m();
    let sim = &scenario.simulation;
    for (i, p) in scenario.pantographs.iter().enumerate() {
        if starts[i] > section_start_m {
            return Err(TrackError::StartsInSection {
                name: p.name.clone(),
                start_m: starts[i],
                behind_m: scenario.behind_m(i),
                leading_start_m: scenario.leading_start_m(),
                section_start_m,
                section_end_m,
            });
        }
        if ends[i] < section_end_m {
            return Err(TrackError::SectionNotReached {
                name: p.name.clone(),
                start_m: starts[i],
                reached_m: ends[i],
                stop_time_s: sim.stop_time_s,
                section_end_m,
                needed_stop_time_s: sim.start_time_s
                    + (section_end_m - starts[i]) / scenario.speed_m_s(),
            });
        }
    }
    Ok(())
}

/// Checks that every pantograph stays between the first and the last support of the line
/// (`line_start_m`, `line_end_m`) during the whole run.
///
/// # Errors
/// [`TrackError::StartsBeforeLine`] or [`TrackError::LineTooShort`].
pub fn check_line(
    scenario: &Scenario,
    line_start_m: f64,
    line_end_m: f64,
) -> Result<(), TrackError> {
    let starts = scenario.start_positions_m();
    let ends = scenario.stop_positions_m();
    let count = starts.len();
    let rear = count - 1;
    let rear_behind_m = scenario.behind_m(rear);
    if let Some(i) = (0..count).find(|&i| starts[i] < line_start_m) {
        return Err(TrackError::StartsBeforeLine {
            name: scenario.pantographs[i].name.clone(),
            start_m: starts[i],
            line_start_m,
            count,
            rear_behind_m,
            needed_leading_start_m: line_start_m + rear_behind_m,
        });
    }
    if ends[0] > line_end_m {
        return Err(TrackError::LineTooShort {
            name: scenario.pantographs[0].name.clone(),
            line_end_m,
            leading_start_m: starts[0],
            leading_end_m: ends[0],
            stop_time_s: scenario.simulation.stop_time_s,
            count,
            rear_behind_m,
            rear_end_m: ends[rear],
            section_start_m: scenario.analysis.start_m,
            section_end_m: scenario.analysis.end_m,
        });
    }
    Ok(())
}

/// First and last of the support positions, if there are two or more.
pub fn line_extent(support_positions: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    let (mut first, mut last, mut count) = (f64::INFINITY, f64::NEG_INFINITY, 0);
    for x in support_positions {
        first = first.min(x);
        last = last.max(x);
        count += 1;
    }
    (count >= 2).then_some((first, last))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::overrides::Overrides;

    fn two_pantographs(spacing: f64) -> Scenario {
        let mut s = Scenario::builtin_default().unwrap();
        s.apply(&Overrides {
            pantographs: vec!["a.fmu".into(), "b.fmu".into()],
            pantograph_spacing_m: Some(spacing),
            ..Overrides::default()
        })
        .unwrap();
        s
    }

    #[test]
    fn default_positions_put_the_rearmost_pantograph_at_the_line_start() {
        let s = two_pantographs(200.0);
        assert_eq!(s.start_positions_m(), vec![200.0, 0.0]);
        // the trailing one reaches the single pantograph's 355.6 m: 4 s at 320 km/h
        assert!((s.simulation.stop_time_s - 4.0).abs() < 1e-9);
        check_section(&s).unwrap();
        let err = check_line(&s, 0.0, 550.0).unwrap_err().to_string();
        assert!(
            err.contains("line is too short: it ends at 550 m")
                && err.contains("would be at 555.56 m")
                && err.contains("200 m behind"),
            "{err}"
        );
        check_line(&two_pantographs(150.0), 0.0, 550.0).unwrap();
    }

    #[test]
    fn section_and_line_problems_name_the_numbers() {
        let mut s = two_pantographs(200.0);
        s.train.leading_start_m = Some(100.0);
        let err = check_line(&s, 0.0, 1100.0).unwrap_err().to_string();
        assert!(
            err.contains("'pantograph2' would start at x = -100 m")
                && err.contains("start at >= 200 m"),
            "{err}"
        );
        s.train.leading_start_m = Some(250.0);
        let err = check_section(&s).unwrap_err().to_string();
        assert!(
            err.contains("'leading' starts at x = 250 m") && err.contains("220 m to 330 m"),
            "{err}"
        );
        let mut s = two_pantographs(200.0);
        s.simulation.stop_time_s = 3.0;
        let err = check_section(&s).unwrap_err().to_string();
        assert!(
            err.contains("'pantograph2' starts at x = 0 m and reaches only 266.67 m")
                && err.contains("stop_time_s >= 3.7125 s"),
            "{err}"
        );
    }
}
