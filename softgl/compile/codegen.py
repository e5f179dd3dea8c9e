"""Python source of one numba kernel from a traced shader graph.

Scheduling. Every live node gets a *level*: inputs are level 0, an operation takes the
largest level of its operands, and a derivative (a "dfdx_fine", "dfdy_coarse", ... node)
is one level above ``p`` (it needs ``p`` on all four fragments of the quad). Level L's
operations form one straight-line scalar function ``_pL`` (compiled once, called for
the four fragments of the quad in turn); between levels the kernel takes the
derivatives as in-quad differences, per fragment, with the taps of
softgl.glsl.derivatives.DIFFERENCES (fine: along the fragment's row or column; coarse:
f1 - f0 and f2 - f0 for all four). A shader without derivatives or texture() is a
single level.

The kernel ``kernel(lo, hi, ...)`` shades quad records lo..hi-1 (it is nogil;
compiler.run_chunks spreads chunks over threads); per record it evaluates the four
fragments' perspective-correct weights, depth and varyings with the scalar functions of
softgl.raster.fragments (fragment_weights, interpolated: the one interpolation rule, float64
then rounded to float32), runs the levels, and writes the colour and window depth of the four fragments. Masked lookups
(``texture_where``) are real branches: ``if mask: lookup else: fill``. Lookups are calls
of functions compiled per sampler state (softgl.compile.lookups).
"""
from __future__ import annotations

import functools
import hashlib
from pathlib import Path

from ..glsl.derivatives import DIFFERENCES
from ..raster import fragments

#: derivative node op -> (minuend, subtrahend) fragments of each of the quad's four
_DERIVS = {f"dfd{axis}_{precision}": taps for (axis, precision), taps in DIFFERENCES.items()}

_INFIX = {"add": "+", "sub": "-", "mul": "*", "div": "/", "lt": "<", "le": "<=", "gt": ">",
          "ge": ">=", "eq": "==", "ne": "!=", "xor": "!="}
_CALL = {"sqrt": "np.sqrt", "exp": "np.exp", "exp2": "np.exp2", "log": "np.log", "log2": "np.log2",
         "sin": "np.sin", "cos": "np.cos", "tan": "np.tan", "asin": "np.arcsin", "acos": "np.arccos",
         "atan": "np.arctan", "atan2": "np.arctan2", "floor": "np.floor", "ceil": "np.ceil",
         "sign": "np.sign", "abs": "np.abs", "min": "np.minimum", "max": "np.maximum",
         "npow": "np.power", "trunc": "np.trunc", "rint": "np.rint", "sinh": "np.sinh",
         "cosh": "np.cosh", "tanh": "np.tanh", "asinh": "np.arcsinh", "acosh": "np.arccosh",
         "atanh": "np.arctanh"}
_TYPE = {"f4": "np.float32", "f8": "np.float64"}


def _deps(node) -> list[int]:
    op, args, _ = node
    if op in ("const", "param", "in"):
        return []
    if op == "texc":
        return [args[0]]
    if op == "tex":
        slot, dim, kind, coords, extra, mask, fill = args
        return list(coords) + list(extra) + ([mask] if mask >= 0 else [])
    return list(args)


class _Schedule:
    """The live nodes of a graph in order, each with its level and kind ("in", "deriv",
    "op"); the operations of each level; the values that must leave their level."""

    def __init__(self, nodes: list, outputs: list[int]):
        live, stack = set(), list(outputs)
        while stack:
            i = stack.pop()
            if i not in live:
                live.add(i)
                stack.extend(_deps(nodes[i]))
        self.order = order = sorted(live)
        self.level = level = {}
        for i in order:
            d = _deps(nodes[i])
            level[i] = level[d[0]] + 1 if nodes[i][0] in _DERIVS else max((level[a] for a in d), default=0)
        self.kind = kind = {i: ("in" if nodes[i][0] == "in" else "deriv" if nodes[i][0] in _DERIVS else "op")
                            for i in order}
        self.top = max(level.values(), default=0)
        self.phases = [[i for i in order if kind[i] == "op" and level[i] == L] for L in range(self.top + 1)]
        self.needed_later = set(outputs)
        for i in order:
            for a in _deps(nodes[i]):
                if kind[i] == "deriv" or level[a] < level[i] or kind[i] != "op":
                    self.needed_later.add(a)

    def name(self, i) -> str:
        return f"d{i}" if self.kind[i] == "deriv" else f"v{i}"


