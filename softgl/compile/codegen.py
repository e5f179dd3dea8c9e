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
fragments' window-space barycentrics and perspective-correct varyings exactly as
softgl.raster.fragments._interpolate does (float64, then rounded to float32), runs the
levels, and writes the colour and window depth of the four fragments. Masked lookups
(``texture_where``) are real branches: ``if mask: lookup else: fill``. Lookups are calls
of functions compiled per sampler state (softgl.compile.lookups).
"""
from __future__ import annotations

from ..glsl.derivatives import DIFFERENCES

#: derivative node op -> (minuend, subtrahend) fragments of each of the quad's four
_DERIVS = {f"dfd{axis}_{precision}": taps for (axis, precision), taps in DIFFERENCES.items()}

_INFIX = {"add": "+", "sub": "-", "mul": "*", "div": "/", "lt": "<", "le": "<=", "gt": ">",
          "ge": ">=", "eq": "==", "ne": "!=", "xor": "!="}
_CALL = {"sqrt": "np.sqrt", "exp": "np.exp", "exp2": "np.exp2", "log": "np.log", "log2": "np.log2",
         "sin": "np.sin", "cos": "np.cos", "tan": "np.tan", "asin": "np.arcsin", "acos": "np.arccos",
         "atan": "np.arctan", "atan2": "np.arctan2", "floor": "np.floor", "ceil": "np.ceil",
         "sign": "np.sign", "abs": "np.abs", "min": "np.minimum", "max": "np.maximum",
         "npow": "np.power", "gpow": "gpow", "trunc": "np.trunc", "rint": "np.rint", "sinh": "np.sinh",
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
    """
    live, stack = set(), list(outputs)
    while stack:
        i = stack.pop()
        if i not in live:
            live.add(i)
            stack.extend(_deps(nodes[i]))
    order = sorted(live)
    level = {}
    for i in order:
        op = nodes[i][0]
        d = _deps(nodes[i])
        if op in _DERIVS:
            level[i] = level[d[0]] + 1
        else:
            level[i] = max((level[a] for a in d), default=0)
    kind = {i: ("in" if nodes[i][0] == "in" else "deriv" if nodes[i][0] in _DERIVS else "op")
            for i in order}
    top = max(level.values(), default=0)
    phases = [[i for i in order if kind[i] == "op" and level[i] == L] for L in range(top + 1)]

    # values a phase needs from outside, and values it must hand out
    needed_later: set[int] = set(outputs)
    for i in order:
        for a in _deps(nodes[i]):
            if kind[i] == "deriv" or level[a] < level[i] or kind[i] != "op":
                needed_later.add(a)
    consts, lines_mod = {}, []

    def const_name(i):
        if i not in consts:
            op, args, dt = nodes[i]
            v = args[0]
            if dt == "b":
                consts[i] = "True" if v else "False"
            else:
                consts[i] = f"K{i}"
                lines_mod.append(f"K{i} = {_TYPE[dt]}(float({v!r}))")
        return consts[i]

    def name(i):
        return f"d{i}" if kind[i] == "deriv" else f"v{i}"

    phase_src, phase_sig = [], []
    used_lookups: set[tuple[int, str]] = set()
    for L, body_nodes in enumerate(phases):
        if not body_nodes:
            phase_sig.append(None)
            continue
        inside = set(body_nodes)
        ext = sorted({a for i in body_nodes for a in _deps(nodes[i]) if a not in inside})
        exports = [i for i in body_nodes if i in needed_later]
        slots = sorted({nodes[i][1][0] for i in body_nodes if nodes[i][0] == "tex"})
        sargs = [f"T{k}" for k in slots]
        params = [name(a) for a in ext] + ["p4", "p8"] + sargs
        # arguments travel in tuples of <= 20: CPython compiles a call with more than 30
        # arguments as f(*args), which numba cannot inline
        groups = [params[i:i + 20] for i in range(0, len(params), 20)]
        src = [f"@njit", f"def _p{L}({', '.join(f'g{n}' for n in range(len(groups)))}):"]
        src += [f"    {', '.join(grp)}, = g{n}" for n, grp in enumerate(groups)]
        src += [f"    n{k} = 0" for k in slots]
        for i in body_nodes:
            op, args, dt = nodes[i]
            v = f"v{i}"
            if op == "const":
                src.append(f"    {v} = {const_name(i)}")
            elif op == "param":
                src.append(f"    {v} = p{dt[1]}[{args[0]}]")
            elif op == "cast":
                a = name(args[0])
                src_dt = nodes[args[0]][2]
                if dt == "b":
                    src.append(f"    {v} = {a} != 0")
                elif src_dt == "b":
                    src.append(f"    {v} = {_TYPE[dt]}(1.0) if {a} else {_TYPE[dt]}(0.0)")
                else:
                    src.append(f"    {v} = {_TYPE[dt]}({a})")
            elif op in _INFIX:
                src.append(f"    {v} = {name(args[0])} {_INFIX[op]} {name(args[1])}")
            elif op in _CALL:
                src.append(f"    {v} = {_CALL[op]}({', '.join(name(a) for a in args)})")
            elif op == "neg":
                src.append(f"    {v} = -{name(args[0])}")
            elif op == "and":
                src.append(f"    {v} = {name(args[0])} and {name(args[1])}")
            elif op == "or":
                src.append(f"    {v} = {name(args[0])} or {name(args[1])}")
            elif op == "not":
                src.append(f"    {v} = not {name(args[0])}")
            elif op == "select":
                c, a, b = args
                src.append(f"    {v} = {name(a)} if {name(c)} else {name(b)}")
            elif op == "texc":
                src.append(f"    {v} = t{args[0]}_{args[1]}")
            elif op == "tex":
                slot, dim, tkind, coords, extra, mask, fill = args
                fn = ("cube" if dim == 3 else "tex2d") + ("_grad" if tkind == "grad" else "_lod")
                if sampling:
                    used_lookups.add((slot, fn))
                    call = f"L{slot}_{fn}(T{slot}, " + ", ".join(name(a) for a in list(coords) + list(extra)) + ")"
                else:
                    call = "HALF, HALF, HALF, ONE"
                outs = ", ".join(f"t{i}_{c}" for c in range(4))
                if mask >= 0:
                    lines_mod.append(f"F{i} = np.float32(float({fill!r}))")
                    src += [f"    if {name(mask)}:", f"        {outs} = {call}", f"        n{slot} += 1",
                            "    else:", f"        {' = '.join(f't{i}_{c}' for c in range(4))} = F{i}"]
                else:
                    src += [f"    {outs} = {call}", f"    n{slot} += 1"]
            else:
                raise NotImplementedError(op)
        rets = [f"v{i}" for i in exports] + [f"n{k}" for k in slots]
        src.append(f"    return ({', '.join(rets)}{',' if len(rets) == 1 else ''})")
        phase_src.append("\n".join(src))
        phase_sig.append((ext, exports, slots, sargs))

    # ---- the kernel ----
    ins = [i for i in order if kind[i] == "in"]
    samp_args = [f"T{k}" for k in range(len(sampler_states))]
    for slot, fn in sorted(used_lookups):
        lines_mod.append(f"L{slot}_{fn} = lookup_function({fn!r}, {sampler_states[slot]!r})")
    args = (["qx", "qy", "qtri", "vert", "edge", "area2", "zs", "inv_w", "front", "smooth", "flat",
             "prov", "P4", "P8"] + samp_args + ["color", "zout", "counts"])
    # Per quad, values that cross a level (inputs, derivatives and exports) live in
    # ``val[fragment, slot]`` as float64 (exact for float32 and bool), so the per-fragment
    # code is a loop, not four copies: numba's type inference time grows with the number
    # of variables.
    derivs = [i for i in order if kind[i] == "deriv"]
    slot_of = {i: m for m, i in enumerate(ins + derivs + [i for sig in phase_sig if sig for i in sig[1]])}

    def read(i):
        dt = nodes[i][2]
        v = f"val[j, {slot_of[i]}]"
        return f"({v} != 0)" if dt == "b" else v if dt == "f8" else f"np.float32({v})"

    # uniforms travel as tuples of scalars: an array argument would be reference-counted per call
    k = [f"@njit", f"def kernel(lo, hi, {', '.join(args)}):",
         f"    p4 = ({''.join(f'P4[{i}], ' for i in range(n_params[0]))})",
         f"    p8 = ({''.join(f'P8[{i}], ' for i in range(n_params[1]))})",
         f"    val = np.empty((4, {max(len(slot_of), 1)}), np.float64)",
         "    for r in range(lo, hi):",
         "        t = qtri[r]",
         "        a = np.float64(area2[t])",
         "        w0, w1, w2 = inv_w[t, 0] / a, inv_w[t, 1] / a, inv_w[t, 2] / a",
         "        i0, i1, i2 = vert[t, 0], vert[t, 1], vert[t, 2]",
         "        pv = prov[t]",
         "        for j in range(4):",
         "            x = qx[r] + (j & 1)",
         "            y = qy[r] + (j >> 1)",
         "            e0 = np.float64(edge[t, 0, 0] + x * edge[t, 0, 1] + y * edge[t, 0, 2])",
         "            e1 = np.float64(edge[t, 1, 0] + x * edge[t, 1, 1] + y * edge[t, 1, 2])",
         "            e2 = np.float64(edge[t, 2, 0] + x * edge[t, 2, 1] + y * edge[t, 2, 2])",
         "            p0, p1, p2 = e0 * w0, e1 * w1, e2 * w2",
         "            oow = p0 + p1 + p2",
         "            zout[4 * r + j] = np.float32(e0 * zs[t, 0] + e1 * zs[t, 1] + e2 * zs[t, 2])",
         "            s = 1.0 / oow",
         "            p0, p1, p2 = p0 * s, p1 * s, p2 * s"]
    for i in ins:
        what = nodes[i][1][0]
        v = f"val[j, {slot_of[i]}]"
        if what[0] == "smooth":
            c = what[1]
            k.append(f"            {v} = np.float32(p0 * smooth[i0, {c}] + p1 * smooth[i1, {c}] + p2 * smooth[i2, {c}])")
        elif what[0] == "flat":
            k.append(f"            {v} = flat[pv, {what[1]}]")
        elif what[0] == "fc":
            expr = {0: "x + 0.5", 1: "y + 0.5", 2: "e0 * zs[t, 0] + e1 * zs[t, 1] + e2 * zs[t, 2]",
                    3: "oow"}[what[1]]
            k.append(f"            {v} = np.float32({expr})")
        elif what[0] == "front":
            k.append(f"            {v} = 1.0 if front[t] else 0.0")
    for L, sig in enumerate(phase_sig):
        for i in derivs:                           # derivatives this level needs, per fragment
            if level[i] == L:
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
    if not sampling:
        lines_mod += ["HALF = np.float32(0.5)", "ONE = np.float32(1.0)"]
    header = ["# generated by softgl.compile -- do not edit", "import numpy as np",
              "from softgl.compile.runtime import gpow",
              "from softgl.compile.lookups import lookup_function",
              "from softgl.compile.jit import njit", ""]
    src = "\n".join(header + lines_mod + [""] + [p + "\n" for p in phase_src] + ["\n".join(k), ""])
    summary = {"nodes": len(live), "levels": top + 1,
               "lookups": sum(1 for i in order if nodes[i][0] == "tex"),
               "masked_lookups": sum(1 for i in order if nodes[i][0] == "tex" and nodes[i][1][5] >= 0)}
    return src, summary
