"""tools/plot_study.py: in a sweep a value of the line factor has one colour in every panel, the
legend is drawn once, for the figure, and the plot is written as PNG and SVG."""
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

TOOLS = pathlib.Path(__file__).resolve().parents[2] / "tools"
sys.path.insert(0, str(TOOLS))
import plot_study  # noqa: E402

# Two panels whose lines come in different orders, one panel lacking a value ("ice").
TABLE = """run,case,runway.SURFACE,airplane.VF0 [kt],status,message,DIST [ft],wall_time_s
0,a.json,wet,100,stopped,,2000,1
1,a.json,wet,120,stopped,,2500,1
2,a.json,dry,100,stopped,,1000,1
3,a.json,dry,120,stopped,,1300,1
4,b.json,ice,100,stopped,,5000,1
5,b.json,dry,100,stopped,,1100,1
6,b.json,dry,120,did not stop,did not stop by t = 150 s,,1
7,b.json,wet,100,stopped,,2100,1
"""


class SweepTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp()
        self.table = os.path.join(self.folder, "table.csv")
        pathlib.Path(self.table).write_text(TABLE)

    def figure(self):
        args = type("Args", (), {"x": "airplane.VF0", "y": "DIST", "line": "runway.SURFACE", "panel": "case", "title": None})
        return plot_study.sweep(args, *plot_study.read_table(self.table))

    def test_a_value_has_one_colour_in_every_panel(self):
        fig = self.figure()
        colours = {}
        for ax in fig.axes:
            for line in ax.get_lines():
                colours.setdefault(line.get_gid(), set()).add(line.get_color())
        self.assertEqual(set(colours), {"wet", "dry", "ice"})
        for value, seen in colours.items():
            self.assertEqual(len(seen), 1, value)
        self.assertEqual(len({next(iter(c)) for c in colours.values()}), 3)  # three values, three colours

    def test_the_legend_is_drawn_once_with_every_value(self):
        fig = self.figure()
        self.assertEqual(len(fig.legends), 1)
        self.assertTrue(all(ax.get_legend() is None for ax in fig.axes))
        self.assertEqual([t.get_text() for t in fig.legends[0].get_texts()], ["wet", "dry", "ice"])
        self.assertIn("1 runs without a value left out", fig._suptitle.get_text())

    def test_png_and_svg_are_written(self):
        out = os.path.join(self.folder, "distance")
        subprocess.run([sys.executable, str(TOOLS / "plot_study.py"), self.table, out, "--x", "airplane.VF0",
                        "--y", "DIST", "--line", "runway.SURFACE", "--panel", "case"], check=True, capture_output=True)
        self.assertTrue(pathlib.Path(out + ".png").read_bytes().startswith(b"\x89PNG"))
        self.assertIn(b"<svg", pathlib.Path(out + ".svg").read_bytes()[:1000])


if __name__ == "__main__":
    unittest.main()
