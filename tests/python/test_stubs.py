"""The type stub python/agrimot/_agrimot.pyi declares what the extension defines, and nothing else:
every public name of agrimot._agrimot, and for each class every public method and property."""

import ast
import pathlib

import agrimot
from agrimot import _agrimot

STUB = pathlib.Path(agrimot.__file__).with_name("_agrimot.pyi")


def stub_names():
    """{top-level name: set of member names (empty for functions and constants)}."""
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    names = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            names[node.name] = set()
        elif isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
            names[node.name] = members
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = set()
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                if isinstance(target, ast.Name):
                    names[target.id] = set()
    return names


def public(names):
    return {n for n in names if not n.startswith("_") or n == "__version__"}


def test_the_package_installs_its_stub_and_marker():
    assert STUB.is_file()
    assert STUB.with_name("py.typed").is_file()


def test_every_public_name_of_the_extension_is_declared_and_no_other():
    declared = public(stub_names())
    defined = public(dir(_agrimot))
    assert declared == defined


def test_every_public_member_of_each_class_is_declared():
    for name, members in stub_names().items():
        runtime = getattr(_agrimot, name, None)
        if not isinstance(runtime, type) or issubclass(runtime, BaseException):
            continue
        defined = {m for m in vars(runtime) if not m.startswith("_")}
        assert public(members) == defined, name


def test_the_package_exports_what_the_extension_defines():
    assert set(agrimot.__all__) == public(dir(_agrimot))
