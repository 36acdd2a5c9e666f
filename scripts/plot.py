"""Renders Control Workbench figure files (JSON written by the C++ programs) to PNG.

Usage: plot.py DIR_OR_FILE...   (each *.json figure becomes a .png next to it)
       plot.py --compare REFERENCE_DIR DIR
           each figure of DIR that REFERENCE_DIR has too (the same file name, written by the
           reference solution exNN_solution) becomes DIR/<name>_compare.json and .png: the
           student's series with the reference's drawn over them, dashed in the same colours,
           labelled "reference: ..." (a series may carry "color", as these do)

The figure format is documented in lib/program/include/program/figure.hpp. This script only draws: every
number in a figure was computed in C++.
"""
import json
import os
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLES = {
    "line": dict(linestyle="-", marker=None),
    "dashed": dict(linestyle="--", marker=None),
    "markers": dict(linestyle="none", marker="o", fillstyle="none", markersize=8),
    "x": dict(linestyle="none", marker="x", markersize=9, markeredgewidth=2),
    "step": dict(linestyle="-", marker=None, drawstyle="steps-post"),
    "reference": dict(linestyle=(0, (4, 2)), marker=None, linewidth=1.4, alpha=0.75),
}

# Japanese labels: use a CJK font when one is installed, otherwise matplotlib's default. A font
# installed after matplotlib built its font cache is not in the cache: register the usual Debian
# files (fonts-ipafont-gothic, fonts-noto-cjk) directly.
_CJK_FILES = ("/usr/share/fonts/opentype/ipafont-gothic/ipag.ttf",
              "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc")
_CJK_FAMILIES = ("Noto Sans CJK JP", "IPAexGothic", "IPAGothic", "TakaoGothic")


def _use_cjk_font():
    manager = matplotlib.font_manager.fontManager
    for attempt in range(2):
        for family in _CJK_FAMILIES:
            if any(family in f.name for f in manager.ttflist):
                # Latin text and digits in matplotlib's own font, Japanese glyphs from the CJK one
                # (per-glyph fallback, matplotlib >= 3.6; older versions use the first family).
                plt.rcParams["font.family"] = ["DejaVu Sans", family]
                return
        if attempt == 0:
            for path in _CJK_FILES:
                if os.path.exists(path):
                    manager.addfont(path)


_use_cjk_font()


def values(v):
    return [float("nan") if x is None else x for x in v]  # a non-finite value is null (json_codec.hpp): a gap


def render(path: pathlib.Path) -> pathlib.Path:
    fig_data = json.loads(path.read_text(encoding="utf-8"))
    axes_data = fig_data.get("axes", [])
    n = max(1, len(axes_data))
    fig, axes = plt.subplots(n, 1, figsize=(7.5, 3.2 * n + 0.6), squeeze=False)
    for ax, a in zip(axes[:, 0], axes_data):
        for s in a.get("series", []):
            colour = {"color": s["color"]} if "color" in s else {}
            ax.plot(values(s["x"]), values(s["y"]), label=s.get("label") or None, **STYLES.get(s.get("style"), {}),
                    **colour)
        for h in a.get("hlines", []):
            ax.axhline(h["y"], color="gray", linewidth=0.8, linestyle=":")
            if h.get("label"):
                ax.annotate(h["label"], xy=(0.995, h["y"]), xycoords=("axes fraction", "data"),
                            ha="right", va="bottom", fontsize=8, color="gray")
        for v in a.get("vlines", []):
            ax.axvline(v["x"], color="tab:red", linewidth=0.8, linestyle="--")
            if v.get("label"):
                ax.annotate(v["label"], xy=(v["x"], 0.02), xycoords=("data", "axes fraction"),
                            rotation=90, ha="right", va="bottom", fontsize=8, color="tab:red")
        for t in a.get("annotations", []):
            ax.annotate(t["text"], xy=(t["x"], t["y"]), fontsize=8)
        if a.get("xlog"):
            ax.set_xscale("log")
        if a.get("ylog"):
            ax.set_yscale("log")
        if a.get("equal"):
            ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(a.get("title", ""))
        ax.set_xlabel(a.get("xlabel", ""))
        ax.set_ylabel(a.get("ylabel", ""))
        ax.grid(True, which="both", linewidth=0.3)
        if any(s.get("label") for s in a.get("series", [])):
            ax.legend(fontsize=8)
    fig.suptitle(fig_data.get("title", ""))
    fig.tight_layout()
    out = path.with_suffix(".png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def compare(reference_dir: pathlib.Path, student_dir: pathlib.Path) -> int:
    """Writes and renders <name>_compare.json for every figure both folders have (see the usage)."""
    written = 0
    for ref_path in sorted(reference_dir.glob("*.json")):
        mine_path = student_dir / ref_path.name
        if not mine_path.exists():
            print(f"plot: {ref_path.stem}: your program wrote no such figure (the item is open or failed); "
                  f"the reference's alone: {ref_path.with_suffix('.png')}", file=sys.stderr)
            continue
        mine = json.loads(mine_path.read_text(encoding="utf-8"))
        ref = json.loads(ref_path.read_text(encoding="utf-8"))
        for a, r in zip(mine.get("axes", []), ref.get("axes", [])):
            for k, series in enumerate(r.get("series", [])):
                label = series.get("label") or ""
                # The colour of the student's k-th series (matplotlib's cycle C0, C1, ...).
                a.setdefault("series", []).append(dict(series, style="reference", color=f"C{k % 10}",
                                                       label=f"reference: {label}" if label else "reference"))
        mine["title"] = (mine.get("title", "") + " (dashed: the reference solution)").strip()
        out = student_dir / f"{ref_path.stem}_compare.json"
        out.write_text(json.dumps(mine, ensure_ascii=False), encoding="utf-8")
        print(f"plot: {render(out)}")
        written += 1
    return 0 if written else 1


def main(argv):
    if argv[:1] == ["--compare"]:
        if len(argv) != 3:
            print("usage: plot.py --compare REFERENCE_DIR DIR", file=sys.stderr)
            return 2
        return compare(pathlib.Path(argv[1]), pathlib.Path(argv[2]))
    files = []
    for arg in argv:
        p = pathlib.Path(arg)
        files.extend(sorted(p.glob("*.json")) if p.is_dir() else [p])
    if not files:
        print(f"plot: no figure files in {' '.join(argv)}", file=sys.stderr)
        return 1
    for f in files:
        print(f"plot: {render(f)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
