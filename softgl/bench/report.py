"""Reports of the benchmark suites: markdown, CSV, JSON, and PNG pictures.

Pictures use matplotlib (softgl's optional ``plot`` extra, Agg backend), imported lazily:
without it the tables and the image strips (untitled, through OpenImageIO) are still
written, and the terminal and the report say what is missing.
"""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

SHORT = {"NEAREST": "N", "LINEAR": "L", "NEAREST_MIPMAP_NEAREST": "NMN", "LINEAR_MIPMAP_NEAREST": "LMN",
         "NEAREST_MIPMAP_LINEAR": "NML", "LINEAR_MIPMAP_LINEAR": "LML", "aniso 2x": "A2", "aniso 4x": "A4",
         "aniso 8x": "A8", "aniso 16x": "A16", "LML approx LOD": "LML~", "LML 8-bit texels": "LML8",
         "LML seamless off": "noseam", "LML SSAA 2x2": "SS2", "LML SSAA 4x4": "SS4"}


def _fmt(v, spec):
    if isinstance(v, float) and (math.isnan(v) or math.isinf(v)):
        return "inf" if v == math.inf else "-"
    return format(v, spec)


def _pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt, None
    except ImportError as exc:
        return None, f"matplotlib is missing ({exc}): pip install 'softgl[plot]' for the plot and titled strips"


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def filters_table(results) -> str:
    head = ("| scene | config | backend | ms/frame median [min-max] | x LML | sampling ms | Msamples/s "
            "| RMSE | PSNR dB | max err | flicker |\n|---|---|---|---|---|---|---|---|---|---|---|\n")
    rows = []
    for r in results:
        rows.append(f"| {r.scene} | {r.config} | {r.backend}{'' if r.backend == 'numba' and not r.notes else f' {r.width}^2'} "
                    f"| {r.timing.ms()} | {_fmt(r.time_ratio, '.2f')} | {1e3 * r.sample_seconds:.1f} "
                    f"| {_fmt(r.msamples_per_s, '.2f')} | {r.rmse:.4f} | {_fmt(r.psnr, '.1f')} "
                    f"| {r.max_error:.3f} | {r.flicker:.4f} |")
    return head + "\n".join(rows) + "\n"


def summary_table(results) -> str:
    """Per configuration, over the scenes it ran on (numba, main size): geometric-mean time
    ratio to LML, mean PSNR, mean flicker ratio to LML."""
    main = [r for r in results if not r.notes]
    scenes = sorted({r.scene for r in main})
    base = {r.scene: r for r in main if r.config == "LINEAR_MIPMAP_LINEAR"}
    order = list(dict.fromkeys(r.config for r in main))
    out = ["| config | scenes | time x LML (geomean) | mean PSNR dB | PSNR - LML dB | flicker x LML (geomean) |",
           "|---|---|---|---|---|---|"]
    for name in order:
        rs = [r for r in main if r.config == name]
        t = math.exp(np.mean([math.log(r.time_ratio) for r in rs]))
        p = float(np.mean([r.psnr for r in rs]))
        dp = float(np.mean([r.psnr - base[r.scene].psnr for r in rs]))
        fl = math.exp(np.mean([math.log(max(r.flicker, 1e-12) / max(base[r.scene].flicker, 1e-12)) for r in rs]))
        out.append(f"| {name} | {len(rs)}/{len(scenes)} | {t:.2f} | {p:.1f} | {dp:+.1f} | {fl:.2f} |")
    return "\n".join(out) + "\n"


