"""The `aocs` binary of the optimised build, for tests that compare with the CLI."""

import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[3]


def aocs_binary() -> pathlib.Path:
    """`target/release/aocs` (under `CARGO_TARGET_DIR` when set), built if missing."""
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    exe = target / "release" / "aocs"
    if not exe.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "aocs"], cwd=ROOT, check=True)
    return exe
