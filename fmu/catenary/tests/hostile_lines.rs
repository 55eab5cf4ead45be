//! Hostile and oversized line files: every one is refused with a message naming the problem
//! (and the numbers), before any meshing, instead of hanging, aborting on an allocation or
//! panicking. Small probes live in `tests/fixtures/hostile/`; big ones are built here.

use catenary::analysis::StaticAnalysis;
use catenary::line::{BUILTIN_LINES, LineError, check_size, load_line, parse_line};
use catenary::mesh::{MeshError, mesh_line};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn en50318_text() -> String {
    BUILTIN_LINES[0].1.to_string()
}

fn single_wire_text() -> String {
    BUILTIN_LINES[1].1.to_string()
}

fn error_of(text: &str) -> String {
    parse_line(text, "hostile.toml").unwrap_err().to_string()
}

/// The error of meshing a line that parses: the size check comes first in the mesher.
fn mesh_error_of(text: &str) -> String {
    let line = parse_line(text, "hostile.toml").unwrap();
    let e = mesh_line(&line).unwrap_err();
    assert!(matches!(e, MeshError::TooLarge(_)), "{e}");
    e.to_string()
}

fn assert_contains(message: &str, needles: &[&str]) {
    for n in needles {
        assert!(message.contains(n), "`{message}` lacks `{n}`");
    }
}

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/hostile")
}

/// `count = i64::MAX` spans once panicked with "capacity overflow" in the validator.
#[test]
fn absurd_span_count_is_refused_naming_the_limit() {
    let text = en50318_text().replace("count = 10", "count = 9223372036854775807");
    let e = error_of(&text);
    assert_contains(
        &e,
        &[
            "spans[0].count",
            "9223372036854775807",
            "limit of 10000 spans",
        ],
    );
}

/// 1000 EN 50318 spans once aborted on a 125 GB allocation in the form-finding; they are now
/// refused by the size estimate before meshing, with the unknowns and the memory it needs.
#[test]
fn thousand_spans_are_refused_with_the_estimated_size() {
    let text = en50318_text()
        .replace("count = 10", "count = 1000")
        .replace("last_support = 10", "last_support = 1000");
    let started = Instant::now();
    let e = mesh_error_of(&text);
    assert_contains(
        &e,
        &["hostile.toml: too large", "unknowns", "GiB", "[limits]"],
    );
    assert!(
        started.elapsed() < Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
}

/// Micrometre elements on the 60 m oracle wire (360 million unknowns) once ran for 44 s and
/// took 4 GB before failing; they are refused by the unknowns limit.
#[test]
fn micrometre_elements_are_refused_by_the_unknowns_limit() {
    let text = single_wire_text().replace("element_length = 0.25", "element_length = 1e-6");
    let e = mesh_error_of(&text);
    assert_contains(&e, &["360000000 unknowns", "limits.max_unknowns"]);
}

/// The limits can be raised in the line file; the default line stays far inside them.
#[test]
fn size_limits_can_be_raised_in_the_line_file() {
    // 60 m at 2 mm: 30 000 elements, about 180 000 unknowns.
    let fine = single_wire_text().replace("element_length = 0.25", "element_length = 2e-3");
    let low = format!("{fine}\n[limits]\nmax_unknowns = 100000\n");
    assert_contains(
        &mesh_error_of(&low),
        &["unknowns", "limits.max_unknowns = 100000"],
    );
    let raised = format!("{fine}\n[limits]\nmax_unknowns = 200000\n");
    check_size(&parse_line(&raised, "raised.toml").unwrap()).unwrap();
    let little_memory = format!("{fine}\n[limits]\nmax_memory_gib = 0.01\n");
    assert_contains(&mesh_error_of(&little_memory), &["GiB", "limit 0.01 GiB"]);
    let e = error_of(&format!("{fine}\n[limits]\nmax_unknowns = 0\n"));
    assert_contains(&e, &["limits.max_unknowns", "at least 1"]);
    let e = error_of(&format!("{fine}\n[limits]\nmax_memory_gib = -1.0\n"));
    assert_contains(&e, &["limits.max_memory_gib", "must be positive"]);
}

#[test]
fn device_directory_and_fifo_are_not_read() {
    let e = load_line(Path::new("/dev/zero")).unwrap_err();
    assert!(matches!(e, LineError::NotARegularFile { .. }), "{e}");
    assert_contains(
        &e.to_string(),
        &["/dev/zero", "a device, not a regular file"],
    );
    let dir = tempfile::tempdir().unwrap();
    let e = load_line(dir.path()).unwrap_err().to_string();
    assert_contains(&e, &["a directory, not a regular file"]);
    let fifo = dir.path().join("line.toml");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    if made {
        // Opening a FIFO without a writer blocks: a hang here is the defect.
        let (send, receive) = std::sync::mpsc::channel();
        std::thread::spawn(move || send.send(load_line(&fifo).map(|_| ())).unwrap());
        let e = receive
            .recv_timeout(Duration::from_secs(10))
            .expect("reading a FIFO line file hangs")
            .unwrap_err()
            .to_string();
        assert_contains(&e, &["a FIFO, not a regular file"]);
    } else {
        eprintln!("mkfifo not available: FIFO case not run");
    }
}

#[test]
fn oversized_line_file_is_refused_before_parsing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.toml");
    let mut text = en50318_text();
    let padding = "# padding padding padding padding padding padding padding padding\n";
    while text.len() <= catenary::line::MAX_LINE_FILE_BYTES as usize {
        text.push_str(padding);
    }
    std::fs::write(&path, &text).unwrap();
    let e = load_line(&path).unwrap_err();
    assert!(matches!(e, LineError::TooLarge { .. }), "{e}");
    assert_contains(&e.to_string(), &["larger than the limit of 1048576 bytes"]);
}

/// docs/line-format.md requires one fixed end per section; two balance weights let the
/// section slide along x (the stiffness matrix is singular).
#[test]
fn balance_weights_at_both_ends_are_refused() {
    let text = en50318_text().replace(
        "start_anchor = \"fixed\"",
        "start_anchor = \"balance_weight\"",
    );
    assert!(text.contains("end_anchor = \"balance_weight\""));
    let e = error_of(&text);
    assert_contains(
        &e,
        &[
            "sections[0].end_anchor",
            "balance weights at both ends",
            "fixed",
        ],
    );
}

/// The regression corpus: each file under `tests/fixtures/hostile/` names in its first line
/// (`# expect: TEXT`) a piece of the error it must give.
#[test]
fn hostile_corpus_gives_the_expected_errors() {
    let dir = corpus_dir();
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{}: first line must be `# expect: ...`", path.display()));
        let started = Instant::now();
        let result = load_line(&path)
            .map_err(|e| e.to_string())
            .and_then(|line| {
                StaticAnalysis::run(&line)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            });
        let e = result.expect_err(&format!("{} was accepted", path.display()));
        assert!(
            e.contains(expect),
            "{}: `{e}` lacks `{expect}`",
            path.display()
        );
        assert!(
            started.elapsed() < Duration::from_secs(20),
            "{}: {:?}",
            path.display(),
            started.elapsed()
        );
        checked += 1;
    }
    assert!(
        checked >= 8,
        "only {checked} corpus files in {}",
        dir.display()
    );
}
