"""Attitude and orbit control: flight software, simulation plant and scenario runner.

The engine is Rust (the ``aocs-fsw`` and ``aocs-plant`` crates); this package is its
Python face, built with pyo3 and maturin.
"""

from aocs._aocs import __version__

__all__ = ["__version__"]
