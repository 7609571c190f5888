//! Mission scenarios: the TOML file, its validation, and its SI form.
//!
//! [`load`] reads a file and returns a [`Scenario`] or one [`ScenarioError`] that names
//! `file:line:col` and the dotted key. The steps, in order: TOML syntax (spans kept),
//! `schema_version`, the edge types ([`edge`], unknown keys rejected), the value ranges
//! of [`keys::KEYS`], then set-ups that are inconsistent as a whole ([`consistency`]).

pub mod consistency;
pub mod edge;
pub mod edge_dispersions;
pub mod edge_fsw;
pub mod edge_mission;
pub mod error;
pub mod fsw_config;
pub mod fsw_mission;
pub mod keys;
pub mod path;
pub mod si;

pub use edge::{SCHEMA_VERSION, ScenarioFile};
pub use error::ScenarioError;
pub use path::{KeyPath, SpanIndex};

/// A scenario that passed every check, with the source it came from.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file as the user named it.
    pub file: String,
    /// The file's bytes, unchanged (attached to the MCAP log).
    pub text: String,
    /// The parsed file.
    pub edge: ScenarioFile,
}

/// Reads and validates the scenario at `path`.
///
/// # Errors
/// A missing or unreadable file, or any of [`parse`]'s errors.
pub fn load(path: &std::path::Path) -> Result<Scenario, ScenarioError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ScenarioError::file(&file, format!("cannot read: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|_| ScenarioError::file(&file, "is not UTF-8 text"))?;
    parse(&file, &text)
}

/// Parses and validates scenario `text`; `file` names it in errors.
///
/// # Errors
/// The first problem found, as `file:line:col: key message`.
pub fn parse(file: &str, text: &str) -> Result<Scenario, ScenarioError> {
    let index = SpanIndex::parse(text).map_err(|e| ScenarioError::syntax(file, text, &e))?;
    let doc: toml::Table = toml::from_str(text).map_err(|e| ScenarioError::syntax(file, text, &e))?;
    check_version(file, &index, &doc)?;
    let edge: ScenarioFile = toml::from_str(text).map_err(|e| ScenarioError::serde(file, &index, &e))?;
    keys::check_ranges(file, &index, &doc)?;
    let at = |(path, message): consistency::Failure| ScenarioError::at(file, &index, &path, message);
    consistency::check(&edge).map_err(at)?;
    edge_dispersions::check(&edge).map_err(at)?;
    fsw_config::fsw_config(&edge).map_err(at)?;
    Ok(Scenario { file: file.to_owned(), text: text.to_owned(), edge })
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
