//! Scenario errors that a person can act on: `file:line:col: dotted.key message`.

use std::fmt;

use super::path::{KeyPath, SpanIndex, line_col};

/// A scenario file that could not be read, parsed or validated.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ScenarioError {
    /// The file as the user named it.
    pub file: String,
    /// 1-based line (0 when the file could not be read).
    pub line: usize,
    /// 1-based column in characters (0 when the file could not be read).
    pub col: usize,
    /// The dotted key the error is about (empty for document-level errors).
    pub key: String,
    /// What is wrong, phrased to follow the key (`must be > 0, got -0.1`).
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file, self.message)
        } else if self.key.is_empty() {
            write!(f, "{}:{}:{}: {}", self.file, self.line, self.col, self.message)
        } else {
            write!(f, "{}:{}:{}: {} {}", self.file, self.line, self.col, self.key, self.message)
        }
    }
}

impl std::error::Error for ScenarioError {}

impl ScenarioError {
    /// An error about the file as a whole (unreadable, not UTF-8).
    pub fn file(file: &str, message: impl Into<String>) -> Self {
        Self { file: file.to_owned(), line: 0, col: 0, key: String::new(), message: message.into() }
    }

    /// An error about the value at `path`, located through `index`; one about a key a
    /// `--set` setting wrote names the setting instead of a line.
    pub fn at(file: &str, index: &SpanIndex<'_>, path: &KeyPath, message: impl Into<String>) -> Self {
        if let Some(setting) = index.setting_for(path) {
            let key = path.to_string();
            let message = format!("--set {}: {key} {}", setting.arg, message.into());
            return Self { file: file.to_owned(), line: 0, col: 0, key, message };
        }
        let (line, col) = index.line_col(index.span_of(path).start);
        Self { file: file.to_owned(), line, col, key: path.to_string(), message: message.into() }
    }

    /// A TOML syntax error (no span index exists yet).
    pub fn syntax(file: &str, text: &str, err: &toml::de::Error) -> Self {
        let (line, col) = line_col(text, err.span().map_or(0, |s| s.start));
        Self {
            file: file.to_owned(),
            line,
            col,
            key: String::new(),
            message: format!("TOML syntax error: {}", one_line(err.message())),
        }
    }

    /// A serde error (unknown key, wrong type, missing key), located by its span and
    /// named by the key under it.
    pub fn serde(file: &str, index: &SpanIndex<'_>, err: &toml::de::Error) -> Self {
        let offset = err.span().map_or(0, |s| s.start);
        let mut path = index.path_at(offset);
        let raw = one_line(err.message());
        let message = if let Some(name) = backticked(&raw, "missing field `") {
            path = path.key(&name);
            "is required but missing".to_owned()
        } else if let Some(rest) = raw.strip_prefix("unknown field `") {
            let expected = rest.split_once(", expected ").map_or("", |(_, e)| e);
            format!("is not a known key (expected {})", expected.replace('`', ""))
        } else if let Some(rest) = raw.strip_prefix("unknown variant `") {
            let expected = rest.split_once(", expected ").map_or("", |(_, e)| e);
            let got = rest.split('`').next().unwrap_or("");
            format!("must be {}, got \"{got}\"", expected.replace('`', "\""))
        } else {
            raw
        };
        let (line, col) = index.line_col(offset);
        Self { file: file.to_owned(), line, col, key: path.to_string(), message }
    }
}

fn backticked(message: &str, prefix: &str) -> Option<String> {
    message.strip_prefix(prefix).and_then(|rest| rest.split('`').next()).map(str::to_owned)
}

/// Messages must stay on one line.
fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}
