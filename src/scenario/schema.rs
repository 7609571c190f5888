//! The scenario's JSON Schema (draft 2020-12), derived once from the edge types, and
//! everything that reads it: the range and choice checks of [`check_values`], the key
//! reference `aocs schema` prints ([`reference()`]; one key: [`describe`]), the key
//! look-up of the Python overrides ([`lookup`]) and `schema/scenario.schema.json`
//! ([`json_text`], `aocs schema --json`).
//!
//! A key is described once, on its edge type ([`super::edge`]): its doc comment is the
//! description, its serde default the default, `#[schemars(extend("x-unit" = ...))]` the
//! unit and one of the bound transforms below the range:
//!
//! ```text
//! /// Simulated duration \[s\].
//! #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
//! pub duration_s: f64,
//! ```
//!
//! Array lengths come from the types (`[f64; 3]` gives `minItems` = `maxItems` = 3) and
//! enums list their choices.

use std::fmt::Write as _;
use std::sync::OnceLock;

use schemars::Schema;
use schemars::generate::SchemaSettings;
use serde_json::{Map, Value};

use super::edge::ScenarioFile;
use super::error::ScenarioError;
use super::path::{KeyPath, SpanIndex};

/// Bound transform: every number of the key (each element of an array) must be > `bound`.
pub fn gt(bound: f64) -> impl FnMut(&mut Schema) {
    move |schema| {
        on_numbers(schema, &mut |o| {
            o.remove("minimum");
            o.insert("exclusiveMinimum".into(), bound.into());
        });
    }
}

/// Bound transform: every number of the key must be >= `bound`.
pub fn ge(bound: f64) -> impl FnMut(&mut Schema) {
    move |schema| {
        on_numbers(schema, &mut |o| {
            o.remove("exclusiveMinimum");
            o.insert("minimum".into(), bound.into());
        });
    }
}

/// Bound transform: every number of the key must be <= `bound`.
pub fn le(bound: f64) -> impl FnMut(&mut Schema) {
    move |schema| {
        on_numbers(schema, &mut |o| {
            o.remove("exclusiveMaximum");
            o.insert("maximum".into(), bound.into());
        });
    }
}

/// Bound transform: every number of the key must be within `[lo, hi]`.
pub fn closed(lo: f64, hi: f64) -> impl FnMut(&mut Schema) {
    move |schema| {
        on_numbers(schema, &mut |o| {
            o.insert("minimum".into(), lo.into());
            o.insert("maximum".into(), hi.into());
        });
    }
}

/// Bound transform: every number of the key must be within `[lo, hi)`.
pub fn half_open(lo: f64, hi: f64) -> impl FnMut(&mut Schema) {
    move |schema| {
        on_numbers(schema, &mut |o| {
            o.insert("minimum".into(), lo.into());
            o.insert("exclusiveMaximum".into(), hi.into());
        });
    }
}

/// Choices transform: the string key (each element of an array key) is one of `names`,
/// the names its value is checked against ([`check_values`]).
pub fn one_of(names: impl IntoIterator<Item = &'static str>) -> impl FnMut(&mut Schema) {
    let names: Vec<Value> = names.into_iter().map(Value::from).collect();
    move |schema| {
        on_leaves(schema, &["string"], &mut |o| {
            o.insert("enum".into(), Value::Array(names.clone()));
        });
    }
}

/// Applies `f` to the number schema of a key: the key's own, or its elements' (arrays
/// of arrays included).
fn on_numbers(schema: &mut Schema, f: &mut dyn FnMut(&mut Map<String, Value>)) {
    on_leaves(schema, &["number", "integer"], f);
}

/// Applies `f` to the schema of a key, or of its elements, whose type is one of `types`.
fn on_leaves(schema: &mut Schema, types: &[&str], f: &mut dyn FnMut(&mut Map<String, Value>)) {
    let Some(o) = schema.as_object_mut() else { return };
    if types.iter().any(|t| has_type(o, t)) {
        f(o);
    } else if let Some(items) = o.get_mut("items").and_then(|i| <&mut Schema>::try_from(i).ok()) {
        on_leaves(items, types, f);
    }
}

