"""The type stubs (aocs/__init__.pyi) describe the native module as built: every public
name, every method and property, and the parameter names of every signature; and every
public object has a docstring."""

import ast
import inspect
import pathlib

import pytest

import aocs
import aocs._aocs as native

STUB = pathlib.Path(aocs.__file__).with_name("__init__.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def stub_classes():
    """name -> {member: ast node}, stub base classes' members included."""
    classes = {}
    for node in stub_tree().body:
        if isinstance(node, ast.ClassDef):
            members = {}
            for base in node.bases:
                if isinstance(base, ast.Name) and base.id in classes:
                    members.update(classes[base.id])
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members[item.name] = item
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members[item.target.id] = item
            classes[node.name] = members
    return classes


def stub_names():
    names = set()
    for node in stub_tree().body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return names


def stub_parameters(fn):
    args = fn.args
    names = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs]
    return [n for n in names if n != "self"]


def runtime_parameters(obj):
    return [p for p in inspect.signature(obj).parameters if p != "self"]


NATIVE_CLASSES = [
    obj
    for name, obj in vars(native).items()
    if isinstance(obj, type) and not issubclass(obj, BaseException) and name in aocs.__all__
]
NATIVE_FUNCTIONS = [obj for name, obj in vars(native).items() if callable(obj) and not isinstance(obj, type)]


def test_every_public_name_is_in_the_stub():
    missing = set(aocs.__all__) - stub_names()
    assert not missing, missing


@pytest.mark.parametrize("cls", NATIVE_CLASSES, ids=lambda c: c.__name__)
def test_class_members_match_the_stub(cls):
    stub = stub_classes()[cls.__name__]
    runtime = {m for m in dir(cls) if not m.startswith("_")}
    assert runtime == {m for m in stub if not m.startswith("_")}
    for name in runtime:
        member = inspect.getattr_static(cls, name)
        if isinstance(stub[name], ast.FunctionDef) and callable(member) and not isinstance(member, property):
            decorators = [d.id for d in stub[name].decorator_list if isinstance(d, ast.Name)]
            if "property" not in decorators:
                assert runtime_parameters(getattr(cls, name)) == stub_parameters(stub[name]), name
    if "__init__" in stub:
        assert runtime_parameters(cls) == stub_parameters(stub["__init__"])


@pytest.mark.parametrize("fn", NATIVE_FUNCTIONS, ids=lambda f: f.__name__)
def test_function_signatures_match_the_stub(fn):
    stub = {n.name: n for n in stub_tree().body if isinstance(n, ast.FunctionDef)}
    assert runtime_parameters(fn) == stub_parameters(stub[fn.__name__])


def test_config_error_attributes_are_in_the_stub():
    assert {"parameter", "problem"} <= set(stub_classes()["ConfigError"])
    assert issubclass(aocs.ConfigError, ValueError)


@pytest.mark.parametrize("name", [n for n in aocs.__all__ if n != "__version__"])
def test_public_objects_have_docstrings(name):
    obj = getattr(aocs, name)
    assert (obj.__doc__ or "").strip(), name
    if isinstance(obj, type) and not issubclass(obj, BaseException):
        for member in (m for m in dir(obj) if not m.startswith("_")):
            assert (inspect.getattr_static(obj, member).__doc__ or "").strip(), f"{name}.{member}"


def test_py_typed_marker_ships():
    assert STUB.with_name("py.typed").exists()
