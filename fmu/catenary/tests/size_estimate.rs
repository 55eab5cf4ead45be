//! `line::estimate_size` against the mesh it predicts: unknowns and form-finding unknowns
//! exactly, on every example line and on variants that exercise each meshing rule (stitch
//! wires, rigid messenger supports, no form-finding, element lengths that do not divide the
//! spans, overlaps); and cheap on absurd lines (no allocation in the size of the mesh).

use catenary::line::{Line, builtin_line, estimate_size, load_line, parse_line};
use catenary::mesh::mesh_line;
use std::path::Path;

fn repo(path: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
        .display()
        .to_string()
}

fn text(path: &str) -> String {
    std::fs::read_to_string(repo(path)).expect("repository file")
}

/// The annotated example of docs/line-format.md (two spans, a stitch wire).
fn stitch_example() -> String {
    let doc = text("docs/line-format.md");
    let start = doc.find("## Annotated example").expect("example section");
    let body = &doc[start..];
    let a = body.find("```toml").expect("toml block") + "```toml".len();
    let b = a + body[a..].find("```").expect("block end");
    body[a..b].to_string()
}

fn variants() -> Vec<(String, Line)> {
    let en = text("examples/lines/en50318.toml");
    let mut lines: Vec<(String, Line)> = Vec::new();
    let mut add = |name: &str, text: String| {
        let line = parse_line(&text, name).unwrap_or_else(|e| panic!("{name}: {e}"));
        lines.push((name.to_string(), line));
    };
    for spans in [1, 2, 7, 23] {
        add(
            &format!("en50318 with {spans} spans"),
            en.replace("count = 10", &format!("count = {spans}"))
                .replace("last_support = 10", &format!("last_support = {spans}")),
        );
    }
    add(
        "en50318 without form-finding",
        en.replace("form_finding = true", "form_finding = false"),
    );
    add(
        "en50318 with 0.3 m and 0.7 m elements",
        en.replace("element_length = 0.5 ", "element_length = 0.3 ")
            .replacen("element_length = 0.5", "element_length = 0.7", 1),
    );
    add(
        "en50318 with rigid messenger supports",
        en.lines()
            .filter(|l| !l.starts_with("messenger_support"))
            .collect::<Vec<_>>()
            .join("\n"),
    );
    add("stitch example (docs/line-format.md)", stitch_example());
    add(
        "stitch example with three spans and a coarse stitch wire",
        stitch_example()
            .replace("count = 2 ", "count = 3 ")
            .replace("last_support = 2", "last_support = 3")
            .replace("tension = 3500.0", "tension = 3500.0\nelement_length = 1.7"),
    );
    for file in [
        "short-3span.toml",
        "two-sections.toml",
        "pinned-wire-600m.toml",
    ] {
        let path = repo(&format!("examples/lines/{file}"));
        lines.push((file.into(), load_line(Path::new(&path)).expect(file)));
    }
    for name in ["en50318", "single-wire"] {
        lines.push((name.into(), builtin_line(name).unwrap()));
    }
    lines
}

#[test]
fn size_estimate_counts_the_mesh_unknowns_exactly() {
    let lines = variants();
    assert!(lines.len() >= 14);
    for (name, line) in lines {
        let estimate = estimate_size(&line);
        let mesh = mesh_line(&line).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(
            estimate.unknowns, mesh.dof_count as u64,
            "{name}: estimated unknowns"
        );
        assert_eq!(
            estimate.form_unknowns,
            mesh.height_targets.len() as u64,
            "{name}: form-finding unknowns"
        );
        assert!(estimate.bytes > estimate.unknowns, "{name}: bytes");
    }
}

#[test]
fn size_estimate_of_an_absurd_mesh_is_instant_and_saturates() {
    let en = text("examples/lines/en50318.toml");
    let fine = parse_line(
        &en.replace("count = 10", "count = 200")
            .replace("last_support = 10", "last_support = 200")
            .replace("element_length = 0.5 ", "element_length = 1e-6 "),
        "fine",
    )
    .expect("valid line");
    let t = std::time::Instant::now();
    let estimate = estimate_size(&fine);
    assert!(t.elapsed().as_secs_f64() < 0.5, "{:?}", t.elapsed());
    // 200 spans x 55 m / 1 µm x 6 coordinates: 6.6e10 unknowns, 2e14 bytes.
    assert!(
        (estimate.unknowns as f64 - 6.6e10).abs() < 0.01 * 6.6e10,
        "{estimate:?}"
    );
    assert!(estimate.bytes > 100_000_000_000_000, "{estimate:?}");
}