fn has_type(o: &Map<String, Value>, ty: &str) -> bool {
    match o.get("type") {
        Some(Value::String(t)) => t == ty,
        Some(Value::Array(ts)) => ts.iter().any(|t| t.as_str() == Some(ty)),
        _ => false,
    }
}

/// The JSON Schema of [`ScenarioFile`], built on first use.
pub fn json_schema() -> &'static Value {
    static SCHEMA: OnceLock<Value> = OnceLock::new();
    SCHEMA.get_or_init(|| {
        let schema = SchemaSettings::draft2020_12().into_generator().into_root_schema_for::<ScenarioFile>();
        let mut value = schema.to_value();
        tidy(&mut value);
        value
    })
}

/// The JSON Schema as `schema/scenario.schema.json` holds it (`aocs schema --json`).
pub fn json_text() -> String {
    let mut text = serde_json::to_string_pretty(json_schema()).unwrap_or_default();
    text.push('\n');
    text
}

/// Describes TOML rather than JSON: no `null` (an absent key is the only "none"), a
/// table's default is `{}` (its keys carry their own), and descriptions are plain text
/// (the doc comments' lines joined, rustdoc escapes and link brackets removed).
pub fn tidy(schema: &mut Value) {
    let Value::Object(o) = schema else { return };
    if let Some(Value::Array(types)) = o.get_mut("type") {
        types.retain(|t| t != "null");
        if let [single] = types.as_slice() {
            let single = single.clone();
            o.insert("type".into(), single);
        }
    }
    if let Some(Value::Array(any)) = o.get_mut("anyOf") {
        any.retain(|s| s.get("type").and_then(Value::as_str) != Some("null"));
        if any.len() == 1
            && let Some(Value::Object(only)) = any.pop()
        {
            o.remove("anyOf");
            for (k, v) in only {
                o.entry(k).or_insert(v);
            }
        }
    }
    match o.get("default") {
        Some(Value::Null) => {
            o.remove("default");
        }
        Some(Value::Object(_)) => {
            o.insert("default".into(), Value::Object(Map::new()));
        }
        _ => {}
    }
    if let Some(Value::String(d)) = o.get_mut("description") {
        *d = plain_text(d);
    }
    for (k, v) in o.iter_mut() {
        match (k.as_str(), v) {
            ("items", s) => tidy(s),
            ("anyOf" | "oneOf", Value::Array(alternatives)) => alternatives.iter_mut().for_each(tidy),
            ("properties" | "$defs", Value::Object(named)) => named.values_mut().for_each(tidy),
            _ => {}
        }
    }
}

/// A doc comment as one line of plain text.
fn plain_text(doc: &str) -> String {
    let joined = doc.split_whitespace().collect::<Vec<_>>().join(" ");
    let unescaped = joined.replace("\\[", "[").replace("\\]", "]");
    // Intra-doc links [`x`] read as `x`.
    let mut out = String::with_capacity(unescaped.len());
    let mut rest = unescaped.as_str();
    while let Some(start) = rest.find("[`") {
        let Some(len) = rest[start..].find("`]") else { break };
        out.push_str(&rest[..start]);
        out.push_str(&rest[start + 1..start + len + 1]);
        rest = &rest[start + len + 2..];
    }
    out.push_str(rest);
    out
}

/// `schema` with its `$ref` followed (to the root's `$defs`).
pub fn resolve(schema: &Value) -> &Value {
    let mut s = schema;
    for _ in 0..8 {
        let Some(name) = s.get("$ref").and_then(Value::as_str).and_then(|r| r.strip_prefix("#/$defs/")) else {
            break;
        };
        match json_schema().get("$defs").and_then(|d| d.get(name)) {
            Some(target) => s = target,
            None => break,
        }
    }
    s
}