class _Module:
    """Module-level lines of the generated source: constants, fills, lookup functions."""

    def __init__(self, nodes):
        self.nodes, self.lines, self.consts = nodes, [], {}

    def const(self, i) -> str:
        if i not in self.consts:
            _, args, dt = self.nodes[i]
            if dt == "b":
                self.consts[i] = "True" if args[0] else "False"
            else:
                self.consts[i] = f"K{i}"
                self.lines.append(f"K{i} = {_TYPE[dt]}(float({args[0]!r}))")
        return self.consts[i]


def _operation(nodes, i, sched: _Schedule, mod: _Module, sampling: bool, used_lookups: set) -> list[str]:
    """The scalar statements of operation node ``i`` in a level function."""
    op, args, dt = nodes[i]
    name, v = sched.name, f"v{i}"
    if op == "const":
        return [f"    {v} = {mod.const(i)}"]
    if op == "param":
        return [f"    {v} = p{dt[1]}[{args[0]}]"]
    if op == "cast":
        a, src_dt = name(args[0]), nodes[args[0]][2]
        if dt == "b":
            return [f"    {v} = {a} != 0"]
        if src_dt == "b":
            return [f"    {v} = {_TYPE[dt]}(1.0) if {a} else {_TYPE[dt]}(0.0)"]
        return [f"    {v} = {_TYPE[dt]}({a})"]
    if op in _INFIX:
        return [f"    {v} = {name(args[0])} {_INFIX[op]} {name(args[1])}"]
    if op in _CALL:
        return [f"    {v} = {_CALL[op]}({', '.join(name(a) for a in args)})"]
    if op == "neg":
        return [f"    {v} = -{name(args[0])}"]
    if op in ("and", "or"):
        return [f"    {v} = {name(args[0])} {op} {name(args[1])}"]
    if op == "not":
        return [f"    {v} = not {name(args[0])}"]
    if op == "select":
        c, a, b = args
        return [f"    {v} = {name(a)} if {name(c)} else {name(b)}"]
    if op == "texc":
        return [f"    {v} = t{args[0]}_{args[1]}"]
    if op == "tex":
        slot, dim, tkind, coords, extra, mask, fill = args
        fn = ("cube" if dim == 3 else "tex2d") + ("_grad" if tkind == "grad" else "_lod")
        if sampling:
            used_lookups.add((slot, fn))
            call = f"L{slot}_{fn}(T{slot}, " + ", ".join(name(a) for a in list(coords) + list(extra)) + ")"
        else:
            call = "HALF, HALF, HALF, ONE"
        outs = ", ".join(f"t{i}_{c}" for c in range(4))
        if mask < 0:
            return [f"    {outs} = {call}", f"    n{slot} += 1"]
        mod.lines.append(f"F{i} = np.float32(float({fill!r}))")
        return [f"    if {name(mask)}:", f"        {outs} = {call}", f"        n{slot} += 1",
                "    else:", f"        {' = '.join(f't{i}_{c}' for c in range(4))} = F{i}"]
    raise NotImplementedError(op)


def _level_function(nodes, L: int, body_nodes: list, sched: _Schedule, mod: _Module,
                    sampling: bool, used_lookups: set):
    """Source of ``_pL`` (level L's operations, one fragment) and its signature
    (external inputs, exports, sampler slots, sampler argument names)."""
    inside = set(body_nodes)
    ext = sorted({a for i in body_nodes for a in _deps(nodes[i]) if a not in inside})
    exports = [i for i in body_nodes if i in sched.needed_later]
    slots = sorted({nodes[i][1][0] for i in body_nodes if nodes[i][0] == "tex"})
    sargs = [f"T{k}" for k in slots]
    params = [sched.name(a) for a in ext] + ["p4", "p8"] + sargs
    # arguments travel in tuples of <= 20: CPython compiles a call with more than 30
    # arguments as f(*args), which numba cannot inline
    groups = [params[i:i + 20] for i in range(0, len(params), 20)]
    src = ["@njit", f"def _p{L}({', '.join(f'g{n}' for n in range(len(groups)))}):"]
    src += [f"    {', '.join(grp)}, = g{n}" for n, grp in enumerate(groups)]
    src += [f"    n{k} = 0" for k in slots]
    for i in body_nodes:
        src += _operation(nodes, i, sched, mod, sampling, used_lookups)
    rets = [f"v{i}" for i in exports] + [f"n{k}" for k in slots]
    src.append(f"    return ({', '.join(rets)}{',' if len(rets) == 1 else ''})")
    return "\n".join(src), (ext, exports, slots, sargs)


