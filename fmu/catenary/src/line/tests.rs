use super::*;

#[test]
fn shipped_lines_parse() {
    let line = builtin_line("en50318").unwrap();
    assert_eq!(line.spans.len(), 10);
    assert_eq!(line.supports.len(), 11);
    assert!((line.supports[10].x - 550.0).abs() < 1e-9);
    assert_eq!(line.spans[3].droppers.len(), 9);
    let wire = builtin_line("single-wire").unwrap();
    assert_eq!(wire.spans.len(), 1);
    assert!(wire.sections[0].messenger_wire.is_none());
}

fn en50318_text() -> String {
    BUILTIN_LINES[0].1.to_string()
}

fn expect_error(text: &str, needles: &[&str]) {
    let err = parse_line(text, "test.toml").unwrap_err().to_string();
    assert!(err.starts_with("test.toml"), "{err}");
    for n in needles {
        assert!(err.contains(n), "`{err}` lacks `{n}`");
    }
}

#[test]
fn negative_tension_is_named() {
    let text = en50318_text().replace("tension = 22000.0", "tension = -22000.0");
    expect_error(&text, &["wires.contact.tension", "must be positive"]);
}

#[test]
fn dropper_outside_span_is_named() {
    let text = en50318_text().replace("44.75, 50.5]", "44.75, 56.0]");
    expect_error(
        &text,
        &["span_types.benchmark.dropper_x[8]", "outside its span"],
    );
}

#[test]
fn unreachable_pre_sag_is_named() {
    let text = en50318_text().replace("0.052, 0.055, 0.052", "0.052, -0.9, 0.052");
    expect_error(&text, &["dropper 5", "unreachable"]);
}

#[test]
fn unknown_key_is_rejected() {
    let text = en50318_text().replace("gravity = 9.81", "gravity = 9.81\ncolour = 3");
    expect_error(&text, &["colour"]);
}

#[test]
fn sections_that_do_not_overlap_are_rejected() {
    let text = en50318_text().replace("last_support = 10\n", "last_support = 5\n")
        + r#"
[[sections]]
name = "section 2"
first_support = 5
last_support = 10
contact_wire = "contact"
messenger_wire = "messenger"
start_anchor = "fixed"
end_anchor = "balance_weight"
"#;
    expect_error(&text, &["do not overlap"]);
}

#[test]
fn overlap_with_coinciding_wires_is_rejected_and_with_lift_accepted() {
    let base = en50318_text().replace("last_support = 10\n", "last_support = 6\n")
        + r#"
[[sections]]
name = "section 2"
first_support = 4
last_support = 10
contact_wire = "contact"
messenger_wire = "messenger"
start_anchor = "fixed"
end_anchor = "balance_weight"
"#;
    expect_error(&base, &["coincide at support 4"]);
    let lifted = base
        + r#"
[[sections.offsets]]
support = 4
lift = 0.3
stagger = 0.4
[[sections.offsets]]
support = 5
stagger = -0.1
[[sections.offsets]]
support = 6
stagger = 0.0
"#;
    let line = parse_line(&lifted, "test.toml").unwrap();
    assert_eq!(line.sections.len(), 2);
    assert_eq!(line.sections[1].at_support(4).unwrap().lift, 0.3);
}

/// The annotated example of docs/line-format.md parses (kept in sync by this test).
#[test]
fn documented_example_parses() {
    let doc = include_str!("../../../../docs/line-format.md");
    let start = doc.find("```toml").unwrap() + "```toml".len();
    let end = start + doc[start..].find("```").unwrap();
    let line = parse_line(&doc[start..end], "docs/line-format.md").unwrap();
    assert_eq!(line.spans.len(), 2);
    assert!(line.sections[0].stitch_wire.is_some());
    let mesh = crate::mesh::mesh_line(&line).unwrap();
    assert_eq!(mesh.droppers.len(), 18 + 2);
}

#[test]
fn missing_file_and_unknown_name_are_named() {
    let err = resolve_line("no/such/line.toml").unwrap_err().to_string();
    assert!(err.starts_with("no/such/line.toml: cannot read"), "{err}");
    let err = resolve_line("en50319").unwrap_err().to_string();
    assert!(
        err.contains("unknown line `en50319`") && err.contains("en50318"),
        "{err}"
    );
}
