"""The wheel installs and its native module loads."""

import re

import aocs


def test_version_matches_the_crate():
    assert re.fullmatch(r"\d+\.\d+\.\d+", aocs.__version__)


def test_native_module_is_the_compiled_extension():
    import aocs._aocs as native

    assert native.__file__.endswith((".so", ".pyd"))