def _fragment_inputs(nodes, ins: list, value) -> list[str]:
    """Per fragment j: the shader inputs from the interpolation rule of softgl.raster.fragments."""
    lines = []
    for i in ins:
        what = nodes[i][1][0]
        if what[0] == "smooth":
            lines.append(f"            {value(i)} = interpolated(p0, p1, p2, smooth, i0, i1, i2, {what[1]})")
        elif what[0] == "flat":
            lines.append(f"            {value(i)} = flat[pv, {what[1]}]")
        elif what[0] == "fc":
            expr = ("x + 0.5", "y + 0.5", "z", "oow")[what[1]]
            lines.append(f"            {value(i)} = np.float32({expr})")
        elif what[0] == "front":
            lines.append(f"            {value(i)} = 1.0 if front[t] else 0.0")
    return lines


def _kernel(nodes, outputs, sched: _Schedule, phase_sig: list, n_samplers: int, n_params) -> list[str]:
    """Source lines of ``kernel(lo, hi, ...)``: per quad record, interpolation, the levels
    with the derivatives between them, and the colour and depth writes."""
    ins = [i for i in sched.order if sched.kind[i] == "in"]
    derivs = [i for i in sched.order if sched.kind[i] == "deriv"]
    args = (["qx", "qy", "qtri", "vert", "edge", "area2", "zs", "inv_w", "front", "smooth", "flat",
             "prov", "P4", "P8"] + [f"T{k}" for k in range(n_samplers)] + ["color", "zout", "counts"])
    # Per quad, values that cross a level (inputs, derivatives and exports) live in
    # ``val[fragment, slot]`` as float64 (exact for float32 and bool), so the per-fragment
    # code is a loop, not four copies: numba's type inference time grows with the number
    # of variables.
    slot_of = {i: m for m, i in enumerate(ins + derivs + [i for sig in phase_sig if sig for i in sig[1]])}

    def value(i):
        return f"val[j, {slot_of[i]}]"

    def read(i):
        dt = nodes[i][2]
        return f"({value(i)} != 0)" if dt == "b" else value(i) if dt == "f8" else f"np.float32({value(i)})"

    # uniforms travel as tuples of scalars: an array argument would be reference-counted per call
    k = ["@njit", f"def kernel(lo, hi, {', '.join(args)}):",
         f"    p4 = ({''.join(f'P4[{i}], ' for i in range(n_params[0]))})",
         f"    p8 = ({''.join(f'P8[{i}], ' for i in range(n_params[1]))})",
         f"    val = np.empty((4, {max(len(slot_of), 1)}), np.float64)",
         "    for r in range(lo, hi):",
         "        t = qtri[r]",
         "        w0, w1, w2 = triangle_weights(inv_w, area2, t)",
         "        i0, i1, i2 = vert[t, 0], vert[t, 1], vert[t, 2]",
         "        pv = prov[t]",
         "        for j in range(4):",
         "            x = qx[r] + (j & 1)",
         "            y = qy[r] + (j >> 1)",
         "            p0, p1, p2, oow, z = fragment_weights(edge, zs, t, x, y, w0, w1, w2)",
         "            zout[4 * r + j] = np.float32(z)"]
    k += _fragment_inputs(nodes, ins, value)
    for L, sig in enumerate(phase_sig):
        for i in derivs:                           # derivatives this level needs, per fragment
            if sched.level[i] == L:
                m, out = slot_of[_deps(nodes[i])[0]], slot_of[i]
                for j, (a, b) in enumerate(zip(*_DERIVS[nodes[i][0]])):
                    k.append(f"        val[{j}, {out}] = np.float32(val[{a}, {m}]) - np.float32(val[{b}, {m}])")
        if sig is None:
            continue
        ext, exports, slots, sargs = sig
        call_args = [read(a) for a in ext] + ["p4", "p8"] + sargs
        groups = [call_args[i:i + 20] for i in range(0, len(call_args), 20)]
        k += ["        for j in range(4):",
              f"            res = _p{L}(" + ", ".join(f"({', '.join(grp)},)" for grp in groups) + ")"]
        k += [f"            val[j, {slot_of[i]}] = res[{q}]" for q, i in enumerate(exports)]
        k += [f"            counts[r, {s}] += res[{len(exports) + q}]" for q, s in enumerate(slots)]
    k.append("        for j in range(4):")
    k += [f"            color[4 * r + j, {c}] = {read(o)}" for c, o in enumerate(outputs)]
    return k


