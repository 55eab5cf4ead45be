//! Property-based fuzzing of the line parser and validator: generated line files and
//! mutations of the shipped ones must give an error or a valid line, never a panic or a
//! hang (each case runs on its own thread under a time bound). A valid line above its size
//! limits must be refused by the mesher at once; one of modest size is meshed: the mesh must
//! build (or fail with an error) and have exactly the unknowns the size estimate counted.
//!
//! Cases: `PROPTEST_CASES` (default 1500 per property, two properties); the seed is fixed for
//! reproducible CI runs unless `PROPTEST_RNG_SEED` is set; `FUZZ_SHOW_ERRORS=1` prints every
//! error message (to see which checks the generator reaches).

use catenary::line::{BUILTIN_LINES, Line, check_size, estimate_size, parse_line};
use catenary::mesh::{MeshError, mesh_line};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::cmp::Ordering;
use std::sync::atomic::{self, AtomicUsize};
use std::sync::{Arc, mpsc};
use std::time::Duration;

/// Longest one case may take (parse, validate, estimate and, if small, mesh).
const CASE_BOUND: Duration = Duration::from_secs(10);
/// Valid lines up to this many estimated unknowns are meshed too.
const MESH_UP_TO_UNKNOWNS: u64 = 5_000;

fn seeds() -> Vec<String> {
    let doc = include_str!("../../../docs/line-format.md");
    let start = doc.find("```toml").unwrap() + "```toml".len();
    let end = start + doc[start..].find("```").unwrap();
    let mut seeds: Vec<String> = BUILTIN_LINES.iter().map(|(_, t)| t.to_string()).collect();
    seeds.push(include_str!("../../../examples/lines/two-sections.toml").to_string());
    seeds.push(doc[start..end].to_string());
    seeds
}

fn config() -> Config {
    let mut config = Config {
        failure_persistence: None,
        ..Config::default()
    };
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = 1500;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(0x6c69_6e65);
    }
    config
}

/// What a case must satisfy when the text is accepted.
fn check_valid(line: &Line) -> Result<(), String> {
    if line.spans.is_empty() || line.supports.len() != line.spans.len() + 1 {
        return Err(format!(
            "{} spans, {} supports",
            line.spans.len(),
            line.supports.len()
        ));
    }
    if line
        .supports
        .windows(2)
        .any(|w| w[1].x.partial_cmp(&w[0].x) != Some(Ordering::Greater))
    {
        return Err("supports not increasing along x".into());
    }
    if line
        .sections
        .iter()
        .any(|s| s.last_support >= line.supports.len())
    {
        return Err("a section beyond the last support".into());
    }
    let size = estimate_size(line);
    if check_size(line).is_err() {
        // Refused before meshing, at once, whatever the estimate.
        return match mesh_line(line) {
            Err(MeshError::TooLarge(_)) => Ok(()),
            Err(e) => Err(format!("too large, but the mesher said: {e}")),
            Ok(_) => Err("too large, but meshed".into()),
        };
    }
    if size.unknowns > line.limits.max_unknowns as u64 {
        return Err(format!(
            "size check passed with {} unknowns above the limit {}",
            size.unknowns, line.limits.max_unknowns
        ));
    }
    if size.unknowns <= MESH_UP_TO_UNKNOWNS
        && let Ok(mesh) = mesh_line(line)
        && mesh.dof_count as u64 != size.unknowns
    {
        return Err(format!(
            "mesh has {} unknowns, the estimate counted {}",
            mesh.dof_count, size.unknowns
        ));
    }
    Ok(())
}

/// Parses (and checks) `text` on a worker thread: Err for a panic, a hang or a broken
/// invariant of an accepted line.
fn run_case(text: String, accepted: &Arc<AtomicUsize>) -> Result<(), String> {
    let (send, receive) = mpsc::channel();
    let shown = text.chars().take(2000).collect::<String>();
    let accepted = Arc::clone(accepted);
    std::thread::spawn(move || {
        let outcome = match parse_line(&text, "fuzz.toml") {
            Ok(line) => {
                accepted.fetch_add(1, atomic::Ordering::Relaxed);
                check_valid(&line)
            }
            Err(e) => {
                let message = e.to_string();
                if std::env::var_os("FUZZ_SHOW_ERRORS").is_some() {
                    eprintln!("{message}");
                }
                if message.starts_with("fuzz.toml") {
                    Ok(())
                } else {
                    Err(format!("error does not name the file: {message}"))
                }
            }
        };
        let _ = send.send(outcome);
    });
    match receive.recv_timeout(CASE_BOUND) {
        Ok(Ok(())) => Ok(()),
        Ok(Err(problem)) => Err(format!("{problem}\n--- input ---\n{shown}")),
        Err(mpsc::RecvTimeoutError::Disconnected) => {
            Err(format!("the parser panicked\n--- input ---\n{shown}"))
        }
        Err(mpsc::RecvTimeoutError::Timeout) => Err(format!(
            "no answer within {CASE_BOUND:?}\n--- input ---\n{shown}"
        )),
    }
}

