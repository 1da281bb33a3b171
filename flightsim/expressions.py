"""Safe time expressions for disturbances: parsed with :mod:`ast`, never ``eval``.

Allowed: numbers, the variable ``t`` (s), ``pi``, ``+ - * /``, unary minus, ``**`` with a constant
exponent, and the functions ``sin``, ``cos``, ``step(t0)`` (1 for t >= t0, else 0),
``window(t0, t1)`` (1 for t0 < t <= t1).
"""

from __future__ import annotations

import ast
import math
from collections.abc import Callable

Expr = Callable[[float], float]


class ExpressionError(ValueError):
    """An expression uses something outside the allowed set."""


_FUNCS1 = {"sin": math.sin, "cos": math.cos}


def _compile(node: ast.AST, src: str) -> Expr:
    if isinstance(node, ast.Expression):
        return _compile(node.body, src)
    if isinstance(node, ast.Constant) and isinstance(node.value, int | float) and not isinstance(node.value, bool):
        c = float(node.value)
        return lambda t: c
    if isinstance(node, ast.Name):
        if node.id == "t":
            return lambda t: t
        if node.id == "pi":
            return lambda t: math.pi
        raise ExpressionError(f"unknown name {node.id!r} in {src!r} (allowed: t, pi)")
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd):
        f = _compile(node.operand, src)
        return (lambda t: -f(t)) if isinstance(node.op, ast.USub) else f
    if isinstance(node, ast.BinOp):
        a, b = _compile(node.left, src), _compile(node.right, src)
        op = node.op
        if isinstance(op, ast.Add):
            return lambda t: a(t) + b(t)
        if isinstance(op, ast.Sub):
            return lambda t: a(t) - b(t)
        if isinstance(op, ast.Mult):
            return lambda t: a(t) * b(t)
        if isinstance(op, ast.Div):
            return lambda t: a(t) / b(t)
        if isinstance(op, ast.Pow):
            if not isinstance(node.right, ast.Constant):
                raise ExpressionError(f"'**' needs a constant exponent in {src!r}")
            return lambda t: a(t) ** b(t)
        raise ExpressionError(f"operator {type(op).__name__} not allowed in {src!r}")
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and not node.keywords:
        name, args = node.func.id, node.args
        if name in _FUNCS1 and len(args) == 1:
            fn, f = _FUNCS1[name], _compile(args[0], src)
            return lambda t: fn(f(t))
        if name == "step" and len(args) == 1:
            t0 = _compile(args[0], src)
            return lambda t: 1.0 if t >= t0(t) else 0.0
        if name == "window" and len(args) == 2:
            t0, t1 = _compile(args[0], src), _compile(args[1], src)
            return lambda t: 1.0 if t0(t) < t <= t1(t) else 0.0
        raise ExpressionError(f"function {name!r} with {len(args)} argument(s) not allowed in {src!r}")
    raise ExpressionError(f"{type(node).__name__} not allowed in {src!r}")


def parse_expression(src: str | float | int) -> Expr:
    """Compile ``src`` (a number or an expression string in t) to a function of t."""
    if isinstance(src, bool):
        raise ExpressionError(f"expected a number or an expression, got {src!r}")
    if isinstance(src, int | float):
        c = float(src)
        if not math.isfinite(c):
            raise ExpressionError(f"expected a finite number, got {src!r}")
        return lambda t: c
    if not isinstance(src, str):
        raise ExpressionError(f"expected a number or an expression string, got {type(src).__name__}")
    try:
        tree = ast.parse(src.strip(), mode="eval")
    except SyntaxError as e:
        raise ExpressionError(f"cannot parse {src!r}: {e.msg}") from None
    return _compile(tree, src)