/// The accepted values of a number: finite, and within the schema's bounds.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Bounds {
    /// Lower bound and whether it is accepted.
    pub lower: Option<(f64, bool)>,
    /// Upper bound and whether it is accepted.
    pub upper: Option<(f64, bool)>,
}

impl Bounds {
    /// The bounds of a number schema (`minimum`, `exclusiveMinimum`, `maximum`,
    /// `exclusiveMaximum`).
    pub fn of(schema: &Value) -> Self {
        let get = |k: &str| schema.get(k).and_then(Value::as_f64);
        Self {
            lower: get("exclusiveMinimum").map(|v| (v, false)).or_else(|| get("minimum").map(|v| (v, true))),
            upper: get("exclusiveMaximum").map(|v| (v, false)).or_else(|| get("maximum").map(|v| (v, true))),
        }
    }

    /// Whether `v` is accepted.
    pub fn accepts(self, v: f64) -> bool {
        v.is_finite()
            && self.lower.is_none_or(|(lo, incl)| if incl { v >= lo } else { v > lo })
            && self.upper.is_none_or(|(hi, incl)| if incl { v <= hi } else { v < hi })
    }

    /// The requirement as a phrase that follows the key (`must be > 0`).
    pub fn describe(self) -> String {
        format!("must be {}", self.text())
    }

    /// The requirement alone: `> 0`, `in [0, 1)`, `finite`.
    pub fn text(self) -> String {
        match (self.lower, self.upper) {
            (None, None) => "finite".to_owned(),
            (Some((lo, incl)), None) => format!("{} {lo}", if incl { ">=" } else { ">" }),
            (None, Some((hi, incl))) => format!("{} {hi}", if incl { "<=" } else { "<" }),
            (Some((lo, li)), Some((hi, hi_incl))) => {
                format!("in {}{lo}, {hi}{}", if li { '[' } else { '(' }, if hi_incl { ']' } else { ')' })
            }
        }
    }
}

/// Checks every number of the document against its key's bounds in the schema (each
/// element of an array, each number of a spread), and every string against its key's
/// choices. Run after the edge types accepted the document, so its shape matches the
/// schema.
///
/// # Errors
/// The first value out of range, located at its key: `key must be > 0, got -0.1`,
/// `key must be one of "a", "b", got "c"`.
pub fn check_values(file: &str, index: &SpanIndex<'_>, doc: &toml::Table) -> Result<(), ScenarioError> {
    walk_table(doc, json_schema(), &KeyPath::root(), &mut |path, schema, leaf| match leaf {
        Leaf::Text(value) => {
            let names = choices(schema);
            if names.is_empty() || names.iter().any(|n| n == value) {
                Ok(())
            } else {
                let listed: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
                let message = format!("must be one of {}, got \"{value}\"", listed.join(", "));
                Err(ScenarioError::at(file, index, path, message))
            }
        }
        Leaf::Number(value) => {
            let bounds = Bounds::of(schema);
            if bounds.accepts(value) {
                Ok(())
            } else {
                Err(ScenarioError::at(file, index, path, format!("{}, got {value}", bounds.describe())))
            }
        }
        Leaf::Array(len) => match length_problem(schema, len) {
            None => Ok(()),
            Some(problem) => Err(ScenarioError::at(file, index, path, problem)),
        },
    })
}

/// What the walk meets: a number, a string, or an array with its length.
#[derive(Debug, Clone, Copy)]
enum Leaf<'a> {
    Number(f64),
    Text(&'a str),
    Array(usize),
}

