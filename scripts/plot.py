"""Renders Control Workbench figure files (JSON written by the C++ programs) to PNG.

Usage: plot.py DIR_OR_FILE...   (each *.json figure becomes a .png next to it)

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
            ax.plot(values(s["x"]), values(s["y"]), label=s.get("label") or None, **STYLES.get(s.get("style"), {}))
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


def main(argv):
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
