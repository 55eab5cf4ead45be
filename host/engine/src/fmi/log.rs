//! Log messages from FMU instances: kept per instance (the last lines go into error messages)
//! and optionally echoed to stderr.

use std::collections::VecDeque;
use std::sync::Mutex;

/// Number of recent log lines kept per instance.
const KEPT_LINES: usize = 20;

/// Receives the log callbacks of one instance.
#[derive(Debug)]
pub struct LogSink {
    instance: String,
    echo: bool,
    recent: Mutex<VecDeque<String>>,
}

impl LogSink {
    /// A sink for `instance`; `echo` prints each message to stderr.
    pub fn new(instance: &str, echo: bool) -> Self {
        Self {
            instance: instance.to_string(),
            echo,
            recent: Mutex::new(VecDeque::with_capacity(KEPT_LINES)),
        }
    }

    /// Records one message (never panics: it runs inside an `extern "C"` callback).
    pub fn record(&self, status: i32, category: &str, message: &str) {
        let line = format!(
            "[{}] {} {}: {}",
            self.instance,
            status_name(status),
            category,
            message
        );
        if self.echo {
            eprintln!("{line}");
        }
        if let Ok(mut recent) = self.recent.lock() {
            if recent.len() == KEPT_LINES {
                recent.pop_front();
            }
            recent.push_back(line);
        }
    }

    /// The kept lines, formatted for appending to an error message ("" when there are none).
    pub fn tail(&self) -> String {
        match self.recent.lock() {
            Ok(recent) if !recent.is_empty() => {
                let lines: Vec<&str> = recent.iter().map(String::as_str).collect();
                format!("; FMU log:\n  {}", lines.join("\n  "))
            }
            _ => String::new(),
        }
    }
}

/// Name of an FMI status code (same numbering in FMI 2 and 3 up to Fatal).
pub fn status_name(status: i32) -> &'static str {
    match status {
        0 => "OK",
        1 => "Warning",
        2 => "Discard",
        3 => "Error",
        4 => "Fatal",
        5 => "Pending",
        _ => "unknown status",
    }
}