/// A TOML float literal (TOML spells the special values `nan`, `inf`, `-inf`).
fn toml_f64(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{v:?}")
    }
}

/// Numbers a hostile user would try, and ordinary ones.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => 0.01..100.0f64,
        1 => prop::sample::select(vec![
            0.0, -0.0, -1.0, 1e-300, 1e-9, 1e-6, 1e9, 1e300, f64::MAX, f64::MIN_POSITIVE,
            f64::NAN, f64::INFINITY, f64::NEG_INFINITY,
        ]),
        1 => any::<f64>(),
    ]
}

fn count() -> impl Strategy<Value = String> {
    prop_oneof![
        12 => (1u64..12).prop_map(|c| c.to_string()),
        1 => prop::sample::select(vec![
            "0", "-1", "1000", "10001", "9223372036854775807", "18446744073709551615",
            "99999999999999999999", "1.5", "\"3\"",
        ])
        .prop_map(str::to_string),
    ]
}

fn support_index() -> impl Strategy<Value = String> {
    prop_oneof![
        12 => (0u64..14).prop_map(|c| c.to_string()),
        1 => prop::sample::select(vec!["-1", "18446744073709551615", "1e3"]).prop_map(str::to_string),
    ]
}

#[derive(Debug, Clone)]
struct SpanType {
    length: f64,
    droppers: Vec<(f64, f64)>,
}

fn span_type() -> impl Strategy<Value = SpanType> {
    (
        prop_oneof![4 => 10.0..80.0f64, 1 => number()],
        prop::collection::vec((0.0..1.0f64, -0.2..0.2f64), 0..10),
        prop::bool::weighted(0.9),
    )
        .prop_map(|(length, mut droppers, sorted)| {
            if sorted {
                droppers.sort_by(|a, b| a.0.total_cmp(&b.0));
                droppers.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-3);
            }
            SpanType {
                length,
                droppers: droppers
                    .into_iter()
                    .map(|(t, sag)| (t * length, sag))
                    .collect(),
            }
        })
}

