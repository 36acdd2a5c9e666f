"""scripts/plot.py and scripts/figure_index.py, tested directly (python3 -m unittest; CTest runs
this file with the Python and matplotlib that ./workbench installs).

Labels with combining marks reach the drawing with their marks, the series' colours and the axes'
y range of the figure file are the drawing's, and the index page puts each figure under its
program and section in the lecture's order.
"""
import json
import os
import pathlib
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import figure_index  # noqa: E402
import plot  # noqa: E402
import matplotlib.colors  # noqa: E402
import numpy  # noqa: E402


def ink_rows(text, fontsize=60):
    """The height in pixels of what matplotlib draws for text (rows with any dark pixel)."""
    fig = plot.plt.figure(figsize=(3, 3), dpi=100)
    fig.text(0.5, 0.5, text, fontsize=fontsize, ha="center", va="center")
    fig.canvas.draw()
    pixels = numpy.asarray(fig.canvas.buffer_rgba())[:, :, :3].min(axis=2)
    plot.plt.close(fig)
    rows = numpy.nonzero((pixels < 128).any(axis=1))[0]
    return 0 if rows.size == 0 else rows[-1] - rows[0] + 1


class Typeset(unittest.TestCase):
    def test_combining_marks_become_accents(self):
        self.assertEqual(plot.typeset("θ̂"), r"$\hat{\theta}$")
        self.assertEqual(plot.typeset("θ̇(0) [rad/s]"), r"$\dot{\theta}$(0) [rad/s]")
        self.assertEqual(plot.typeset("V, V̇"), r"V, $\dot{V}$")
        self.assertEqual(plot.typeset("p̂"), r"$\hat{p}$")
        self.assertEqual(plot.typeset("x̂̇"), r"$\dot{\hat{x}}$")  # stacked: the first mark innermost

    def test_text_without_marks_unchanged(self):
        for text in ["θ(0) = 0.2 rad", "図A ゲイン交差周波数と位相余裕", "cost $5", "", "‖e‖"]:
            self.assertEqual(plot.typeset(text), text)

    def test_dollar_escaped_beside_an_accent(self):
        self.assertEqual(plot.typeset("$5 θ̂"), r"\$5 $\hat{\theta}$")

    def test_marks_are_drawn_above_tall_letters(self):
        # The accent adds ink above θ: as typeset, θ̂ and θ̇ are taller than θ.
        plain = ink_rows("θ")
        self.assertGreater(plain, 20)
        for label in ["θ̂", "θ̇"]:
            self.assertGreater(ink_rows(plot.typeset(label)), 1.15 * plain, label)


class Draw(unittest.TestCase):
    FIGURE = {
        "name": "fig9-9_test", "title": "θ̂ and θ̇",
        "axes": [{"title": "estimate", "xlabel": "t [s]", "ylabel": "θ̇ [rad/s]", "ylim": [-1.0, 2.0],
                  "series": [{"label": "θ̂", "x": [0, 1, 2], "y": [0, 50, 1], "style": "dotted", "color": "blue"},
                             {"label": "p", "x": [0, 1, 2], "y": [0, None, 1], "style": "line"}]}],
    }

    def setUp(self):
        self.fig = plot.draw(self.FIGURE)
        self.ax = self.fig.axes[0]

    def tearDown(self):
        plot.plt.close(self.fig)

    def test_labels_reach_the_drawing_typeset(self):
        self.assertEqual(self.ax.get_ylabel(), r"$\dot{\theta}$ [rad/s]")
        legend = [t.get_text() for t in self.ax.get_legend().get_texts()]
        self.assertEqual(legend, [r"$\hat{\theta}$", "p"])
        self.assertEqual(self.fig._suptitle.get_text(), r"$\hat{\theta}$ and $\dot{\theta}$")

    def test_colour_style_and_y_range_as_in_the_file(self):
        dotted, line = self.ax.get_lines()
        self.assertEqual(matplotlib.colors.to_hex(dotted.get_color()), "#0000ff")
        self.assertEqual(dotted.get_linestyle(), ":")
        self.assertGreater(dotted.get_linewidth(), line.get_linewidth())
        self.assertEqual(self.ax.get_ylim(), (-1.0, 2.0))  # the spike to 50 clipped, as the file says