/// Why `len` elements break the array schema's `minItems`/`maxItems`, if they do (serde
/// reads a fixed-size array from a longer one without a word, so it is checked here).
fn length_problem(schema: &Value, len: usize) -> Option<String> {
    let get = |k: &str| schema.get(k).and_then(Value::as_u64).and_then(|n| usize::try_from(n).ok());
    match (get("minItems"), get("maxItems")) {
        (Some(lo), Some(hi)) if lo == hi && len != lo => Some(format!("must have {lo} values, got {len}")),
        (Some(lo), _) if len < lo => Some(format!("must have at least {lo} values, got {len}")),
        (_, Some(hi)) if len > hi => Some(format!("must have at most {hi} values, got {len}")),
        _ => None,
    }
}

type Visit<'a> = dyn FnMut(&KeyPath, &Value, Leaf<'_>) -> Result<(), ScenarioError> + 'a;

fn walk_table(table: &toml::Table, schema: &Value, path: &KeyPath, visit: &mut Visit<'_>) -> Result<(), ScenarioError> {
    let properties = resolve(schema).get("properties");
    table.iter().try_for_each(|(k, v)| match properties.and_then(|p| p.get(k)) {
        Some(s) => walk_value(v, s, &path.key(k), visit),
        None => Ok(()),
    })
}

fn walk_value(value: &toml::Value, schema: &Value, path: &KeyPath, visit: &mut Visit<'_>) -> Result<(), ScenarioError> {
    let schema = branch_for(resolve(schema), value);
    match value {
        toml::Value::Float(f) => visit(path, schema, Leaf::Number(*f)),
        #[allow(clippy::cast_precision_loss)]
        toml::Value::Integer(i) => visit(path, schema, Leaf::Number(*i as f64)),
        toml::Value::Array(a) => {
            visit(path, schema, Leaf::Array(a.len()))?;
            match schema.get("items") {
                Some(items) => a.iter().enumerate().try_for_each(|(i, v)| walk_value(v, items, &path.index(i), visit)),
                None => Ok(()),
            }
        }
        toml::Value::String(text) => visit(path, schema, Leaf::Text(text)),
        toml::Value::Table(t) => walk_table(t, schema, path, visit),
        _ => Ok(()),
    }
}

/// The alternative of a `oneOf` / `anyOf` schema that `value`'s shape matches (a
/// number, an array, or a table whose keys it lists); the schema itself otherwise.
fn branch_for<'s>(schema: &'s Value, value: &toml::Value) -> &'s Value {
    let alternatives = schema.get("oneOf").or_else(|| schema.get("anyOf")).and_then(Value::as_array);
    let Some(alternatives) = alternatives else { return schema };
    alternatives
        .iter()
        .map(resolve)
        .find(|s| {
            let o = s.as_object();
            let is = |ty| o.is_some_and(|o| has_type(o, ty));
            match value {
                toml::Value::Float(_) => is("number"),
                toml::Value::Integer(_) => is("number") || is("integer"),
                toml::Value::Array(_) => is("array"),
                toml::Value::Table(t) => {
                    is("object") && t.keys().all(|k| s.get("properties").is_some_and(|p| p.get(k).is_some()))
                }
                _ => false,
            }
        })
        .unwrap_or(schema)
}

/// Whether a key must be given.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Presence {
    /// The key must be present (when its table is).
    Required,
    /// Absent means "not used" (an optional table or criterion).
    Absent,
    /// Absent means this value, written as TOML.
    Value(String),
}

/// One key of the reference, as the schema describes it.
#[derive(Debug, Clone, PartialEq)]
pub struct Key {
    /// Dotted path with `[]` for array elements: `spacecraft.wheels[].max_torque_nm`.
    pub path: String,
    /// TOML type: `float`, `integer`, `string`, `bool`, `table`, `array of tables`,
    /// `[float; 3]`, `one of a | b`, ...
    pub kind: String,
    /// Unit of its numbers (`-` when dimensionless), `None` when it has none.
    pub unit: Option<String>,
    /// Default when absent.
    pub default: Presence,
    /// Accepted range of its numbers (`> 0`, `in [0, 1)`, ...); `-` when it has none.
    pub range: String,
    /// The choices of an enumerated key (or of its elements), empty otherwise.
    pub choices: Vec<String>,
    /// What it means.
    pub doc: String,
    /// Its schema (the property, `$ref` not followed).
    pub schema: &'static Value,
}

