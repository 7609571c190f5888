//! The shipped scenarios: the `.toml` files of `configs/` (relative to the working
//! directory, as `aocs list` reads them), and a scenario named by its file stem
//! (`aocs run leo_rw_slew` for `configs/leo_rw_slew.toml`).

use std::path::{Path, PathBuf};

/// Where the shipped scenarios are, relative to the working directory.
pub const DIR: &str = "configs";

/// The scenario files in `dir`, sorted.
///
/// # Errors
/// The directory cannot be read.
pub fn files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

/// The scenario file `arg` names: the file itself if it exists or is not a bare name
/// (its own error comes when it is read), else `configs/<arg>.toml`.
///
/// # Errors
/// A bare name that is neither a file nor a shipped scenario, with the shipped names.
pub fn find(arg: &Path) -> Result<PathBuf, String> {
    let bare = arg.components().count() == 1 && arg.extension().is_none();
    if arg.symlink_metadata().is_ok() || !bare {
        return Ok(arg.to_owned());
    }
    let shipped = Path::new(DIR).join(arg).with_extension("toml");
    if shipped.is_file() {
        return Ok(shipped);
    }
    let names = match files(Path::new(DIR)) {
        Ok(files) => {
            files.iter().filter_map(|f| f.file_stem()?.to_str().map(str::to_owned)).collect::<Vec<_>>().join(", ")
        }
        Err(e) => format!("none: {DIR}/: {e}"),
    };
    Err(format!("{}: no such file, nor a shipped scenario of that name in {DIR}/ (shipped: {names})", arg.display()))
}
