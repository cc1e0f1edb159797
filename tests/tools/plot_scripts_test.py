"""The plot scripts read each column's unit from the CSV header (issue 22), and the mu-slip plot
draws the runway's static curve from the runway diagram itself.

  /usr/bin/python3 tests/tools/plot_scripts_test.py SOURCE_DIR BUILD_DIR
"""
import math
import pathlib
import subprocess
import sys
import tempfile
import unittest

SOURCE, BUILD = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
sys.path.insert(0, str(SOURCE / "tools"))
import plot_mu_slip  # noqa: E402
import plot_strip_chart  # noqa: E402
import run_csv  # noqa: E402

RUN = BUILD / "diagram_run"
KT = 1852 / 0.0254 / 3600  # in/s per kt: the international knot (1852 m/h) and inch (0.0254 m)


def diagram_run(*arguments):
    result = subprocess.run([str(RUN), *map(str, arguments)], capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError(f"diagram_run {' '.join(map(str, arguments))} failed:\n{result.stderr}")


def ylabels_and_lines(fig):
    return {ax.get_ylabel(): [line.get_ydata() for line in ax.get_lines()] for ax in fig.axes}


class StripChartTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        folder = pathlib.Path(cls.folder.name)
        cls.declared, cls.asked = folder / "declared.csv", folder / "asked.csv"
        common = [SOURCE / "cases/f111/modulated.json", "--set", "airplane.VF0=140[kt]", "--t-end", "0.3",
                  "--evaluation", "interpreted", "--allow-no-stop", "--csv-digits", "17"]
        diagram_run(*common, "--out", cls.declared)
        diagram_run(*common, "--record", "VF:kt", "--record", "PB:kPa", "--record", "TBT:N*m",
                    "--record", "FDRAG:kN", "--record", "RUR:ft", "--out", cls.asked)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def figure(self, csv):
        return plot_strip_chart.figure(plot_strip_chart.parser().parse_args([str(csv), "unused.png"]))

    def test_the_headers_say_the_units_asked(self):
        run = run_csv.read(self.asked)
        self.assertEqual((run.unit("VF"), run.unit("PB"), run.unit("TBT"), run.unit("RUR")), ("kt", "kPa", "N*m", "ft"))
        self.assertEqual(run_csv.read(self.declared).unit("VF"), "in/s")

    def test_the_axes_are_labelled_in_the_plotted_units(self):
        labels = list(ylabels_and_lines(self.figure(self.declared)))
        self.assertEqual(labels[:6], ["speed [kt]", "slip ratio", "brake pressure [psi]", "brake torque [kip*ft]",
                                      "tire drag [kip]", "strut load [kip]"])

    def test_the_same_run_in_other_units_plots_the_same(self):
        a, b = ylabels_and_lines(self.figure(self.declared)), ylabels_and_lines(self.figure(self.asked))
        self.assertEqual(list(a), list(b))
        for label in a:
            for line_a, line_b in zip(a[label], b[label]):
                for u, v in zip(line_a, line_b):
                    self.assertAlmostEqual(u, v, delta=1e-12 * max(1.0, abs(u)), msg=label)

    def test_the_speed_starts_at_the_touchdown_speed_in_knots(self):
        speed = ylabels_and_lines(self.figure(self.declared))["speed [kt]"]
        self.assertAlmostEqual(speed[0][0], 140.0, delta=1e-9)  # airplane.VF0 = 140 kt, set above
        # WW*RUR at the start: the trim leaves the wheel rolling at the ground speed, slip ~ 0.
        self.assertAlmostEqual(speed[1][0], 140.0, delta=0.5)

    def test_a_header_without_units_is_read_as_it_is(self):
        with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
            f.write("t,VF\n0,1.5\n1,2.5\n")
        run = run_csv.read(f.name)
        self.assertIsNone(run.unit("VF"))
        self.assertEqual(run.values("VF", "kt"), [1.5, 2.5])
        pathlib.Path(f.name).unlink()

    def test_conversions_follow_the_units_table(self):
        self.assertAlmostEqual(run_csv.convert(1.0, "kt", "in/s"), KT, delta=1e-12)
        self.assertAlmostEqual(run_csv.convert(1.0, "kip*ft", "lbf*in"), 12000.0, delta=1e-9)
        self.assertAlmostEqual(run_csv.convert(2.0, "(rad/s)*(in)", "in/s"), 2.0, delta=0)
        with self.assertRaisesRegex(ValueError, "different dimensions"):
            run_csv.convert(1.0, "psi", "kt")
        with self.assertRaisesRegex(ValueError, "unknown unit 'furlong'"):
            run_csv.convert(1.0, "furlong", "in")


def hand_peak(mu0, mui, vc, gwp, speed_kt):
    """The peak over VS of the runway's MU = GW*(MUI + (MU0 - MUI)*exp(-VS/VC))*tanh(VS/VREG)
    (diagrams/runway_flywheel.json, eqs 9.5-9.7, its tables and VREG = 12 in/s, PTIRE = 150 psi),
    by a 0.001 in/s grid: an independent evaluation of the diagram's equations."""
    vf, vp = speed_kt * KT, 9 * math.sqrt(150) * KT
    gw = 1 - (1 - gwp) * min(vf / vp, 1)
    return max(gw * (mui + (mu0 - mui) * math.exp(-vs / vc)) * math.tanh(vs / 12)
               for vs in (i * 0.001 for i in range(1, 200000)))


class MuSlipTest(unittest.TestCase):
    def curve(self, surface):
        return plot_mu_slip.static_curve(RUN, "100 kt", surface, [])

    def test_the_static_curve_peaks_at_the_tables_peak(self):
        # The surfaces' rows of the diagram's tables (eqs 9.1-9.4): MU0, MUI, VC, GWP.
        for surface, row, peak in [("dry", (0.8, 0.4, 61 * 12, 1.0), 0.77702),
                                   ("wet", (0.75, 0.15, 30 * 12, 0.3), 0.25277)]:
            sr, mu, mupk = self.curve(surface)
            hand = hand_peak(*row, 100)
            self.assertAlmostEqual(hand, peak, delta=1e-5)
            # The sweep's points are 0.001 apart in slip ratio, 2.03 in/s at 100 kt: within 1e-4 of the peak.
            self.assertAlmostEqual(max(mu), hand, delta=1e-4, msg=surface)
            # MUPK, the diagram's own peak from eight creep speeds (eq 9.13), lies at or below the
            # hand peak (a 0.001 in/s grid, so within 1e-8 of the true one) and within 1 % of it.
            self.assertLessEqual(mupk, hand + 1e-8)
            self.assertGreater(mupk, 0.99 * hand)
            self.assertEqual((sr[0], sr[-1]), (0.0, 1.0))

    def test_the_plot_draws_the_curve_and_the_trajectory_coloured_by_time(self):
        with tempfile.TemporaryDirectory() as folder:
            csv = pathlib.Path(folder) / "spinup.csv"
            diagram_run(SOURCE / "cases/flywheel_spinup.json", "--t-end", "0.2", "--out", csv)
            args = plot_mu_slip.parser().parse_args([str(csv), str(pathlib.Path(folder) / "mu.png"),
                                                     "--static-speed", "100 kt", "--surface", "dry",
                                                     "--runner", str(RUN)])
            fig = plot_mu_slip.figure(args)
            ax = fig.axes[0]
            (curve,) = ax.get_lines()
            self.assertEqual(curve.get_label(), "runway, static, at 100 kt, dry")
            self.assertAlmostEqual(max(curve.get_ydata()), hand_peak(0.8, 0.4, 61 * 12, 1.0, 100), delta=1e-4)
            (trajectory,) = ax.collections
            times = trajectory.get_array()
            self.assertEqual(times[0], 0.0)
            self.assertTrue(all(a < b for a, b in zip(times, times[1:])))
            self.assertEqual(fig.axes[1].get_ylabel(), "time [s]")  # the colour bar


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