/// Every key a scenario may contain, in document order: a table's own keys before its
/// sub-tables, each group sorted.
pub fn keys() -> &'static [Key] {
    static KEYS: OnceLock<Vec<Key>> = OnceLock::new();
    KEYS.get_or_init(|| {
        let mut out = Vec::new();
        collect(json_schema(), "", &mut out);
        out
    })
}

/// The key whose pattern (`a.b[].c`) is `pattern`.
pub fn lookup(pattern: &str) -> Option<&'static Key> {
    keys().iter().find(|k| k.path == pattern)
}

/// The schema of the table under a key: the object itself, the element of an array of
/// tables, or the one table among a key's alternatives (a value that is a switch or a
/// table, such as `orbit.solar_pressure`).
fn table_of(schema: &Value) -> Option<&Value> {
    let s = resolve(schema);
    let s = match s.get("type").and_then(Value::as_str) {
        Some("array") => resolve(s.get("items")?),
        _ => s,
    };
    if s.get("properties").is_some() {
        return Some(s);
    }
    let mut tables = s.get("anyOf")?.as_array()?.iter().map(resolve).filter(|a| a.get("properties").is_some());
    match (tables.next(), tables.next()) {
        (Some(table), None) => Some(table),
        _ => None,
    }
}

fn collect(object: &'static Value, prefix: &str, out: &mut Vec<Key>) {
    let Some(properties) = object.get("properties").and_then(Value::as_object) else { return };
    let required = |name: &str| {
        object.get("required").and_then(Value::as_array).is_some_and(|r| r.iter().any(|n| n.as_str() == Some(name)))
    };
    let (tables, leaves): (Vec<_>, Vec<_>) = properties.iter().partition(|(_, s)| table_of(s).is_some());
    for (name, schema) in leaves.into_iter().chain(tables) {
        let path = format!("{prefix}{name}");
        let default = if required(name) {
            Presence::Required
        } else {
            schema.get("default").map_or(Presence::Absent, |d| Presence::Value(toml_inline(d)))
        };
        let target = resolve(schema);
        let doc = schema.get("description").or_else(|| target.get("description"));
        out.push(Key {
            kind: kind(schema),
            unit: schema.get("x-unit").and_then(Value::as_str).map(str::to_owned),
            default,
            range: range(schema),
            choices: key_choices(schema),
            doc: doc.and_then(Value::as_str).unwrap_or_default().to_owned(),
            schema,
            path: path.clone(),
        });
        if let Some(table) = table_of(schema) {
            let array = resolve(schema).get("type").and_then(Value::as_str) == Some("array");
            collect(table, &format!("{path}{}.", if array { "[]" } else { "" }), out);
        }
    }
}

/// The choices of an enumerated string (`enum`, or `oneOf` of `const`s); empty for any
/// other schema.
pub fn choices(schema: &Value) -> Vec<String> {
    let s = resolve(schema);
    if let Some(e) = s.get("enum").and_then(Value::as_array) {
        return e.iter().filter_map(Value::as_str).map(str::to_owned).collect();
    }
    let consts: Option<Vec<String>> = s
        .get("oneOf")
        .and_then(Value::as_array)
        .map(|alts| alts.iter().map(|a| resolve(a).get("const").and_then(Value::as_str).map(str::to_owned)).collect())
        .unwrap_or(None);
    consts.unwrap_or_default()
}

/// The choices of an enumerated key, or of its elements (a list of names).
fn key_choices(schema: &Value) -> Vec<String> {
    let own = choices(schema);
    if !own.is_empty() {
        return own;
    }
    resolve(schema).get("items").map(choices).unwrap_or_default()
}

