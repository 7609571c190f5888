//! Stage 1 of the runner: the TOML scenario file into typed edge structs, in the file's
//! own units, with the source kept for error locations.
//!
//! [`load`] reads a file and returns a [`Scenario`] or one [`ScenarioError`] that names
//! `file:line:col` and the dotted key. The steps, in order: TOML syntax (spans kept),
//! `schema_version`, the edge types ([`edge`], unknown keys rejected), the value ranges
//! and choices of their JSON Schema ([`schema`]). Checks of the set-up as a whole belong to the next
//! stage, [`crate::resolve`].

pub mod edge;
pub mod edge_dispersions;
pub mod edge_fsw;
pub mod edge_mission;
pub mod edge_structure;
pub mod error;
pub mod log_group;
pub mod names;
pub mod path;
pub mod schema;
pub mod setting;

pub use edge::{SCHEMA_VERSION, ScenarioFile};
pub use error::ScenarioError;
pub use path::{KeyPath, SpanIndex};
pub use setting::Setting;

/// A parsed scenario, with the source it came from.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file as the user named it.
    pub file: String,
    /// The file's bytes, unchanged (attached to the MCAP log).
    pub text: String,
    /// The parsed file, with the settings applied.
    pub edge: ScenarioFile,
    /// The `--set` settings applied over the file, in order.
    pub settings: Vec<Setting>,
}

impl Scenario {
    /// The index that locates errors: spans of the file, keys of the settings.
    ///
    /// # Errors
    /// The file's TOML syntax error (none for a parsed scenario).
    pub fn index(&self) -> Result<SpanIndex<'_>, toml::de::Error> {
        SpanIndex::parse(&self.text).map(|i| i.with_settings(&self.settings))
    }

    /// The scenario as run: the file's own text without settings, else every key as
    /// read with the settings applied, under a comment that names them.
    ///
    /// # Errors
    /// The serialisation error.
    pub fn text_as_run(&self) -> Result<String, toml::ser::Error> {
        if self.settings.is_empty() {
            return Ok(self.text.clone());
        }
        let args: Vec<String> = self.settings.iter().map(|s| format!("--set '{}'", s.arg)).collect();
        Ok(format!("# {} with {}: every key as read.\n", self.file, args.join(" ")) + &toml::to_string(&self.edge)?)
    }
}

/// The largest scenario file read \[bytes\]: the shipped ones are below 20 KiB.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// Reads and parses the scenario at `path`: a regular file (not a FIFO or a device,
/// which could block or never end) of at most [`MAX_FILE_BYTES`].
///
/// # Errors
/// A missing, unreadable, irregular or oversized file, or any of [`parse`]'s errors.
pub fn load(path: &std::path::Path) -> Result<Scenario, ScenarioError> {
    load_with(path, &[])
}

/// [`load`] with `settings` applied over the file ([`parse_with`]).
///
/// # Errors
/// As [`load`].
pub fn load_with(path: &std::path::Path, settings: &[Setting]) -> Result<Scenario, ScenarioError> {
    use std::io::Read as _;
    let file = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|e| ScenarioError::file(&file, format!("cannot read: {e}")))?;
    if !meta.is_file() {
        return Err(ScenarioError::file(&file, "is not a regular file"));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(ScenarioError::file(
            &file,
            format!("is {} bytes, more than the {MAX_FILE_BYTES} a scenario may have", meta.len()),
        ));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| ScenarioError::file(&file, format!("cannot read: {e}")))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(ScenarioError::file(&file, format!("is more than the {MAX_FILE_BYTES} bytes a scenario may have")));
    }
    let text = String::from_utf8(bytes).map_err(|_| ScenarioError::file(&file, "is not UTF-8 text"))?;
    parse_with(&file, &text, settings)
}

/// Parses and validates scenario `text`; `file` names it in errors.
///
/// # Errors
/// The first problem found, as `file:line:col: key message`.
pub fn parse(file: &str, text: &str) -> Result<Scenario, ScenarioError> {
    parse_with(file, text, &[])
}

/// [`parse`] with `settings` applied, in order, to the TOML document before the typed
/// parse, so that every check applies to them; an error about a key a setting wrote
/// names the setting.
///
/// # Errors
/// As [`parse`], and a setting that cannot be applied.
pub fn parse_with(file: &str, text: &str, settings: &[Setting]) -> Result<Scenario, ScenarioError> {
    if text.len() as u64 > MAX_FILE_BYTES {
        return Err(ScenarioError::file(file, format!("is more than the {MAX_FILE_BYTES} bytes a scenario may have")));
    }
    let index = SpanIndex::parse(text).map_err(|e| ScenarioError::syntax(file, text, &e))?.with_settings(settings);
    let mut doc: toml::Table = toml::from_str(text).map_err(|e| ScenarioError::syntax(file, text, &e))?;
    for setting in settings {
        setting.apply(&mut doc).map_err(|message| ScenarioError::file(file, message))?;
    }
    check_version(file, &index, &doc)?;
    let edge = if settings.is_empty() {
        toml::from_str(text).map_err(|e| ScenarioError::serde(file, &index, &e))?
    } else {
        typed_with_settings(file, &index, &doc)?
    };
    schema::check_values(file, &index, &doc)?;
    Ok(Scenario { file: file.to_owned(), text: text.to_owned(), edge, settings: settings.to_vec() })
}

/// The typed parse of `doc`, the file with settings applied: its serde error is found
/// in the document's own text and then located through `index` (the file's spans, the
/// settings' keys).
fn typed_with_settings(file: &str, index: &SpanIndex<'_>, doc: &toml::Table) -> Result<ScenarioFile, ScenarioError> {
    let text = toml::to_string(doc).map_err(|e| ScenarioError::file(file, format!("cannot apply --set: {e}")))?;
    let own = SpanIndex::parse(&text).map_err(|e| ScenarioError::syntax(file, &text, &e))?;
    toml::from_str(&text).map_err(|e| {
        let found = ScenarioError::serde(file, &own, &e);
        ScenarioError::at(file, index, &KeyPath::parse(&found.key), found.message)
    })
}

/// The version is checked first, so a file of another version gets that error rather
/// than a list of unknown keys.
fn check_version(file: &str, index: &SpanIndex<'_>, doc: &toml::Table) -> Result<(), ScenarioError> {
    let path = KeyPath::root().key("schema_version");
    match doc.get("schema_version") {
        None => Err(ScenarioError::at(file, index, &path, format!("is required (this build reads {SCHEMA_VERSION})"))),
        Some(toml::Value::Integer(v)) if *v == SCHEMA_VERSION => Ok(()),
        Some(other) => Err(ScenarioError::at(
            file,
            index,
            &path,
            format!("is {other}, but this build reads schema version {SCHEMA_VERSION} only"),
        )),
    }
}
