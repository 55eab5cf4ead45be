//! Lenient parsing of the resource location handed to instantiate.
//!
//! FMI 2 passes a URI (`file:///tmp/x/resources`, `file:/tmp/x/resources`,
//! `file://localhost/tmp/x/resources`, percent-encoded); FMI 3 passes a plain path, normally with
//! a trailing separator. Both may be NULL or empty (= no resources). Entry point:
//! [`parse_resource_location`].

use std::path::PathBuf;

/// The resource directory named by `location`, or `None` when there is none.
///
/// Accepts URIs and plain paths in both FMI versions; a trailing separator is dropped.
pub fn parse_resource_location(location: Option<&str>) -> Option<PathBuf> {
    let location = location?.trim();
    if location.is_empty() {
        return None;
    }
    let path = match location.strip_prefix("file:") {
        Some(rest) => {
            let rest = match rest.strip_prefix("//") {
                // file://host/path: keep the path; an empty host or localhost is local.
                Some(after) => match after.find('/') {
                    Some(slash) => &after[slash..],
                    None => after,
                },
                None => rest,
            };
            percent_decode(rest)
        }
        None => location.to_owned(),
    };
    let trimmed = path.trim_end_matches(['/', '\\']);
    if trimmed.is_empty() {
        Some(PathBuf::from("/"))
    } else {
        Some(PathBuf::from(trimmed))
    }
}

fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%'
            && let (Some(hi), Some(lo)) = (
                bytes.get(i + 1).copied().and_then(hex),
                bytes.get(i + 2).copied().and_then(hex),
            )
        {
            out.push((hi * 16 + lo) as u8);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmi2_uris_and_fmi3_paths() {
        let expected = Some(PathBuf::from("/tmp/x y/resources"));
        for location in [
            "file:///tmp/x%20y/resources",
            "file:///tmp/x%20y/resources/",
            "file:/tmp/x%20y/resources",
            "file://localhost/tmp/x%20y/resources",
            "/tmp/x y/resources/",
            "/tmp/x y/resources",
        ] {
            assert_eq!(
                parse_resource_location(Some(location)),
                expected,
                "{location}"
            );
        }
        assert_eq!(parse_resource_location(None), None);
        assert_eq!(parse_resource_location(Some("")), None);
        assert_eq!(
            parse_resource_location(Some("file:///tmp/%zz")),
            Some(PathBuf::from("/tmp/%zz"))
        );
    }
}