/// A generated line file: mostly plausible, with hostile values mixed in.
fn generated_line() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(span_type(), 1..3),
        prop::collection::vec((prop_oneof![9 => 0usize..1, 1 => 0usize..3], count()), 1..4),
        (
            prop_oneof![3 => 0.3..3.0f64, 1 => number()],
            prop_oneof![3 => 0.3..3.0f64, 1 => number()],
            prop_oneof![3 => 5e3..3e4f64, 1 => number()],
            prop_oneof![9 => Just(9.81), 1 => number()],
        ),
        prop::collection::vec(
            (
                support_index(),
                support_index(),
                any::<bool>(),
                any::<bool>(),
                any::<bool>(),
            ),
            1..3,
        ),
        (
            any::<bool>(),
            prop::bool::weighted(0.9),
            prop_oneof![3 => 0.5..2.0f64, 1 => number()],
            prop::bool::weighted(0.75),
        ),
        prop::option::of((
            prop::option::of((1u64..3_000_000).prop_map(|v| v.to_string())),
            prop::option::of(number()),
        )),
    )
        .prop_map(
            |(types, spans, (cw_len, mw_len, tension, gravity), sections, extra, limits)| {
                let (form_finding, steady_arms, encumbrance, plausible) = extra;
                let mut t = format!(
                    "name = \"fuzz\"\ngravity = {}\ncontact_wire_height = 5.3\nform_finding = {form_finding}\n",
                    toml_f64(gravity)
                );
                t += &format!(
                    "[wires.contact]\nmass_per_length = 1.35\naxial_stiffness = 2.0e7\nbending_stiffness = 195.0\ntension = {}\nelement_length = {}\n",
                    toml_f64(tension),
                    toml_f64(cw_len)
                );
                t += &format!(
                    "[wires.messenger]\nmass_per_length = 1.08\naxial_stiffness = 1.3e7\nbending_stiffness = 131.7\ntension = 16000.0\nelement_length = {}\n",
                    toml_f64(mw_len)
                );
                t += "[droppers.d]\naxial_stiffness = 2.0e5\nmass_per_length = 0.117\nclamp_mass_contact = 0.165\nclamp_mass_messenger = 0.195\n";
                for (i, st) in types.iter().enumerate() {
                    t += &format!("[span_types.t{i}]\nlength = {}\n", toml_f64(st.length));
                    if !st.droppers.is_empty() {
                        let xs: Vec<String> = st.droppers.iter().map(|d| toml_f64(d.0)).collect();
                        let sags: Vec<String> = st.droppers.iter().map(|d| toml_f64(d.1)).collect();
                        t += &format!(
                            "dropper = \"d\"\ndropper_x = [{}]\npre_sag = [{}]\n",
                            xs.join(", "),
                            sags.join(", ")
                        );
                    }
                }
                for (ty, count) in &spans {
                    t += &format!("[[spans]]\ntype = \"t{ty}\"\ncount = {count}\n");
                }
                t += &format!(
                    "[supports]\nencumbrance = {}\nstagger = [0.2, -0.2]\n",
                    toml_f64(encumbrance)
                );
                if steady_arms {
                    t += "steady_arm = { length = 1.5, mass = 1.0, axial_stiffness = 2.0e7 }\n";
                }
                // Mostly one plausible section over the whole line, else random indices.
                let total: Option<u64> = spans
                    .iter()
                    .map(|(_, c)| c.parse::<u64>().ok())
                    .sum();
                let any_droppers = spans
                    .iter()
                    .any(|(ty, _)| types.get(*ty).is_some_and(|st| !st.droppers.is_empty()));
                let mut sections = sections;
                if let (Some(total), true) = (total, plausible) {
                    sections.truncate(1);
                    sections[0].0 = "0".into();
                    sections[0].1 = total.to_string();
                    sections[0].2 |= any_droppers;
                    sections[0].3 = true;
                }
                for (i, (first, last, messenger, fixed_start, fixed_end)) in
                    sections.iter().enumerate()
                {
                    let anchor = |fixed: bool| if fixed { "fixed" } else { "balance_weight" };
                    t += &format!(
                        "[[sections]]\nname = \"s{i}\"\nfirst_support = {first}\nlast_support = {last}\ncontact_wire = \"contact\"\n{}start_anchor = \"{}\"\nend_anchor = \"{}\"\n",
                        if *messenger { "messenger_wire = \"messenger\"\n" } else { "" },
                        anchor(*fixed_start),
                        anchor(*fixed_end)
                    );
                }
                if let Some((unknowns, memory)) = limits {
                    t += "[limits]\n";
                    if let Some(u) = unknowns {
                        t += &format!("max_unknowns = {u}\n");
                    }
                    if let Some(m) = memory {
                        t += &format!("max_memory_gib = {}\n", toml_f64(m));
                    }
                }
                t
            },
        )
}

/// Pieces of text worth inserting into a line file.
const TOKENS: &[&str] = &[
    "=",
    "[",
    "]",
    "{",
    "}",
    ",",
    "\"",
    "'",
    "\n",
    "#",
    ".",
    "-",
    "0",
    "nan",
    "inf",
    "-1",
    "1e308",
    "1e-300",
    "\u{0}",
    "é",
    "\u{202e}",
    "[[spans]]\ntype = \"benchmark\"\ncount = 100000\n",
    "count = 9223372036854775807\n",
    "[limits]\nmax_unknowns = 1\n",
    "[limits]\nmax_unknowns = 18446744073709551615\nmax_memory_gib = 1e300\n",
    "start_anchor = \"balance_weight\"\n",
    "element_length = 1e-9\n",
    "[[sections]]\n",
    "[sections.offsets]\n",
    "[[supports.overrides]]\nindex = 3\n",
    "a.b.c.d.e.f.g = 1\n",
    "x = [[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]\n",
];

#[derive(Debug, Clone)]
enum Mutation {
    Delete { at: f64, len: usize },
    Duplicate { at: f64, len: usize },
    Insert { at: f64, token: usize },
    ReplaceNumber { nth: usize, with: f64 },
    SwapLines { a: usize, b: usize },
    Truncate { at: f64 },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0.0..1.0f64, 1usize..80).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (0.0..1.0f64, 1usize..400).prop_map(|(at, len)| Mutation::Duplicate { at, len }),
        (0.0..1.0f64, 0..TOKENS.len()).prop_map(|(at, token)| Mutation::Insert { at, token }),
        (0usize..200, number()).prop_map(|(nth, with)| Mutation::ReplaceNumber { nth, with }),
        (0usize..200, 0usize..200).prop_map(|(a, b)| Mutation::SwapLines { a, b }),
        (0.0..1.0f64).prop_map(|at| Mutation::Truncate { at }),
    ]
}