/// The TOML type of a key, as the reference writes it.
fn kind(schema: &Value) -> String {
    let s = resolve(schema);
    let choices = choices(schema);
    if !choices.is_empty() {
        return format!("one of {}", choices.join(" | "));
    }
    if let Some(alts) = s.get("oneOf").or_else(|| s.get("anyOf")).and_then(Value::as_array) {
        return alts.iter().map(alternative).collect::<Vec<_>>().join(" or ");
    }
    match s.get("type").and_then(Value::as_str) {
        Some("number") => "float".to_owned(),
        Some("integer") => "integer".to_owned(),
        Some("string") => "string".to_owned(),
        Some("boolean") => "bool".to_owned(),
        Some("object") => "table".to_owned(),
        Some("array") => {
            let items = s.get("items").unwrap_or(&Value::Null);
            if table_of(items).is_some() {
                return "array of tables".to_owned();
            }
            let inner = kind(items);
            match (s.get("minItems"), s.get("maxItems")) {
                (Some(lo), Some(hi)) if lo == hi => format!("[{inner}; {lo}]"),
                _ => format!("[{inner}]"),
            }
        }
        _ => "any".to_owned(),
    }
}

/// One alternative of a composite type: a one-key table (`{ normal = float }`) or a type.
fn alternative(schema: &Value) -> String {
    let s = resolve(schema);
    match s.get("properties").and_then(Value::as_object) {
        Some(p) if p.len() == 1 => p.iter().map(|(k, v)| format!("{{ {k} = {} }}", kind(v))).collect(),
        _ => kind(s),
    }
}

/// The range column of a key: the bounds of its numbers, per alternative where they
/// differ (`normal, uniform: >= 0; fixed: finite`), `-` when it holds no number.
fn range(schema: &Value) -> String {
    if table_of(schema).is_some() {
        return "-".to_owned();
    }
    if let Some(c) = schema.get("const") {
        return format!("= {c}");
    }
    let mut found: Vec<(String, Bounds)> = Vec::new();
    numbers(schema, "", &mut found);
    let Some((_, first)) = found.first() else { return "-".to_owned() };
    if found.iter().all(|(_, b)| b == first) {
        return first.text();
    }
    let mut groups: Vec<(Vec<&str>, Bounds)> = Vec::new();
    for (label, b) in &found {
        match groups.iter_mut().find(|(_, g)| g == b) {
            Some((labels, _)) if !labels.contains(&label.as_str()) => labels.push(label),
            Some(_) => {}
            None => groups.push((vec![label], *b)),
        }
    }
    let parts: Vec<String> = groups.iter().map(|(labels, b)| format!("{}: {}", labels.join(", "), b.text())).collect();
    parts.join("; ")
}

/// Every number schema under `schema`, labelled by the one-key table it is in.
fn numbers(schema: &Value, label: &str, out: &mut Vec<(String, Bounds)>) {
    let s = resolve(schema);
    if let Some(alts) = s.get("oneOf").or_else(|| s.get("anyOf")).and_then(Value::as_array) {
        for a in alts {
            numbers(a, label, out);
        }
        return;
    }
    match s.get("type").and_then(Value::as_str) {
        Some("number" | "integer") => out.push((label.to_owned(), Bounds::of(s))),
        Some("array") => {
            if let Some(items) = s.get("items") {
                numbers(items, label, out);
            }
        }
        Some("object") => {
            if let Some(p) = s.get("properties").and_then(Value::as_object).filter(|p| p.len() == 1) {
                for (k, v) in p {
                    numbers(v, k, out);
                }
            }
        }
        _ => {}
    }
}

/// A JSON value written as an inline TOML value.
fn toml_inline(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => Value::String(s.clone()).to_string(),
        Value::Array(a) => format!("[{}]", a.iter().map(toml_inline).collect::<Vec<_>>().join(", ")),
        Value::Object(o) if o.is_empty() => "{}".to_owned(),
        Value::Object(o) => {
            format!(
                "{{ {} }}",
                o.iter().map(|(k, v)| format!("{k} = {}", toml_inline(v))).collect::<Vec<_>>().join(", ")
            )
        }
    }
}

