#!/usr/bin/python3
"""cellml_independent_check.py DUMP_BINARY MODEL DT FILE.cellml: an independent reading of a
CellML file (lxml, its own resolution of connections and its own MathML evaluator, sharing no
code with src/cell) evaluates every rate at the state that DUMP_BINARY prints (a shipped model's
cell mid action potential, t = 1 ms, no stimulus) and compares them with the generated reference
rhs. Connected variables must share their units (true of the shipped files). Exit 1 on a
difference beyond 1e-11 relative (of the rate's scale), 0 otherwise."""
import math
import subprocess
import sys

from lxml import etree

CELLML = "http://www.cellml.org/cellml/1.0#"
MATHML = "http://www.w3.org/1998/Math/MathML"


def local(e):
    return etree.QName(e).localname


def children(e):
    return [k for k in e if isinstance(k.tag, str)]  # no comments


def main():
    binary, model, dt, path = sys.argv[1:5]
    out = subprocess.run([binary, model, dt], check=True, capture_output=True, text=True).stdout.split("\n")
    names, state, kernel_rates = out[0].split(), [float(x) for x in out[1].split()], [float(x) for x in out[2].split()]
    root = etree.parse(path).getroot()
    variables, equations, rates = {}, {}, {}
    for comp in root.iter("{%s}component" % CELLML):
        c = comp.get("name")
        for v in comp.iter("{%s}variable" % CELLML):
            variables[(c, v.get("name"))] = v
        for math_el in comp.iter("{%s}math" % MATHML):
            for eq in children(math_el):
                _, lhs, rhs = children(eq)
                if local(lhs) == "ci":
                    equations[(c, lhs.text.strip())] = (c, rhs)
                else:  # diff(bvar, ci)
                    rates[(c, children(lhs)[2].text.strip())] = (c, rhs)
    # Connected sets; the source of each is the member that is not an 'in' on any interface.
    parent = {k: k for k in variables}

    def find(k):
        while parent[k] != k:
            k = parent[k]
        return k

    for conn in root.iter("{%s}connection" % CELLML):
        mc = conn.find("{%s}map_components" % CELLML)
        c1, c2 = mc.get("component_1"), mc.get("component_2")
        for mv in conn.iter("{%s}map_variables" % CELLML):
            a, b = (c1, mv.get("variable_1")), (c2, mv.get("variable_2"))
            if variables[a].get("units") != variables[b].get("units"):
                sys.exit("connected variables of different units: not handled by this check")
            parent[find(a)] = find(b)
    members = {}
    for k in variables:
        members.setdefault(find(k), []).append(k)
    source = {}
    for group in members.values():
        outs = [k for k in group if "in" not in (variables[k].get("public_interface"), variables[k].get("private_interface"))]
        for k in group:
            source[k] = outs[0] if len(outs) == 1 else None
    state_value = {tuple(n.split("/")): x for n, x in zip(names, state)}
    cache = {}

    def value(c, name, t):
        k = source[(c, name)]
        if k in state_value:
            return state_value[k]
        if k in cache:
            return cache[k]
        if k in equations:
            comp, expr = equations[k]
            v = evaluate(expr, comp, t)
        elif variables[k].get("initial_value") is not None:
            v = float(variables[k].get("initial_value"))
        else:
            v = t  # the time
        cache[k] = v
        return v

    def evaluate(e, c, t):
        tag = local(e)
        if tag == "ci":
            return value(c, e.text.strip(), t)
        if tag == "cn":
            if e.get("type") == "e-notation":
                return float(e.text) * 10 ** float(children(e)[0].tail)
            return float(e.text)
        if tag == "pi":
            return math.pi
        if tag == "exponentiale":
            return math.e
        if tag in ("true", "false"):
            return 1.0 if tag == "true" else 0.0
        if tag == "piecewise":
            for piece in children(e):
                parts = children(piece)
                if local(piece) == "piece" and evaluate(parts[1], c, t):
                    return evaluate(parts[0], c, t)
                if local(piece) == "otherwise":
                    return evaluate(parts[0], c, t)
            return math.nan
        kids = children(e)
        op, args = local(kids[0]), [a for a in kids[1:] if local(a) not in ("degree", "logbase")]
        x = [evaluate(a, c, t) for a in args]
        simple = {"plus": lambda: sum(x), "times": lambda: math.prod(x), "divide": lambda: x[0] / x[1],
                  "minus": lambda: -x[0] if len(x) == 1 else x[0] - x[1], "power": lambda: x[0] ** x[1],
                  "exp": lambda: math.exp(x[0]), "ln": lambda: math.log(x[0]), "log": lambda: math.log10(x[0]),
                  "abs": lambda: abs(x[0]), "root": lambda: math.sqrt(x[0]), "floor": lambda: math.floor(x[0]),
                  "ceiling": lambda: math.ceil(x[0]), "lt": lambda: x[0] < x[1], "leq": lambda: x[0] <= x[1],
                  "gt": lambda: x[0] > x[1], "geq": lambda: x[0] >= x[1], "eq": lambda: x[0] == x[1],
                  "neq": lambda: x[0] != x[1], "and": lambda: all(x), "or": lambda: any(x), "not": lambda: not x[0]}
        if op not in simple:
            sys.exit("operator %s not handled by this check" % op)
        return float(simple[op]())

    worst = 0.0
    for name, kernel_rate in zip(names, kernel_rates):
        comp, expr = rates[tuple(name.split("/"))]
        cache.clear()
        r = evaluate(expr, comp, 1.0)
        scale = max(abs(r), abs(kernel_rate), 1e-300)
        worst = max(worst, abs(r - kernel_rate) / scale)
        if abs(r - kernel_rate) > 1e-11 * scale + 1e-13:
            print("%s: %s: independent %.17g, generated %.17g" % (model, name, r, kernel_rate))
            return 1
    print("%s: %d rates at t = 1 ms agree, largest relative difference %.2g" % (model, len(names), worst))
    return 0


if __name__ == "__main__":
    sys.exit(main())
