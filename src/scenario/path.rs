//! Dotted key paths (`spacecraft.wheels[2].max_torque_nm`) and their source spans.
//!
//! Every scenario error names the key it is about. A [`KeyPath`] is built while
//! validating; [`SpanIndex`] maps it back to a byte range of the TOML source (and a byte
//! offset back to the deepest key that contains it, for errors that only carry a span).

use std::fmt;
use std::ops::Range;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::setting::Setting;

/// One step of a key path: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Segment {
    /// A table key.
    Key(String),
    /// An index into an array (of tables or of values).
    Index(usize),
}

/// A dotted key path into a scenario document.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct KeyPath(pub Vec<Segment>);

impl KeyPath {
    /// The document root.
    pub fn root() -> Self {
        Self(Vec::new())
    }

    /// Parses `a.b[2].c` (the form [`fmt::Display`] writes).
    pub fn parse(text: &str) -> Self {
        let mut segments = Vec::new();
        for part in text.split('.').filter(|p| !p.is_empty()) {
            let mut pieces = part.split('[');
            if let Some(key) = pieces.next().filter(|k| !k.is_empty()) {
                segments.push(Segment::Key(key.to_owned()));
            }
            for index in pieces {
                if let Ok(i) = index.trim_end_matches(']').parse() {
                    segments.push(Segment::Index(i));
                }
            }
        }
        Self(segments)
    }

    /// Whether this path is `prefix` or lies under it.
    pub fn starts_with(&self, prefix: &KeyPath) -> bool {
        self.0.starts_with(&prefix.0)
    }

    /// This path extended by a key.
    pub fn key(&self, key: &str) -> Self {
        let mut next = self.clone();
        next.0.push(Segment::Key(key.to_owned()));
        next
    }

    /// This path extended by an array index.
    pub fn index(&self, index: usize) -> Self {
        let mut next = self.clone();
        next.0.push(Segment::Index(index));
        next
    }

    /// The path with every array index replaced by `[]`, the form the key reference
    /// ([`crate::scenario::schema::keys`]) uses: `spacecraft.wheels[].max_torque_nm`.
    pub fn pattern(&self) -> String {
        let mut out = String::new();
        for segment in &self.0 {
            match segment {
                Segment::Key(k) => {
                    if !out.is_empty() {
                        out.push('.');
                    }
                    out.push_str(k);
                }
                Segment::Index(_) => out.push_str("[]"),
            }
        }
        out
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        for segment in &self.0 {
            match segment {
                Segment::Key(k) => {
                    if !first {
                        f.write_str(".")?;
                    }
                    f.write_str(k)?;
                }
                Segment::Index(i) => write!(f, "[{i}]")?,
            }
            first = false;
        }
        Ok(())
    }
}

/// Byte spans of every key and value of a parsed TOML document, and the `--set`
/// settings applied over it (whose keys have no span in it).
pub struct SpanIndex<'i> {
    root: Spanned<DeTable<'i>>,
    text: &'i str,
    settings: &'i [Setting],
}

impl<'i> SpanIndex<'i> {
    /// Parses `text` as TOML, keeping spans.
    ///
    /// # Errors
    /// The TOML syntax error, with its span.
    pub fn parse(text: &'i str) -> Result<Self, toml::de::Error> {
        Ok(Self { root: DeTable::parse(text)?, text, settings: &[] })
    }

    /// This index with `settings` applied over the document.
    #[must_use]
    pub fn with_settings(self, settings: &'i [Setting]) -> Self {
        Self { settings, ..self }
    }

