"""Renders Control Workbench figure files (JSON written by the C++ programs) to PNG.

Usage: plot.py [--only-changed] DIR_OR_FILE...
  each *.json figure becomes a .png next to it; with --only-changed (the programs' --plot) a figure
  whose .png is newer than its .json is left as it is.
       plot.py --compare REFERENCE_DIR DIR
  each figure of DIR that REFERENCE_DIR has too (the same file name, written by the reference
  solution exNN_solution) becomes DIR/<name>_compare.json and .png: the student's series with the
  reference's drawn over them, dashed in the same colours, labelled "reference: ..." (a series may
  carry "color", as these do)

The figure format is documented in lib/program/include/program/figure.hpp. This script only draws: every
number in a figure was computed in C++.
"""
import json
import os
import pathlib
import sys
import unicodedata

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLES = {
    "line": dict(linestyle="-", marker=None),
    "dashed": dict(linestyle="--", marker=None),
    "dotted": dict(linestyle=":", marker=None, linewidth=2.5),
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
    """The CJK family found (None when there is none)."""
    manager = matplotlib.font_manager.fontManager
    for attempt in range(2):
        for family in _CJK_FAMILIES:
            if any(family in f.name for f in manager.ttflist):
                # Latin text and digits in matplotlib's own font, Japanese glyphs from the CJK one
                # (per-glyph fallback, matplotlib >= 3.6; older versions use the first family).
                plt.rcParams["font.family"] = ["DejaVu Sans", family]
                return family
        if attempt == 0:
            for path in _CJK_FILES:
                if os.path.exists(path):
                    manager.addfont(path)


_CJK_FAMILY = _use_cjk_font()
# Letters inside $...$ (the accents typeset below) in the labels' upright font, not math italic.
plt.rcParams["mathtext.default"] = "regular"

# Combining marks as mathtext accents. matplotlib lays out text one character at a time, without
# the font's mark positioning: a combining mark lands at the height of a lowercase letter and
# disappears into a tall one (θ̂, θ̇ showed as θ). Typeset as $\hat{\theta}$, the accent sits on
# top of its letter.
_ACCENTS = {"\u0300": "grave", "\u0301": "acute", "\u0302": "hat", "\u0303": "tilde", "\u0304": "bar",
            "\u0305": "bar", "\u0306": "breve", "\u0307": "dot", "\u0308": "ddot", "\u20d7": "vec"}
# Greek letters by their mathtext names (lowercase and the capitals mathtext has).
_GREEK = dict(zip("αβγδεζηθικλμνξπρστυφχψωΓΔΘΛΞΠΣΥΦΨΩ",
                  "alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi pi rho sigma tau upsilon "
                  "phi chi psi omega Gamma Delta Theta Lambda Xi Pi Sigma Upsilon Phi Psi Omega".split()))


def typeset(text):
    r"""A label for matplotlib: each letter with combining marks (θ̂, θ̇, p̂, V̇; also stacked) as a
    mathtext accent ($\hat{\theta}$), every other character as it is (a literal $ escaped when the
    label has an accent: matplotlib reads $ as math only when there are pairs of them)."""
    if not text or not any(c in _ACCENTS for c in text):
        return text
    out = []
    i = 0
    while i < len(text):
        base = text[i]
        j = i + 1
        while j < len(text) and text[j] in _ACCENTS:
            j += 1
        if j > i + 1 and not unicodedata.combining(base):
            math = "\\" + _GREEK[base] if base in _GREEK else base
            if math == "$":
                math = "\\$"
            for mark in text[i + 1:j]:
                math = "\\" + _ACCENTS[mark] + "{" + math + "}"
            out.append("$" + math + "$")
        else:
            out.append(text[i:j].replace("$", "\\$"))
        i = j
    return "".join(out)


def _cjk_first_around_math(fig):
    """A text with a mathtext accent is drawn by mathtext, which renders the characters around the
    math in the first font family alone (no per-glyph fallback): Japanese there became empty boxes.
    Such a text that has Japanese in it takes the CJK family first."""
    if not _CJK_FAMILY:
        return
    for t in fig.findobj(matplotlib.text.Text):
        text = t.get_text()
        if "$" in text and any(unicodedata.east_asian_width(c) in "WF" for c in text):
            t.set_fontfamily([_CJK_FAMILY, "DejaVu Sans"])


def values(v):
    return [float("nan") if x is None else x for x in v]  # a non-finite value is null (json_codec.hpp): a gap


def draw(fig_data):
    """The matplotlib figure of one figure file's data (figure.hpp's format)."""
    axes_data = fig_data.get("axes", [])
    n = max(1, len(axes_data))
    fig, axes = plt.subplots(n, 1, figsize=(7.5, 3.2 * n + 0.6), squeeze=False)
    for ax, a in zip(axes[:, 0], axes_data):
        for s in a.get("series", []):
            style = dict(STYLES.get(s.get("style"), {}))
            if s.get("color"):
                style["color"] = s["color"]
            ax.plot(values(s["x"]), values(s["y"]), label=typeset(s.get("label")) or None, **style)
        for h in a.get("hlines", []):
            ax.axhline(h["y"], color="gray", linewidth=0.8, linestyle=":")
            if h.get("label"):
                ax.annotate(typeset(h["label"]), xy=(0.995, h["y"]), xycoords=("axes fraction", "data"),
                            ha="right", va="bottom", fontsize=8, color="gray")
        for v in a.get("vlines", []):
            ax.axvline(v["x"], color="tab:red", linewidth=0.8, linestyle="--")
            if v.get("label"):
                ax.annotate(typeset(v["label"]), xy=(v["x"], 0.02), xycoords=("data", "axes fraction"),
                            rotation=90, ha="right", va="bottom", fontsize=8, color="tab:red")
        for t in a.get("annotations", []):
            ax.annotate(typeset(t["text"]), xy=(t["x"], t["y"]), fontsize=8)
        if a.get("xlog"):
            ax.set_xscale("log")
        if a.get("ylog"):
            ax.set_yscale("log")
        if a.get("equal"):
            ax.set_aspect("equal", adjustable="datalim")
        if a.get("ylim"):
            ax.set_ylim(*a["ylim"])
        ax.set_title(typeset(a.get("title", "")))
        ax.set_xlabel(typeset(a.get("xlabel", "")))
        ax.set_ylabel(typeset(a.get("ylabel", "")))
        ax.grid(True, which="both", linewidth=0.3)
        if any(s.get("label") for s in a.get("series", [])):
            ax.legend(fontsize=8)
    fig.suptitle(typeset(fig_data.get("title", "")))
    _cjk_first_around_math(fig)
    fig.tight_layout()
    return fig


def render(path: pathlib.Path) -> pathlib.Path:
    fig = draw(json.loads(path.read_text(encoding="utf-8")))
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
    only_changed = "--only-changed" in argv
    argv = [a for a in argv if a != "--only-changed"]
    files = []
    for arg in argv:
        p = pathlib.Path(arg)
        files.extend(sorted(p.glob("*.json")) if p.is_dir() else [p])
    if not files:
        print(f"plot: no figure files in {' '.join(argv)}", file=sys.stderr)
        return 1
    for f in files:
        png = f.with_suffix(".png")
        # The tour's programs share one folder and each renders it: draw only what changed.
        if only_changed and png.exists() and png.stat().st_mtime >= f.stat().st_mtime:
            continue
        print(f"plot: {render(f)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
