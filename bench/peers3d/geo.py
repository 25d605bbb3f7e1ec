"""Reading the .geo (CSG) files: our own reading of the format, for the
OpenCASCADE rebuild (peers3d.occ), and the file as Netgen 6.2 reads it.
The format is runtime/csg/README / examples/csg/README.md's: solid, tlo,
and/or/not, the primitives there, flags -maxh -bc -col -transparent."""

import ast
import operator
import re
from pathlib import Path

_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
        ast.USub: operator.neg, ast.UAdd: operator.pos}


def arith(text):
    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.operand))
        raise ValueError(f"not a number: {text!r}")
    return ev(ast.parse(text.strip(), mode="eval"))


TOKEN = re.compile(r"\s*(?:(#[^\n]*)|([A-Za-z_][A-Za-z_0-9]*|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(-[A-Za-z_]+(?:=\[[^\]]*\]|=[^\s;]+)?)|(\()|(\))|(;)|(=)|(\S))")


def read_geo(path):
    """{'solids': {name: tree}, 'flags': {name: {flag: value}}, 'tlos': [(name, flags)]}.
    tree: ('prim', kind, [numbers]) | ('and'|'or', a, b) | ('not', a) | ('ref', name)."""
    text = Path(path).read_text()
    toks, i = [], 0
    while i < len(text):
        m = TOKEN.match(text, i)
        if not m or m.end() == i:
            break
        i = m.end()
        comment, word, flag, lp, rp, semi, eq, other = m.groups()
        if comment:
            continue
        toks.append(word or flag or lp or rp or semi or eq or other)
    toks = [t for t in toks if t is not None]
    pos = 0
    solids, flags, tlos = {}, {}, []

    def peek():
        return toks[pos] if pos < len(toks) else None

    def take(expect=None):
        nonlocal pos
        t = toks[pos]
        if expect and t != expect:
            raise ValueError(f"{path}: expected {expect!r}, got {t!r}")
        pos += 1
        return t

    def args():
        # raw text between the parentheses: numbers separated by , and ;
        nonlocal pos
        depth, parts = 1, []
        take("(")
        while depth:
            t = take()
            depth += (t == "(") - (t == ")")
            if depth:
                parts.append(t)
        raw = " ".join(parts)
        return [arith(x) for x in re.split(r"[,;]", raw) if x.strip()]

    def factor():
        t = peek()
        if t == "not":
            take()
            return ("not", factor())
        if t == "(":
            take()
            e = expr()
            take(")")
            return e
        name = take()
        if peek() == "(":
            return ("prim", name, args())
        return ("ref", name)

    def term():
        e = factor()
        while peek() == "and":
            take()
            e = ("and", e, factor())
        return e

    def expr():
        e = term()
        while peek() == "or":
            take()
            e = ("or", e, term())
        return e

    def read_flags():
        f = {}
        while peek() and peek().startswith("-") and len(peek()) > 1 and peek()[1].isalpha():
            k, _, v = take()[1:].partition("=")
            f[k] = v
        return f

    if peek() == "algebraic3d":
        take()
    while peek():
        kw = take()
        if kw == "solid":
            name = take()
            take("=")
            solids[name] = expr()
            flags[name] = read_flags()
            take(";")
        elif kw == "tlo":
            name = take()
            tlos.append((name, read_flags()))
            take(";")
        else:
            raise ValueError(f"{path}: unexpected {kw!r}")
    return {"solids": solids, "flags": flags, "tlos": tlos}


def numbers_of(tree, acc):
    if tree[0] == "prim":
        acc.extend(abs(x) for x in tree[2])
    else:
        for sub in tree[1:]:
            if isinstance(sub, tuple):
                numbers_of(sub, acc)
    return acc


def netgen_file(path, tmp):
    """The file as Netgen 6.2 reads it: the paper's `plain` spelled `plane`, and
    arithmetic in primitive arguments (`-2*2`, which Netgen's parser rejects
    with "token ';' expected") replaced by its value. Nothing else changes."""
    text = Path(path).read_text()

    def evaluate(m):
        parts = re.split(r"([,;])", m.group(1))
        return "(" + "".join(p if p in ",;" else f" {arith(p):.17g}" for p in parts) + ")"
    fixed_text = re.sub(r"\bplain\b", "plane", text)
    fixed_text = re.sub(r"\(([-+*/.\deE\s,;]*[*/][-+*/.\deE\s,;()]*)\)", evaluate, fixed_text)
    if fixed_text == text:
        return str(path)
    fixed = Path(tmp) / ("netgen_" + Path(path).name)
    fixed.write_text(fixed_text)
    return str(fixed)