    /// The last setting that wrote `path` or a key under it, or that made the key
    /// (a setting under a `path` the file does not have).
    pub fn setting_for(&self, path: &KeyPath) -> Option<&'i Setting> {
        let made = !path.0.is_empty() && self.deepest(path).1 < path.0.len();
        self.settings.iter().rev().find(|s| path.starts_with(&s.path) || (made && s.path.starts_with(path)))
    }

    /// The source text.
    pub fn text(&self) -> &'i str {
        self.text
    }

    /// The parsed document.
    pub fn root(&self) -> &DeTable<'i> {
        self.root.get_ref()
    }

    /// The span of the value at `path`, or of its deepest existing ancestor (the whole
    /// document's start for an empty or unknown path). Points at the key for tables so a
    /// missing-key error lands on the table header.
    pub fn span_of(&self, path: &KeyPath) -> Range<usize> {
        self.deepest(path).0
    }

    /// The span [`Self::span_of`] gives and how many segments of `path` exist.
    fn deepest(&self, path: &KeyPath) -> (Range<usize>, usize) {
        let mut best: Range<usize> = 0..0;
        let mut depth = 0;
        let mut current: Option<&DeValue<'i>> = None;
        let mut table: Option<&DeTable<'i>> = Some(self.root.get_ref());
        for segment in &path.0 {
            let next = match (segment, table, current) {
                (Segment::Key(k), Some(t), _) => t.get_key_value(k.as_str()).map(|(key, value)| {
                    let span = if value.get_ref().is_table() || value.get_ref().is_array() {
                        key.span()
                    } else {
                        value.span()
                    };
                    (span, value)
                }),
                (Segment::Index(i), _, Some(DeValue::Array(a))) => a.get(*i).map(|v| (v.span(), v)),
                _ => None,
            };
            let Some((span, value)) = next else { break };
            if !(span.start == 0 && span.end == 0) {
                best = span;
            }
            depth += 1;
            current = Some(value.get_ref());
            table = value.get_ref().as_table();
        }
        (best, depth)
    }

    /// The deepest key path whose key or value span contains byte `offset`. (The
    /// parser gives a table only its header's span, so tables are searched by content.)
    pub fn path_at(&self, offset: usize) -> KeyPath {
        KeyPath(find_in_table(self.root.get_ref(), offset).unwrap_or_default())
    }

    /// 1-based line and column (in characters) of byte `offset`.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        line_col(self.text, offset)
    }
}

fn find_in_table(table: &DeTable<'_>, offset: usize) -> Option<Vec<Segment>> {
    table.iter().find_map(|(k, v)| {
        let head = Segment::Key(k.get_ref().to_string());
        match find_in_value(v.get_ref(), offset) {
            Some(mut deeper) => {
                deeper.insert(0, head);
                Some(deeper)
            }
            None => (contains(&k.span(), offset) || contains(&v.span(), offset)).then(|| vec![head]),
        }
    })
}

fn find_in_value(value: &DeValue<'_>, offset: usize) -> Option<Vec<Segment>> {
    match value {
        DeValue::Table(t) => find_in_table(t, offset),
        DeValue::Array(a) => a.iter().enumerate().find_map(|(i, v)| match find_in_value(v.get_ref(), offset) {
            Some(mut deeper) => {
                deeper.insert(0, Segment::Index(i));
                Some(deeper)
            }
            None => contains(&v.span(), offset).then(|| vec![Segment::Index(i)]),
        }),
        _ => None,
    }
}

fn contains(span: &Range<usize>, offset: usize) -> bool {
    span.start <= offset && offset < span.end.max(span.start + 1)
}

/// 1-based line and column (in characters) of byte `offset` in `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before.get(line_start..).map_or(0, |s| s.chars().count()) + 1;
    (line, col)
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str =
        "a = 1\n[sc]\nmass_kg = 2.0\n[[sc.wheels]]\nmax_torque_nm = 0.1\n[[sc.wheels]]\nmax_torque_nm = -0.1\n";

    #[test]
    fn display_and_parse_round_trip() {
        let p = KeyPath::parse("spacecraft.wheels[2].max_torque_nm");
        assert_eq!(p.to_string(), "spacecraft.wheels[2].max_torque_nm");
        assert_eq!(p.pattern(), "spacecraft.wheels[].max_torque_nm");
        assert_eq!(KeyPath::parse("timeline[0]").to_string(), "timeline[0]");
    }

    #[test]
    fn span_of_finds_value_in_array_of_tables() {
        let idx = SpanIndex::parse(DOC).unwrap();
        let span = idx.span_of(&KeyPath::parse("sc.wheels[1].max_torque_nm"));
        assert_eq!(&DOC[span.clone()], "-0.1");
        assert_eq!(idx.line_col(span.start), (7, 17));
    }

    #[test]
    fn path_at_inverts_span_of() {
        let idx = SpanIndex::parse(DOC).unwrap();
        for key in ["a", "sc.mass_kg", "sc.wheels[0].max_torque_nm", "sc.wheels[1].max_torque_nm"] {
            let path = KeyPath::parse(key);
            let span = idx.span_of(&path);
            assert_eq!(idx.path_at(span.start), path, "{key}");
        }
    }

    #[test]
    fn missing_key_falls_back_to_the_deepest_ancestor() {
        let idx = SpanIndex::parse(DOC).unwrap();
        let span = idx.span_of(&KeyPath::parse("sc.inertia_kg_m2"));
        assert_eq!(idx.line_col(span.start).0, 2);
    }
}
