//! Compiles the telemetry schema `proto/aocs/telemetry.proto` into Rust types (prost) and
//! the descriptor set that every MCAP file carries as the schema of its aocs channels;
//! and lists the shipped scenarios `configs/*.toml` for `src/shipped.rs` to compile in.

use std::path::{Path, PathBuf};

use prost::Message as _;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed=proto");
    let descriptors = protox::compile(["aocs/telemetry.proto"], ["proto"])?;
    let out = PathBuf::from(std::env::var("OUT_DIR")?);
    std::fs::write(out.join("aocs_telemetry.descriptors.bin"), descriptors.encode_to_vec())?;
    prost_build::Config::new()
        .type_attribute(".aocs", "#[derive(serde::Serialize, serde::Deserialize)]")
        .compile_fds(descriptors)?;
    println!("cargo:rerun-if-changed=configs");
    std::fs::write(out.join("shipped_scenarios.rs"), shipped_table(Path::new("configs"))?)?;
    Ok(())
}

/// The scenarios of `dir` as a Rust expression: a slice of `Embedded { name, text }`
/// sorted by name, each text an `include_str!` of the file's absolute path.
fn shipped_table(dir: &Path) -> Result<String, Box<dyn std::error::Error>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?.map(|e| e.map(|e| e.path())).collect::<Result<_, _>>()?;
    files.retain(|p| p.extension().is_some_and(|x| x == "toml"));
    files.sort();
    let mut table = String::from("&[\n");
    for file in files {
        let name = file.file_stem().and_then(|s| s.to_str()).ok_or("a scenario file name that is not UTF-8")?;
        let path = std::fs::canonicalize(&file)?;
        table += &format!("    Embedded {{ name: {name:?}, text: include_str!({:?}) }},\n", path.display().to_string());
    }
    Ok(table + "]\n")
}
