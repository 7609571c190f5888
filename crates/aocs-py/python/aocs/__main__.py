"""The ``aocs`` command line from Python: ``python -m aocs`` and the ``aocs`` console
script of the wheel (``[project.scripts]`` in pyproject.toml).

Both call :func:`aocs.cli_main`, the command line compiled into the extension: the same
clap parser and runner as the Rust ``aocs`` binary, so the wheel carries no second
binary and the two cannot differ in options, help text or exit codes.
"""

import signal
import sys

from aocs._aocs import cli_main


def main() -> int:
    """Runs ``aocs`` on ``sys.argv`` and returns its exit code."""
    # Ctrl-C as for the binary: the runner's own handler finishes the MCAP file and the
    # summary and the command exits 130, rather than a KeyboardInterrupt after the run.
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    return cli_main(["aocs", *sys.argv[1:]])


if __name__ == "__main__":
    sys.exit(main())
