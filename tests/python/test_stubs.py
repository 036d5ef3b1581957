"""python/fieldstar.pyi matches the module: the same functions, classes, methods and properties,
and for each function the same arguments (names, order, kinds, defaults), read from the stub's
syntax tree and from the signature line pybind11 writes at the head of each docstring."""

import ast
import json
import os

import pytest

from conftest import ROOT

STUB = os.path.join(ROOT, "python", "fieldstar.pyi")


def stub_tree():
    with open(STUB) as f:
        return ast.parse(f.read())


def arguments(args):
    """[(name, kind, default)] of an ast.arguments; 'self' left out, **kwargs by kind only."""
    out = []
    positional = args.posonlyargs + args.args
    defaults = [None] * (len(positional) - len(args.defaults)) + list(args.defaults)
    for a, d in zip(positional, defaults):
        out.append((a.arg, "positional", None if d is None else ast.literal_eval(d)))
    for a, d in zip(args.kwonlyargs, args.kw_defaults):
        out.append((a.arg, "keyword", None if d is None else ast.literal_eval(d)))
    if args.vararg:
        out.append(("*", "varargs", None))
    if args.kwarg:
        out.append(("**", "kwargs", None))
    return [x for x in out if x[0] != "self"]


def module_arguments(function):
    """The arguments of a pybind11 function from its docstring's first line."""
    line = function.__doc__.splitlines()[0]
    name, rest = line.split("(", 1)
    params = rest.rsplit(") ->", 1)[0]
    tree = ast.parse("def f(%s): pass" % params)
    return arguments(tree.body[0].args)


def is_setter(node):
    return any(isinstance(d, ast.Attribute) and d.attr == "setter" for d in node.decorator_list)


def stub_functions(body):
    """The functions of a stub body by name (a property's setter left out: its getter stands)."""
    return {n.name: n for n in body if isinstance(n, ast.FunctionDef) and not is_setter(n)}


def is_property(node):
    return any(isinstance(d, ast.Name) and d.id == "property" for d in node.decorator_list)


def test_the_module_functions_are_the_stubs(fs):
    tree = stub_tree()
    stubbed = stub_functions(tree.body)
    module = {n for n in dir(fs) if callable(getattr(fs, n)) and not isinstance(getattr(fs, n), type)
              and not n.startswith("__")}
    assert set(stubbed) == module
    for name, node in stubbed.items():
        assert module_arguments(getattr(fs, name)) == arguments(node.args), name
        assert getattr(fs, name).__doc__.count("\n") >= 1 and ast.get_docstring(node), name


def test_the_module_classes_are_the_stubs(fs):
    tree = stub_tree()
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    module = {n for n in dir(fs) if isinstance(getattr(fs, n), type)}
    assert set(classes) == module
    for name, node in classes.items():
        cls = getattr(fs, name)
        assert cls.__doc__ and ast.get_docstring(node), name
        members = stub_functions(node.body)
        # Its own members: the public ones and the dunders the stub declares (pybind11's
        # __init__ when the class has a constructor; Result is made by plan() only).
        declared = ("__init__", "__getattr__", "__dir__")
        own = {n for n, v in vars(cls).items() if not n.startswith("_") or
               (n in declared and type(v).__name__ == "instancemethod")}
        assert set(members) == own, name
        for member, fn in members.items():
            value = vars(cls)[member]
            if is_property(fn):
                assert isinstance(value, property), (name, member)
                assert value.__doc__, (name, member)
            else:
                assert module_arguments(value) == arguments(fn.args), (name, member)
                assert ast.get_docstring(fn) and value.__doc__, (name, member)


def annotated(node):
    return {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}


def test_the_result_stub_names_every_json_field(fs):
    """A field the run JSON gains must be added to the stub (the attribute exists at once)."""
    node = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == "Result")
    declared = annotated(node) | {f.name for f in stub_functions(node.body).values() if is_property(f)}
    for run in (fs.plan_scenario("case2"), fs.plan_map(os.path.join(ROOT, "assets", "maps", "arena.map"), (1, 7), (47, 46))):
        assert set(json.loads(run.to_json())) <= declared


def test_the_simulation_stub_names_every_json_field(fs):
    node = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == "Simulation")
    declared = annotated(node) | {f.name for f in stub_functions(node.body).values() if is_property(f)}
    assert set(json.loads(fs.simulate("moving_door").to_json())) <= declared | {"trajectory"}