/// A Markdown table cell: `|` escaped so every row has the same number of separators.
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The description without the unit in brackets, which has its own column.
fn meaning(k: &Key) -> String {
    match &k.unit {
        Some(u) => k.doc.replace(&format!(" [{u}]"), "").replace(&format!("[{u}]"), ""),
        None => k.doc.clone(),
    }
}

/// The default column of a key: `required`, `absent` or the TOML value.
fn default_text(default: &Presence) -> String {
    match default {
        Presence::Required => "required".to_owned(),
        Presence::Absent => "absent".to_owned(),
        Presence::Value(v) => format!("`{v}`"),
    }
}

/// A dotted key as the reference names it: element indices (`[0]`) and the `[]` of
/// arrays of tables dropped, so `faults[0].kind`, `faults[].kind` and `faults.kind` are
/// one key.
fn bare(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    let mut in_index = false;
    for c in path.chars() {
        match c {
            '[' => in_index = true,
            ']' => in_index = false,
            c if !in_index => out.push(c),
            _ => {}
        }
    }
    out
}

/// The reference of one key (`aocs schema KEY`): its dotted path as the reference writes
/// it, then its type, unit, default, range, choices and meaning, one per line.
///
/// # Errors
/// An unknown key, with the closest known ones.
pub fn describe(key: &str) -> Result<String, String> {
    let wanted = bare(key.trim());
    let Some(k) = keys().iter().find(|k| bare(&k.path) == wanted) else {
        return Err(unknown_key(key, &wanted));
    };
    let mut out = format!("{}\n", k.path);
    let mut line = |name: &str, value: &str| {
        let _ = writeln!(out, "  {name:<8} {value}");
    };
    line("type:", &k.kind);
    line("unit:", k.unit.as_deref().unwrap_or("-"));
    line("default:", &default_text(&k.default));
    line("range:", &k.range);
    if !k.choices.is_empty() {
        line("choices:", &k.choices.join(", "));
    }
    line("meaning:", &meaning(k));
    Ok(out)
}

/// The error of an unknown key: the known keys within a few edits of it, or ending in
/// its last name.
fn unknown_key(key: &str, wanted: &str) -> String {
    let last = wanted.rsplit('.').next().unwrap_or(wanted);
    let mut close: Vec<(usize, &str)> = keys()
        .iter()
        .map(|k| (strsim::levenshtein(&bare(&k.path), wanted), k.path.as_str()))
        .filter(|(d, p)| *d <= 3.max(wanted.len() / 4) || bare(p).rsplit('.').next() == Some(last))
        .collect();
    close.sort_unstable();
    let close: Vec<&str> = close.iter().take(5).map(|(_, p)| *p).collect();
    match close.as_slice() {
        [] => format!("{key} is not a scenario key (`aocs schema` lists them)"),
        _ => format!("{key} is not a scenario key; did you mean {}?", close.join(", ")),
    }
}

/// The reference of every key, as `aocs schema` prints it.
pub fn reference() -> String {
    let mut out = format!(
        "# Scenario schema reference (schema_version = {})\n\n\
         Every dimensioned key carries its unit as a suffix. `[]` marks an element of an array of tables. \
         The same schema as JSON: `aocs schema --json` (shipped as `schema/scenario.schema.json`).\n\n\
         | key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n",
        super::SCHEMA_VERSION
    );
    for k in keys() {
        let default = default_text(&k.default);
        let _ = writeln!(
            out,
            "| `{}` | {} | {} | {} | {} | {} |",
            cell(&k.path),
            cell(&k.kind),
            cell(k.unit.as_deref().unwrap_or("-")),
            cell(&default),
            cell(&k.range),
            cell(&meaning(k)),
        );
    }
    out
}
