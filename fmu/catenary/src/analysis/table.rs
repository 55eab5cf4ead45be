//! The pre-sag / elasticity table of a span beside a reference (the caller's, e.g. seed Table 1
//! of the EN 50318 line in the host).

use super::{AnalysisError, PointResult, ReferencePoint, StaticAnalysis};
use std::fmt::Write;

/// One row: computed values, reference, errors.
#[derive(Debug, Clone, PartialEq)]
pub struct TableRow {
    /// The point.
    pub point: PointResult,
    /// Reference at the same point, if any.
    pub reference: Option<ReferencePoint>,
}

impl TableRow {
    /// Elasticity error against the reference (fraction), if any.
    pub fn elasticity_error(&self) -> Option<f64> {
        self.reference
            .as_ref()
            .map(|r| self.point.elasticity / r.elasticity - 1.0)
    }

    /// Pre-sag error against the reference (m), if any.
    pub fn pre_sag_error(&self) -> Option<f64> {
        self.reference
            .as_ref()
            .map(|r| self.point.pre_sag - r.pre_sag)
    }
}

/// Support and droppers of one span, with a reference where the names match.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticTable {
    /// Span index.
    pub span: usize,
    /// Rows in order along the span.
    pub rows: Vec<TableRow>,
}

impl StaticAnalysis {
    /// The table of span `span` against `reference` (matched by point name, or `&[]`).
    ///
    /// # Errors
    /// As [`StaticAnalysis::span_points`].
    pub fn table(
        &self,
        span: usize,
        reference: &[ReferencePoint],
    ) -> Result<StaticTable, AnalysisError> {
        let points = self.span_points(span)?;
        // The reference applies only if the span has exactly its points.
        let applies = points.len() == reference.len()
            && points.iter().zip(reference).all(|(p, r)| p.name == r.name);
        let rows = points
            .into_iter()
            .enumerate()
            .map(|(i, point)| TableRow {
                point,
                reference: applies.then(|| reference[i].clone()),
            })
            .collect();
        Ok(StaticTable { span, rows })
    }
}

impl StaticTable {
    /// Largest |elasticity error| (fraction), if there is a reference.
    pub fn worst_elasticity_error(&self) -> Option<f64> {
        self.rows
            .iter()
            .filter_map(TableRow::elasticity_error)
            .map(f64::abs)
            .reduce(f64::max)
    }

    /// The table as aligned text (mm, mm/N, %).
    pub fn render(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:<8} {:>8} | {:>9} {:>9} {:>7} | {:>11} {:>11} {:>7}",
            "point", "x [m]", "pre-sag", "reference", "error", "elasticity", "reference", "error"
        );
        let _ = writeln!(
            s,
            "{:<8} {:>8} | {:>9} {:>9} {:>7} | {:>11} {:>11} {:>7}",
            "", "", "[mm]", "[mm]", "[mm]", "[mm/N]", "[mm/N]", "[%]"
        );
        for r in &self.rows {
            let p = &r.point;
            let (rs, re, es, ee) = match &r.reference {
                Some(rf) => (
                    format!("{:.1}", rf.pre_sag * 1e3),
                    format!("{:.3}", rf.elasticity * 1e3),
                    format!("{:+.2}", r.pre_sag_error().unwrap_or(0.0) * 1e3),
                    format!("{:+.2}", r.elasticity_error().unwrap_or(0.0) * 100.0),
                ),
                None => ("-".into(), "-".into(), "-".into(), "-".into()),
            };
            let _ = writeln!(
                s,
                "{:<8} {:>8.2} | {:>9.2} {:>9} {:>7} | {:>11.4} {:>11} {:>7}",
                p.name,
                p.x,
                p.pre_sag * 1e3,
                rs,
                es,
                p.elasticity * 1e3,
                re,
                ee
            );
        }
        s
    }
}