class JapaneseAroundMath(unittest.TestCase):
    """A label with an accent and Japanese (--lang ja: "e = x - x̂、極 -1"): mathtext draws the text
    around the math in the first font family only, so the label must take the CJK family first
    (the Japanese otherwise became empty boxes); a label without Japanese keeps matplotlib's font."""

    def test_cjk_family_first_only_where_needed(self):
        if not plot._CJK_FAMILY:
            self.fail("no CJK font installed: ./workbench installs fonts-ipafont-gothic")
        fig = plot.draw({"title": "e = x - x̂、極 -1", "axes": [{"title": "x̂ (estimate)", "series": []}]})
        try:
            self.assertEqual(fig._suptitle.get_fontfamily()[0], plot._CJK_FAMILY)
            self.assertEqual(fig.axes[0].title.get_fontfamily()[0], "DejaVu Sans")
        finally:
            plot.plt.close(fig)


class OnlyChanged(unittest.TestCase):
    def test_only_figures_newer_than_their_image_are_drawn_again(self):
        with tempfile.TemporaryDirectory() as tmp:
            fig = pathlib.Path(tmp) / "fig1-1_a.json"
            fig.write_text(json.dumps(Draw.FIGURE), encoding="utf-8")
            png = fig.with_suffix(".png")
            self.assertEqual(plot.main([tmp]), 0)
            os.utime(png, (1e9, 1e9))  # an image older than its figure file: drawn again
            os.utime(fig, (1e9 + 10, 1e9 + 10))
            self.assertEqual(plot.main(["--only-changed", tmp]), 0)
            self.assertGreater(png.stat().st_mtime, 1e9 + 10)
            os.utime(png, (1e9 + 20, 1e9 + 20))  # newer than its figure file: left as it is
            self.assertEqual(plot.main(["--only-changed", tmp]), 0)
            self.assertEqual(png.stat().st_mtime, 1e9 + 20)
            self.assertEqual(plot.main([tmp]), 0)  # without the option: every figure
            self.assertGreater(png.stat().st_mtime, 1e9 + 20)


class Index(unittest.TestCase):
    COURSE_MAP = "ch04_time_response\t4 (4-1..4-3)\tシステムの時間応答 / time response\n" \
                 "ch05_stability\t5 (5-1..5-3)\t安定性 / stability\n"

    @staticmethod
    def figure(name, program, section, title, order):
        return {"name": name, "title": name + " title", "axes": [],
                "place": {"program": program, "section": section, "section_title": title, "order": order}}

    def test_page_in_the_lectures_order(self):
        with tempfile.TemporaryDirectory() as tmp:
            folder = pathlib.Path(tmp) / "figs"
            folder.mkdir()
            (pathlib.Path(tmp) / "course_map.tsv").write_text(self.COURSE_MAP, encoding="utf-8")
            # Written in an order the page must not keep: ch05 first, ch04's second figure first.
            figs = [self.figure("fig5-1_impulse", "ch05_stability", "5-1", {"en": "Stability", "ja": "安定性"}, 1),
                    self.figure("ex4-2_three_ways", "ch04_time_response", "演習4", {"en": "Exercise 4", "ja": "演習4"}, 2),
                    self.figure("fig4-1_step", "ch04_time_response", "4-1", {"en": "First order", "ja": "1次系"}, 1)]
            for f in figs:
                (folder / (f["name"] + ".json")).write_text(json.dumps(f, ensure_ascii=False), encoding="utf-8")
            (folder / "not_a_figure.json").write_text("[1, 2]", encoding="utf-8")
            index = pathlib.Path(tmp) / "index.html"
            self.assertEqual(figure_index.main([str(index), str(pathlib.Path(tmp) / "course_map.tsv"), str(folder)]), 0)
            page = index.read_text(encoding="utf-8")
        marks = ["ch04_time_response", "4-1 1次系", "<b>図 4-1</b> fig4-1_step title", 'src="figs/fig4-1_step.png"',
                 "演習4", "<b>演習 4-2</b>", 'src="figs/ex4-2_three_ways.png"',
                 "ch05_stability", "5-1 安定性", "<b>図 5-1</b>", 'src="figs/fig5-1_impulse.png"']
        at = [page.find(m) for m in marks]
        self.assertNotIn(-1, at, [m for m, a in zip(marks, at) if a < 0])
        self.assertEqual(at, sorted(at))
        self.assertEqual(page.count("<img "), 3)
        self.assertIn('<span class="en">/ First order</span>', page)

    def test_figure_numbers_from_names(self):
        self.assertEqual(figure_index.figure_number("fig4-1_first_order_step"), "図 4-1")
        self.assertEqual(figure_index.figure_number("ex6-3_pid_tuning"), "演習 6-3")
        self.assertEqual(figure_index.figure_number("figure_A_B"), "")
        self.assertEqual(figure_index.figure_number("bode_rates"), "")


if __name__ == "__main__":
    unittest.main()
