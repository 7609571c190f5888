//! `--set KEY=VALUE`: one scenario key overridden from the command line.
//!
//! A setting is applied to the TOML document before the typed parse ([`super::parse_with`]),
//! so every check a key of the file gets, the override gets too; an error about a key a
//! setting wrote names the `--set` argument instead of a line of the file
//! ([`super::SpanIndex::setting_for`]).

use std::str::FromStr;

use toml::{Table, Value};

use super::path::{KeyPath, Segment};

/// One `--set KEY=VALUE`.
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    /// The argument as given, for messages.
    pub arg: String,
    /// The dotted key (`fsw.pointing.damping`, `spacecraft.wheels[1].max_torque_nm`).
    pub path: KeyPath,
    /// The value: the text parsed as a TOML value, or else taken as a string.
    pub value: Value,
}

impl FromStr for Setting {
    type Err = String;

    /// Parses `KEY=VALUE`: `VALUE` as a TOML value (`600`, `0.8`, `true`, `[1, 2, 3]`,
    /// `"text"`, `{ a = 1 }`), else as the bare string it is (`pd`).
    fn from_str(arg: &str) -> Result<Self, String> {
        let (key, text) = arg.split_once('=').ok_or_else(|| format!("expected KEY=VALUE, got {arg:?}"))?;
        let path = KeyPath::parse(key.trim());
        if !matches!(path.0.first(), Some(Segment::Key(_))) {
            return Err(format!("expected a dotted scenario key before '=', got {key:?}"));
        }
        let text = text.trim();
        let value = toml::from_str::<Table>(&format!("v = {text}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| Value::String(text.to_owned()));
        Ok(Self { arg: arg.to_owned(), path, value })
    }
}

impl Setting {
    /// Writes the value into `doc` at the key, creating the tables on the way.
    ///
    /// # Errors
    /// A key that goes through a value that is not a table, or an index past the end of
    /// an array, as `--set ARG: why`.
    pub fn apply(&self, doc: &mut Table) -> Result<(), String> {
        let fail = |why: String| format!("--set {}: {why}", self.arg);
        let mut table = doc;
        let mut at = KeyPath::root();
        let mut segments = self.path.0.iter().peekable();
        while let Some(segment) = segments.next() {
            let Segment::Key(key) = segment else { return Err(fail(format!("{at} is not an array (it is table)"))) };
            at = at.key(key);
            if segments.peek().is_none() {
                table.insert(key.clone(), self.value.clone());
                return Ok(());
            }
            let mut slot = table.entry(key.clone()).or_insert_with(|| Value::Table(Table::new()));
            while let Some(Segment::Index(i)) = segments.peek() {
                let Value::Array(items) = slot else {
                    return Err(fail(format!("{at} is not an array (it is {})", slot.type_str())));
                };
                let n = items.len();
                slot = items.get_mut(*i).ok_or_else(|| fail(format!("{at} has {n} elements, no [{i}]")))?;
                at = at.index(*i);
                segments.next();
                if segments.peek().is_none() {
                    *slot = self.value.clone();
                    return Ok(());
                }
            }
            table = match slot {
                Value::Table(t) => t,
                other => return Err(fail(format!("{at} is not a table (it is {})", other.type_str()))),
            };
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn applied(doc: &str, arg: &str) -> Result<Table, String> {
        let mut doc: Table = toml::from_str(doc).unwrap();
        arg.parse::<Setting>()?.apply(&mut doc)?;
        Ok(doc)
    }

    #[test]
    fn values_parse_as_toml_or_else_as_strings() {
        let value = |arg: &str| arg.parse::<Setting>().unwrap().value;
        assert_eq!(value("a=600"), Value::Integer(600));
        assert_eq!(value("a=0.8"), Value::Float(0.8));
        assert_eq!(value("a=[1,2,3]"), Value::Array(vec![1.into(), 2.into(), 3.into()]));
        assert_eq!(value("a=pd"), Value::String("pd".into()));
        assert_eq!(value("a=\"x=y\""), Value::String("x=y".into()));
        assert!("no_equals".parse::<Setting>().is_err());
        assert!("=1".parse::<Setting>().is_err());
    }

    #[test]
    fn keys_replace_values_and_create_tables() {
        let doc = applied("[sim]\nduration_s = 10.0\n", "sim.duration_s=600").unwrap();
        assert_eq!(doc["sim"]["duration_s"], Value::Integer(600));
        let doc = applied("[sim]\nduration_s = 10.0\n", "fsw.pointing.damping=0.8").unwrap();
        assert_eq!(doc["fsw"]["pointing"]["damping"], Value::Float(0.8));
        assert_eq!(doc["sim"]["duration_s"], Value::Float(10.0));
    }

    #[test]
    fn array_elements_are_reached_by_index() {
        let doc = "[[w]]\nt = 1.0\n[[w]]\nt = 2.0\n";
        assert_eq!(applied(doc, "w[1].t=3.0").unwrap()["w"][1]["t"], Value::Float(3.0));
        let err = applied(doc, "w[2].t=3.0").unwrap_err();
        assert_eq!(err, "--set w[2].t=3.0: w has 2 elements, no [2]");
        let err = applied("a = 1\n", "a.b=2").unwrap_err();
        assert_eq!(err, "--set a.b=2: a is not a table (it is integer)");
    }
}
