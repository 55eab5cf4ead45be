//! Text from the user written into result files: CSV fields quoted as RFC 4180 says, and
//! titles escaped for Markdown (and the HTML a Markdown renderer passes through). Pantograph
//! names are refused when they hold what neither could carry cleanly
//! ([`name_problem`], checked with the scenario); titles only when they hold a control
//! character (a newline would end the heading).

/// Characters a pantograph name may not hold (besides control characters): they would split a
/// CSV column or a Markdown table cell, end a code span, or open HTML.
pub const NAME_FORBIDDEN: &[char] = &[',', '"', '`', '|', '<', '>', '&', '\\'];

/// Longest pantograph name, characters (it prefixes every column of the record).
pub const MAX_NAME_CHARS: usize = 64;

/// Why `name` cannot be a pantograph's name, if it cannot.
pub fn name_problem(name: &str) -> Option<String> {
    if name.trim().is_empty() {
        return Some("is empty".into());
    }
    if name.chars().count() > MAX_NAME_CHARS {
        return Some(format!("is longer than {MAX_NAME_CHARS} characters"));
    }
    if let Some(c) = name.chars().find(|c| c.is_control()) {
        return Some(format!(
            "holds the control character {c:?}, which cannot be written into a CSV header or a \
             Markdown heading"
        ));
    }
    if let Some(c) = name.chars().find(|c| NAME_FORBIDDEN.contains(c)) {
        return Some(format!(
            "holds '{c}': a name may not hold any of {} (they would split the CSV columns and \
             the Markdown tables the name goes into)",
            NAME_FORBIDDEN
                .iter()
                .map(char::to_string)
                .collect::<Vec<_>>()
                .join(" ")
        ));
    }
    None
}

/// Why `title` cannot be written as a Markdown heading, if it cannot.
pub fn title_problem(title: &str) -> Option<String> {
    title
        .chars()
        .find(|c| c.is_control())
        .map(|c| format!("holds the control character {c:?}; a title is one line of text"))
}

/// `text` as one RFC 4180 CSV field: quoted (with quotes doubled) when it holds a comma, a
/// quote or a line break.
pub fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// `text` as Markdown inline text that renders as written: Markdown's punctuation escaped with
/// a backslash, `<`, `>` and `&` as HTML entities, control characters as spaces.
pub fn markdown(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '\\' | '`' | '*' | '_' | '[' | ']' | '|' | '#' | '!' => {
                out.push('\\');
                out.push(c);
            }
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// `name` as a plain file-name part: ASCII letters, digits, `-` and `_` kept, anything else
/// (`/`, `.`, spaces) as `_`.
pub fn file_name_part(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_are_quoted_as_rfc_4180_says() {
        assert_eq!(csv_field("leading"), "leading");
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(csv_field("two\nlines"), "\"two\nlines\"");
    }

    #[test]
    fn markdown_text_renders_as_written() {
        assert_eq!(
            markdown("<script>alert(1)</script> & *x* | `y` #1"),
            "&lt;script&gt;alert(1)&lt;/script&gt; &amp; \\*x\\* \\| \\`y\\` \\#1"
        );
        assert_eq!(
            markdown("EN 50318, 320 km/h (4.3)"),
            "EN 50318, 320 km/h (4.3)"
        );
        assert_eq!(markdown("a\nb"), "a b");
    }

    #[test]
    fn names_that_cannot_be_written_are_named_with_the_reason() {
        assert_eq!(name_problem("leading"), None);
        assert_eq!(name_problem("rear/../1"), None);
        assert!(name_problem("a,b").unwrap().contains("holds ','"));
        assert!(name_problem("a\nb").unwrap().contains("'\\n'"));
        assert!(name_problem("").unwrap().contains("is empty"));
        assert!(
            name_problem(&"x".repeat(65))
                .unwrap()
                .contains("longer than 64")
        );
        for c in NAME_FORBIDDEN {
            assert!(name_problem(&format!("a{c}b")).is_some(), "{c}");
        }
        assert_eq!(title_problem("EN 50318, 320 km/h"), None);
        assert!(title_problem("a\n# b").is_some());
    }

    #[test]
    fn file_name_parts_hold_no_path() {
        assert_eq!(file_name_part("rear/../1"), "rear____1");
        assert_eq!(file_name_part("../../etc"), "______etc");
    }
}
