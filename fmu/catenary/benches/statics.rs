//! Speed of the EN 50318 statics: meshing, form-finding + static solve, elasticity table.
//! One core: faer runs sequentially (`faer::set_global_parallelism(Par::Seq)`).
//!
//! Run: `cargo bench -p catenary --bench statics` (optionally `-- LINE.toml`).

use catenary::analysis::StaticAnalysis;
use catenary::line::resolve_line;
use std::time::Instant;

#[path = "../tests/support/seed_table1.rs"]
mod seed_table1;
use seed_table1::en50318_reference;

fn main() {
    faer::set_global_parallelism(faer::Par::Seq);
    let name = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_else(|| "en50318".into());
    let line = resolve_line(&name).expect("line");
    let repeats = 5;
    let reference = en50318_reference();
    let mut best = f64::INFINITY;
    let mut table_best = f64::INFINITY;
    let mut dofs = 0;
    for _ in 0..repeats {
        let t = Instant::now();
        let analysis = StaticAnalysis::run(&line).expect("static analysis");
        best = best.min(t.elapsed().as_secs_f64());
        dofs = analysis.assembly.dof_count();
        let t = Instant::now();
        let table = analysis
            .table(analysis.central_span, &reference)
            .expect("table");
        table_best = table_best.min(t.elapsed().as_secs_f64());
        assert_eq!(table.rows.len(), 10);
    }
    println!(
        "{}: {} spans, {dofs} unknowns, {} form-finding unknowns",
        line.name,
        line.spans.len(),
        resolve_line(&name)
            .map(|l| catenary::mesh::mesh_line(&l).unwrap().height_targets.len())
            .unwrap()
    );
    println!(
        "mesh + form-finding + static solve: {:.3} s (best of {repeats}, one core)",
        best
    );
    println!(
        "elasticity at support + d1..d9 (one factorisation, 10 solves): {:.3} s",
        table_best
    );
}
