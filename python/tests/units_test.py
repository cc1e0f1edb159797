"""Results in the units asked for, against hand conversions from the units' definitions
(support.py: the nautical mile, the inch, the pound, standard gravity)."""

import unittest

import numpy

import skidflow
from support import F111, IN_PER_FT, IN_PER_S_PER_KT, PA_PER_PSI


class UnitsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        case = skidflow.load(F111)
        # A short run is enough for the units: 2 s of the stop, rk4-free default solver.
        cls.declared = case.run(t_end=2)
        cls.asked = case.run(t_end=2, units={"VF": "kt", "XF": "ft", "PB": "psi", "FB": "kN"},
                             record=["FB"])

    def test_the_declared_units_are_the_recorded_ones(self):
        self.assertEqual(self.declared.units["VF"], "in/s")
        self.assertEqual(self.declared.units["XF"], "in")
        self.assertEqual(self.declared.units["PB"], "psi")

    def test_knots(self):
        self.assertEqual(self.asked.units["VF"], "kt")
        numpy.testing.assert_allclose(self.asked["VF"], self.declared["VF"] / IN_PER_S_PER_KT, rtol=1e-15)
        # The case lands at 140 kt (diagrams/airplane_flywheel.json: VREF, the initial VF0).
        self.assertAlmostEqual(self.asked["VF"][0], 140.0, delta=140.0 * 1e-14)

    def test_feet(self):
        numpy.testing.assert_allclose(self.asked["XF"], self.declared["XF"] / IN_PER_FT, rtol=1e-15)

    def test_psi_is_the_declared_unit_so_the_bits_are_kept(self):
        self.assertTrue(numpy.array_equal(self.asked["PB"], self.declared["PB"]))

    def test_a_pressure_in_kilopascal(self):
        run = skidflow.load(F111).run(t_end=2, units={"PB": "kPa"})
        numpy.testing.assert_allclose(run["PB"], self.declared["PB"] * PA_PER_PSI / 1000.0, rtol=1e-14)
        self.assertGreater(self.declared["PB"].max(), 1000.0)  # the pilot's ramp to 2800 psi is under way

    def test_a_force_in_kilonewton(self):
        # 1 lbf = 0.45359237 kg * 9.80665 m/s^2 = 4.4482216152605 N.
        fb_lbf = skidflow.load(F111).run(t_end=2, record=["FB"])["FB"]
        numpy.testing.assert_allclose(self.asked["FB"], fb_lbf * 0.45359237 * 9.80665 / 1000.0, rtol=1e-14)

    def test_a_unit_of_another_dimension_is_refused_before_the_run(self):
        with self.assertRaises(skidflow.InputError) as raised:
            skidflow.load(F111).run(units={"VF": "psi", "XF": "furlong"})
        message = str(raised.exception)
        self.assertIn("2 problems in the input", message)
        self.assertIn("units['VF'] = 'psi': 'VF' is in in/s", message)
        self.assertIn("units['XF'] = 'furlong'", message)

    def test_record_takes_diagram_runs_spelling(self):
        # record=["VF:kt"], as diagram_run --record VF:kt: the case's VF is recorded in knots,
        # not twice; a signal the case does not record is added in the unit given.
        run = skidflow.load(F111).run(t_end=2, record=["VF:kt", "FB:kN"])
        self.assertEqual(run.units["VF"], "kt")
        self.assertEqual(run.units["FB"], "kN")
        self.assertEqual(run.signals.count("VF"), 1)
        numpy.testing.assert_allclose(run["VF"], self.declared["VF"] / IN_PER_S_PER_KT, rtol=1e-15)
        numpy.testing.assert_allclose(run["FB"], self.asked["FB"], rtol=1e-15)

    def test_a_recorded_unit_of_another_dimension_is_refused(self):
        with self.assertRaises(skidflow.InputError) as raised:
            skidflow.load(F111).run(t_end=2, record=["VF:psi"])
        self.assertIn("record VF:psi: 'VF' is in in/s", str(raised.exception))


if __name__ == "__main__":
    unittest.main()
