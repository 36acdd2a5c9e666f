"""Writes an index page: one page with every figure in the folders given, in the lecture's order.

Usage: figure_index.py INDEX_HTML COURSE_MAP DIR...   (COURSE_MAP: scripts/course_map.tsv)

The figures are the figure files DIR/*.json that the programs wrote under --plot
(lib/program/include/program/figure.hpp), each with its place: the program, the lecture section and
its number among the program's figures. The page has one part per program in the order of the
course map (its section column and title), under it the figures grouped by section (number and
title, Japanese first, as the programs give them), each with its 図 number (from the name: fig4-1_...
is 図 4-1, ex4-2_... 演習 4-2) and title, and the rendered image DIR/NAME.png by a link relative to
the page. A small
script in the page marks an image that cannot be loaded and counts the images found (the test
reads the counts). Needs no matplotlib.
"""
import html
import json
import os
import pathlib
import re
import sys
import urllib.parse

# What a figure's name says of its number in the lecture (figure.hpp: Figure::name).
_NUMBERS = ((re.compile(r"^fig(\d+(?:-\d+)*)_"), "図 {}"), (re.compile(r"^ex(\d+(?:-\d+)*)_"), "演習 {}"))

# Marks each image that cannot be loaded, and counts them on <body> (data-images-found,
# data-images-missing) once the page has loaded.
_CHECK_IMAGES = """<script>
window.addEventListener("load", function () {
  var found = 0, missing = 0;
  document.querySelectorAll("img").forEach(function (img) {
    if (img.complete && img.naturalWidth > 0) { found++; return; }
    missing++;
    img.insertAdjacentHTML("afterend", '<p class="missing">image not found: ' + img.getAttribute("src") + "</p>");
  });
  document.body.dataset.imagesFound = found;
  document.body.dataset.imagesMissing = missing;
});
</script>"""

_STYLE = """<style>
body { font-family: sans-serif; max-width: 60em; margin: 1em auto; padding: 0 1em; }
h2 { border-bottom: 1px solid #888; margin-top: 2em; }
figure { margin: 1em 0 2em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
.en, .program { color: #555; }
.missing { color: #b00; font-weight: bold; }
</style>"""


def figure_number(name):
    """図 4-1 for fig4-1_..., 演習 4-2 for ex4-2_..., "" for a name without a number."""
    for pattern, form in _NUMBERS:
        m = pattern.match(name)
        if m:
            return form.format(m.group(1))
    return ""


def read_course_map(path):
    """[(program, section column, title)] in the lecture's order."""
    rows = []
    for line in pathlib.Path(path).read_text(encoding="utf-8").splitlines():
        if line.strip():
            program, section, title = line.split("\t")
            rows.append((program, section, title))
    return rows


def read_figures(folders, page_folder):
    """{program: [figure data]} of the figure files in the folders that carry a place, each list in
    the program's order; each figure's "src" is its image's path relative to page_folder."""
    by_program = {}
    for folder in folders:
        for path in sorted(pathlib.Path(folder).glob("*.json")):
            try:
                fig = json.loads(path.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                continue  # not a figure file
            if not isinstance(fig, dict) or not isinstance(fig.get("place"), dict):
                continue
            fig["src"] = os.path.relpath(path.with_suffix(".png"), page_folder)
            by_program.setdefault(fig["place"].get("program", ""), []).append(fig)
    for figs in by_program.values():
        figs.sort(key=lambda f: f["place"].get("order", 0))
    return by_program


def _both(title):
    """'日本語 / English' (one of them when the other is missing or the same)."""
    ja, en = title.get("ja", ""), title.get("en", "")
    if not ja or ja == en:
        return html.escape(en or ja)
    if not en:
        return html.escape(ja)
    return f'{html.escape(ja)} <span class="en">/ {html.escape(en)}</span>'


def page(course_map, by_program):
    """The HTML text of the index page."""
    known = [row[0] for row in course_map]
    order = [row for row in course_map if row[0] in by_program]
    order += [(p, "", "") for p in sorted(by_program) if p not in known]
    out = ['<!DOCTYPE html>', '<html lang="ja">', "<head>", '<meta charset="utf-8">',
           "<title>Control Workbench: 図の一覧 / the figures of the course</title>", _STYLE, "</head>", "<body>",
           "<h1>図の一覧 <span class=\"en\">/ the figures of the course, in the lecture's order</span></h1>"]
    for program, section_column, title in order:
        out.append(f'<h2>{html.escape(section_column)} {html.escape(title)} '
                   f'<span class="program">(<code>{html.escape(program)}</code>)</span></h2>')
        current = None
        for fig in by_program[program]:
            place = fig["place"]
            section = (place.get("section", ""), json.dumps(place.get("section_title", {}), sort_keys=True))
            if section != current and place.get("section"):
                out.append(f'<h3>{html.escape(place["section"])} {_both(place.get("section_title", {}))}</h3>')
            current = section
            name = fig.get("name", "")
            number = figure_number(name)
            caption = (f"<b>{html.escape(number)}</b> " if number else "") + html.escape(fig.get("title", ""))
            src = urllib.parse.quote(pathlib.Path(fig["src"]).as_posix())
            out.append(f'<figure id="{html.escape(name)}"><figcaption>{caption}</figcaption>'
                       f'<img src="{src}" alt="{html.escape(fig.get("title", name))}"></figure>')
    out += [_CHECK_IMAGES, "</body>", "</html>", ""]
    return "\n".join(out)


def main(argv):
    if len(argv) < 3:
        print("usage: figure_index.py INDEX_HTML COURSE_MAP DIR...", file=sys.stderr)
        return 2
    out, course_map, folders = pathlib.Path(argv[0]), argv[1], argv[2:]
    by_program = read_figures(folders, out.parent)
    if not by_program:
        print(f"figure_index: no figure files of the programs in {' '.join(folders)}", file=sys.stderr)
        return 1
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(page(read_course_map(course_map), by_program), encoding="utf-8")
    count = sum(len(f) for f in by_program.values())
    print(f"figure_index: {out} ({count} figures of {len(by_program)} programs)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