def _lookup_lines(used_lookups: set, sampler_states: list) -> list[str]:
    """One lookup function per (sampler slot, texture function) the shader calls."""
    lines = []
    for slot, fn in sorted(used_lookups):
        lines.append(f"L{slot}_{fn} = lookup_function({fn!r}, {sampler_states[slot]!r})")
    return lines


@functools.lru_cache(maxsize=1)
def _interpolation_key() -> str:
    """Hash of softgl.raster.fragments, whose functions the kernel calls: numba's cache
    sees only the generated file, so the source names what it inlines."""
    return hashlib.sha256(Path(fragments.__file__).read_bytes()).hexdigest()[:16]


def generate(nodes: list, outputs: list[int], sampler_states: list, n_params=(0, 0),
             sampling: bool = True) -> tuple[str, dict]:
    """Source of a module defining ``kernel`` (see the module docstring), and a summary.

    ``sampler_states``: per sampler slot, its state (lookups.slot_spec).
    Each (slot, texture function) used becomes a call of a lookup compiled for that state
    (softgl.compile.lookups: filters, wrap modes, LOD clamps and anisotropy are constants
    there); texel data stays a runtime argument, as pointers. ``n_params``: how many
    float32 and float64 parameters the graph has. ``sampling=False`` replaces every
    lookup by the constant (0.5, 0.5, 0.5, 1) -- a profile of what the rest of the shader
    costs (benchmarks/bench_compile.py), not an image.

    Steps: schedule the live nodes into levels (_Schedule), write one scalar function per
    level (_level_function), the kernel around them (_kernel), then the module.
    """
    sched = _Schedule(nodes, outputs)
    mod = _Module(nodes)
    phase_src, phase_sig, used_lookups = [], [], set()
    for L, body_nodes in enumerate(sched.phases):
        if not body_nodes:
            phase_sig.append(None)
            continue
        src, sig = _level_function(nodes, L, body_nodes, sched, mod, sampling, used_lookups)
        phase_src.append(src)
        phase_sig.append(sig)
    mod.lines += _lookup_lines(used_lookups, sampler_states)
    kernel = _kernel(nodes, outputs, sched, phase_sig, len(sampler_states), n_params)
    if not sampling:
        mod.lines += ["HALF = np.float32(0.5)", "ONE = np.float32(1.0)"]
    header = ["# generated by softgl.compile -- do not edit",
              f"# interpolation: softgl.raster.fragments {_interpolation_key()}",
              "import numpy as np",
              "from softgl.compile.lookups import lookup_function",
              "from softgl.compile.jit import njit",
              "from softgl.raster.fragments import fragment_weights, interpolated, triangle_weights", ""]
    src = "\n".join(header + mod.lines + [""] + [p + "\n" for p in phase_src] + ["\n".join(kernel), ""])
    order = sched.order
    summary = {"nodes": len(order), "levels": sched.top + 1,
               "lookups": sum(1 for i in order if nodes[i][0] == "tex"),
               "masked_lookups": sum(1 for i in order if nodes[i][0] == "tex" and nodes[i][1][5] >= 0)}
    return src, summary
