"""Reading a diagram_run CSV with its units, for the plot scripts and tools.

diagram_run's header names each column and its unit, "VF [kt]" (a signal recorded as VF:kt)
or "VF [in/s]" (its declared unit); a header without a unit, "VF" (a CSV written by hand or
by another program), is read too, its values taken as they are. Units convert through the program's own table, docs/units.md (written by
`diagram_run --units --markdown` and checked by a test), so a script holds no factor of its own:

    run = run_csv.read("out/f111.csv")
    run.values("VF", "kt"), run.unit("PB"), run_csv.convert(1.0, "kip*ft", "lbf*in")
"""
import csv
import functools
import pathlib
import re
import sys

UNITS_TABLE = pathlib.Path(__file__).resolve().parents[1] / "docs" / "units.md"
BASES = ("in", "lbf", "s", "degR", "A")  # the internal units, as engine/core/units.h orders them


@functools.lru_cache(maxsize=None)
def _table():
    """unit name -> (factor to internal units, dimension as exponents of BASES)."""
    table = {}
    base = {name: (1.0, tuple(1.0 if b == name else 0.0 for b in BASES)) for name in BASES}
    for line in UNITS_TABLE.read_text().splitlines():
        m = re.fullmatch(r"\| `([^`]+)` \| (\S+) \| (.+) \|", line)
        if m:
            dimension = m.group(3)
            exponents = (0.0,) * len(BASES) if dimension == "dimensionless" else _parse(dimension, base)[1]
            table[m.group(1)] = (float(m.group(2)), exponents)
    return table


def _parse(text, table):
    """(factor, exponents) of a unit expression: names, '*', '/', '^' with a number, parentheses,
    '1' or '' for dimensionless (the grammar of engine/core/units.cpp)."""
    tokens = re.findall(r"[A-Za-z_][A-Za-z0-9_]*|-?\d+(?:\.\d*)?(?:[eE]-?\d+)?|\S", text)
    pos = 0

    def peek():
        return tokens[pos] if pos < len(tokens) else None

    def take():
        nonlocal pos
        pos += 1
        return tokens[pos - 1]

    def primary():
        token = take() if peek() is not None else None
        if token == "(":
            value = expr()
            if take() != ")":
                raise ValueError(f"unit '{text}': missing ')'")
            return value
        if token is not None and re.fullmatch(r"-?\d+(?:\.\d*)?(?:[eE]-?\d+)?", token) and float(token) == 1.0:
            return 1.0, (0.0,) * len(BASES)
        if token not in table:
            raise ValueError(f"unit '{text}': unknown unit '{token}' (the units: {UNITS_TABLE})")
        return table[token]

    def factor():
        f, e = primary()
        if peek() == "^":
            take()
            negative = peek() == "("
            if negative:
                take()
            power = float(take())
            if negative and take() != ")":
                raise ValueError(f"unit '{text}': missing ')' after the exponent")
            f, e = f ** power, tuple(x * power for x in e)
        return f, e

    def expr():
        f, e = factor()
        while peek() in ("*", "/"):
            op = take()
            g, d = factor()
            f, e = (f * g, tuple(a + b for a, b in zip(e, d))) if op == "*" else (
                f / g, tuple(a - b for a, b in zip(e, d)))
        return f, e

    if text.strip() in ("", "1", "-"):
        return 1.0, (0.0,) * len(BASES)
    value = expr()
    if pos != len(tokens):
        raise ValueError(f"unit '{text}': unexpected '{''.join(tokens[pos:])}'")
    return value


def unit(text):
    """(factor to internal units, exponents of BASES) of a unit expression."""
    return _parse(text, _table())


def convert(value, from_unit, to_unit):
    """`value` (a number or a list) in `from_unit`, in `to_unit`; ValueError if their dimensions differ."""
    f, e = unit(from_unit)
    g, d = unit(to_unit)
    if any(abs(a - b) > 1e-9 for a, b in zip(e, d)):
        raise ValueError(f"cannot convert {from_unit} to {to_unit}: they are of different dimensions")
    if isinstance(value, (int, float)):
        return value * f / g
    return [v * f / g for v in value]


def split_header(cell):
    """'VF [kt]' -> ('VF', 'kt'); 'VF' (a header without units) -> ('VF', None)."""
    m = re.fullmatch(r"\s*(.*?)\s*\[(.*)\]\s*", cell)
    return (m.group(1), m.group(2)) if m else (cell.strip(), None)


class RunCsv:
    def __init__(self, path):
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = [split_header(cell) for cell in next(reader)]
            rows = [list(map(float, r)) for r in reader if r]
        self.names = [name for name, _ in header]
        self.units = {name: u for name, u in header}
        self.columns = {name: [r[i] for r in rows] for i, name in enumerate(self.names)}
        self._warned = set()

    def __contains__(self, name):
        return name in self.columns

    def unit(self, name):
        """The column's unit as its header gives it; None for a header without one."""
        return self.units[name]

    def values(self, name, in_unit=None):
        """The column, converted to `in_unit` if given. A column whose header gives no unit
        (a CSV written by hand or by another program) is returned as it is, with a warning on
        stderr, once per column, that it is taken to be in `in_unit` already."""
        values = self.columns[name]
        if in_unit is None:
            return list(values)
        if self.units[name] is None:
            if name not in self._warned:
                self._warned.add(name)
                print(f"run_csv: the header gives no unit for {name}; its values are taken as {in_unit}",
                      file=sys.stderr)
            return list(values)
        return convert(values, self.units[name], in_unit)


def read(path):
    return RunCsv(path)