/// Byte position `at` (a fraction) rounded down to a char boundary.
fn boundary(text: &str, at: f64) -> usize {
    let mut i = ((text.len() as f64) * at) as usize;
    while i > 0 && !text.is_char_boundary(i) {
        i -= 1;
    }
    i.min(text.len())
}

fn apply(text: &mut String, m: &Mutation) {
    match *m {
        Mutation::Delete { at, len } => {
            let start = boundary(text, at);
            let mut end = (start + len).min(text.len());
            while !text.is_char_boundary(end) {
                end -= 1;
            }
            text.replace_range(start..end, "");
        }
        Mutation::Duplicate { at, len } => {
            let start = boundary(text, at);
            let mut end = (start + len).min(text.len());
            while !text.is_char_boundary(end) {
                end -= 1;
            }
            let piece = text[start..end].to_string();
            text.insert_str(end, &piece);
        }
        Mutation::Insert { at, token } => {
            let i = boundary(text, at);
            text.insert_str(i, TOKENS[token]);
        }
        Mutation::ReplaceNumber { nth, with } => {
            let spans = number_spans(text);
            if !spans.is_empty() {
                let (s, e) = spans[nth % spans.len()];
                text.replace_range(s..e, &toml_f64(with));
            }
        }
        Mutation::SwapLines { a, b } => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let n = lines.len();
                lines.swap(a % n, b % n);
                *text = lines.join("\n");
            }
        }
        Mutation::Truncate { at } => {
            let i = boundary(text, at);
            text.truncate(i);
        }
    }
}

/// Byte ranges of the numeric literals of `text`.
fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            && (i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_'));
        if starts {
            let s = i;
            while i < bytes.len()
                && (bytes[i].is_ascii_digit()
                    || matches!(bytes[i], b'.' | b'e' | b'E' | b'-' | b'+'))
            {
                i += 1;
            }
            out.push((s, i));
        } else {
            i += 1;
        }
    }
    out
}

#[test]
fn generated_line_files_give_an_error_or_a_valid_line() {
    let config = config();
    let cases = config.cases as usize;
    let accepted = Arc::new(AtomicUsize::new(0));
    let mut runner = TestRunner::new(config);
    runner
        .run(&generated_line(), |text| {
            run_case(text, &accepted).map_err(TestCaseError::fail)
        })
        .unwrap();
    // The generator must reach the mesher, not only the first checks.
    let accepted = accepted.load(atomic::Ordering::Relaxed);
    eprintln!("{accepted} of {cases} generated lines accepted");
    assert!(
        accepted * 20 >= cases,
        "only {accepted} of {cases} accepted"
    );
}

#[test]
fn mutated_line_files_give_an_error_or_a_valid_line() {
    let seeds = seeds();
    let accepted = Arc::new(AtomicUsize::new(0));
    let mut runner = TestRunner::new(config());
    runner
        .run(
            &(0..seeds.len(), prop::collection::vec(mutation(), 1..5)),
            |(seed, mutations)| {
                let mut text = seeds[seed].clone();
                for m in &mutations {
                    apply(&mut text, m);
                }
                run_case(text, &accepted).map_err(TestCaseError::fail)
            },
        )
        .unwrap();
    eprintln!(
        "{} of the mutated line files accepted",
        accepted.load(atomic::Ordering::Relaxed)
    );
}

/// The mutation machinery itself: every seed parses, and a known mutation breaks it.
#[test]
fn seeds_parse_and_mutations_change_them() {
    for (i, seed) in seeds().iter().enumerate() {
        parse_line(seed, "seed.toml").unwrap_or_else(|e| panic!("seed {i}: {e}"));
        assert!(number_spans(seed).len() > 5, "seed {i} has few numbers");
    }
    let mut text = BUILTIN_LINES[1].1.to_string();
    let spans = number_spans(&text);
    apply(
        &mut text,
        &Mutation::ReplaceNumber {
            nth: spans
                .iter()
                .position(|&(s, e)| &BUILTIN_LINES[1].1[s..e] == "20000.0")
                .unwrap(),
            with: f64::NAN,
        },
    );
    let e = parse_line(&text, "m.toml").unwrap_err().to_string();
    assert!(
        e.contains("wires.contact.tension") && e.contains("NaN"),
        "{e}"
    );
}