def pareto_front(points):
    """Indices of the points (time, error) that no other point beats on both (lower is better)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def plot_pareto(path: Path, results, plt) -> None:
    main = [r for r in results if not r.notes]
    scenes = list(dict.fromkeys(r.scene for r in main))
    cols = 2 if len(scenes) > 1 else 1
    rows = math.ceil(len(scenes) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(7.5 * cols, 5.2 * rows), squeeze=False)
    for ax, scene in zip(axes.flat, scenes):
        rs = [r for r in main if r.scene == scene]
        pts = [(1e3 * r.timing.median, r.rmse) for r in rs]
        front = pareto_front(pts)
        xs, ys = zip(*pts)
        ax.scatter(xs, ys, s=28, c="tab:blue", zorder=3, label="configuration (numba)")
        fx = [pts[i][0] for i in front]
        fy = [pts[i][1] for i in front]
        ax.plot(fx, fy, "-", color="tab:red", lw=1.5, zorder=2, label="Pareto front")
        ax.scatter(fx, fy, s=70, facecolors="none", edgecolors="tab:red", lw=1.5, zorder=4)
        for (x, y), r in zip(pts, rs):
            ax.annotate(SHORT.get(r.config, r.config), (x, y), textcoords="offset points", xytext=(4, 3),
                        fontsize=8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{scene} ({rs[0].width}x{rs[0].height})", fontsize=11)
        ax.set_xlabel("ms per frame (median)")
        ax.set_ylabel("RMSE vs ground truth")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    for ax in list(axes.flat)[len(scenes):]:
        ax.axis("off")
    fig.suptitle("softgl texture filtering: error vs time (lower left is better)\n"
                 "N/L = NEAREST/LINEAR, NMN..LML = *_MIPMAP_*, A2..A16 = anisotropic, LML~ = approx LOD, "
                 "LML8 = 8-bit texels, SS2/SS4 = supersampled", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _display(img, scene):
    c = np.clip(np.asarray(img, np.float64), 0, 1)
    c = np.repeat(c[..., :1], 3, -1) if scene.channels == 1 else c[..., :3]
    if scene.display_gamma:
        c = np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)
    return c[::-1]    # row 0 is the bottom in softgl; pictures put the top first


def strip_panels(scene, truth, results, gain: float = 4.0):
    """The columns of a scene's image strip and where the crop lies.

    Returns ``(columns, (x0, y0, size))``: each column is (title, caption, picture, error),
    pictures RGB in [0, 1] top row first, errors grey in [0, 1] (max-channel |error| x gain;
    for the ground truth, the measured-pixel mask).
    """
    rs = [r for r in results if r.scene == scene.name and not r.notes]
    h, w = truth.image.shape[:2]
    size = max(16, min(96, w // 2, h // 2))
    cx, cy = int(scene.crop[0] * w), int(scene.crop[1] * h)
    x0, y0 = min(max(0, cx - size // 2), w - size), min(max(0, cy - size // 2), h - size)
    crop = (slice(y0, y0 + size), slice(x0, x0 + size))
    ch = scene.channels
    columns = [("ground truth", "measured pixels", _display(truth.image[crop], scene),
                truth.mask[crop][::-1].astype(np.float64))]
    for r in rs:
        img = r.images["image"]
        err = np.abs(img[..., :ch].astype(np.float64) - truth.image[..., :ch]).max(-1)[crop]
        columns.append((f"{SHORT.get(r.config, r.config)}\n{r.psnr:.1f} dB", f"rmse {r.rmse:.3f}",
                        _display(img[crop], scene), np.clip(err * gain, 0, 1)[::-1]))
    return columns, (x0, y0, size)


def plot_strip(path: Path, scene, truth, results, plt, gain: float = 4.0) -> None:
    columns, (x0, y0, size) = strip_panels(scene, truth, results, gain)
    h, w = truth.image.shape[:2]
    fig, axes = plt.subplots(2, len(columns), figsize=(1.3 * len(columns), 3.4))
    for k, (title, caption, picture, error) in enumerate(columns):
        axes[0, k].imshow(picture, interpolation="nearest")
        axes[0, k].set_title(title, fontsize=7)
        axes[1, k].imshow(error, cmap="gray" if k == 0 else "magma", vmin=0, vmax=1, interpolation="nearest")
        axes[1, k].set_xlabel(caption, fontsize=7)
    for ax in axes.flat:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(f"{scene.name}: {size}x{size} crop of a {w}x{h} frame at ({x0}, {h - y0 - size}) "
                 f"from the top left; bottom row: max-channel |error| x{gain:g}", fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.92), h_pad=0.2, w_pad=0.3)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_strip_image(path: Path, scene, truth, results, gain: float = 4.0) -> None:
    """The strip without matplotlib: the same columns as one image, no titles (the order is the table's)."""
    from ..io import write_image

    columns, _ = strip_panels(scene, truth, results, gain)
    gap = np.ones((columns[0][2].shape[0], 2, 3))
    top = np.concatenate([c for col in columns for c in (col[2], gap)][:-1], 1)
    bottom = np.concatenate([c for col in columns for c in (np.repeat(col[3][..., None], 3, -1), gap)][:-1], 1)
    write_image(path, np.concatenate([top, np.ones((2, top.shape[1], 3)), bottom], 0), flip=False)


def write_filters_report(out_dir, results, truths, meta, log=print) -> list[Path]:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    rows = [r.row() for r in results]
    csv_path = out_dir / "filters.csv"
    with open(csv_path.with_name("filters.csv.tmp"), "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]) if rows else ["scene"])
        writer.writeheader()
        writer.writerows(rows)
    csv_path.with_name("filters.csv.tmp").replace(csv_path)
    json_path = out_dir / "filters.json"
    _write_atomic(json_path, json.dumps({"meta": meta, "results": rows,
                                         "timings_s": [r.timing.as_dict() for r in results]},
                                        indent=1, default=str))
    paths += [csv_path, json_path]
    plt, missing = _pyplot()
    pictures = []
    if plt is not None:
        plot_pareto(out_dir / "filters_pareto.png", results, plt)
        pictures.append("filters_pareto.png")
    else:
        log(f"softgl bench: {missing}; the Pareto plot is left out, the image strips are written "
            "without titles")
    for name, (scene, truth) in truths.items():
        if plt is not None:
            plot_strip(out_dir / f"strip_{name}.png", scene, truth, results, plt)
        else:
            write_strip_image(out_dir / f"strip_{name}.png", scene, truth, results)
        pictures.append(f"strip_{name}.png")
    paths += [out_dir / p for p in pictures]
    md = ["# softgl bench filters", "",
          f"Frames {meta['size']}x{meta['size']}; ground truth: {meta['spp']}x{meta['spp']} antithetic jittered "
          f"samples per pixel of bilinear level 0, float64. Time: median [min-max] of {meta['repeats']} runs after a "
          f"warm-up; numba warm-up (compile or cache load) {meta['numba_warmup_s']:.2f} s, reported apart; "
          f"load average {meta['loadavg']} (2 cores, shared). "
          + ("Timing runs one at a time in one process. " if meta.get("side_by_side", 1) == 1 else
             f"Timing runs spread over Dask, {meta['side_by_side']} side by side ({meta['workers']}), "
             "each on its share of the cores. ")
          + "x LML = time / LINEAR_MIPMAP_LINEAR's in the same scene and run. Errors over pixels whose footprint "
          "is in one region, linear values. flicker = RMS[(A1 - A0) - (G1 - G0)] between frames shifted by "
          f"{meta['shift']} px (aliasing); Msamples/s = lookups incl. helper fragments / seconds in sg.texture.",
          "", "Ground-truth noise floor (RMSE of one estimate): "
          + ", ".join(f"{k} {v:.1e}" for k, v in meta["noise_floor"].items()), ""]
    for knob, why in meta["absent_knobs"].items():
        md.append(f"- knob **{knob}**: {why}")
    for name, why in meta["skipped"]:
        md.append(f"- scene **{name}** skipped: {why}")
    if missing:
        md.append(f"- pictures: {missing}")
    md += ["", "## Summary over scenes", "", summary_table(results), "## All runs", "", filters_table(results), ""]
    md += [f"![{p}]({p})" for p in pictures]
    md_path = out_dir / "filters.md"
    _write_atomic(md_path, "\n".join(md) + "\n")
    return [md_path] + paths
