//! The `aocs` command-line tool.

fn main() {
    println!("aocs {}", env!("CARGO_PKG_VERSION"));
}
