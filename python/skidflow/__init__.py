"""skidflow from Python: load a case, set its parameters, run it, read the results as numpy arrays.

    import skidflow
    case = skidflow.load("cases/f111/modulated.json", set={"airplane.VF0": "130 kt"})
    case.set("runway.SURFACE", "wet")
    run = case.run(record=["VF", "WW", "PB"], units={"VF": "kt", "PB": "psi"}, rtol=1e-7)
    run.t, run["VF"], run.metrics["distance"], run.summary, run.stopped

A set value is what diagram_run's --set takes after NAME= (a number in the parameter's declared
unit, "130 kt", or a choice's name such as "wet"); a run option is one of diagram_run's
(RUN_OPTIONS: solver, rtol, atol, dt, t_end, ...), checked as the command line's are. Errors are
InputError (bad input: the message names the file, JSON pointer, block and equation, as
diagram_run's does) and SimulationError (at run time: the time and the values). A run releases
the GIL, so Python threads run cases in parallel.
"""

import io
import json
import os

from ._skidflow import CaseHandle, InputError, SimulationError, MAX_RECORDED_VALUES, RUN_OPTIONS, run_study
from ._results import Metric, Parameter, Run, Signal

__all__ = ["load", "study", "Case", "Run", "Parameter", "Signal", "Metric", "InputError", "SimulationError",
           "RUN_OPTIONS"]


def _text(name: str, value, what: str) -> str:
    """A value as diagram_run's command line would carry it: a string as written, a number in
    the shortest form that reads back to the same double."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise TypeError(f"{what} {name}: expected a number or a string, got {value!r}")
    return repr(int(value)) if isinstance(value, int) else repr(float(value))


def _set_text(name: str, value) -> str:
    return f"{name}={_text(name, value, 'set')}"


class Case:
    """A case (cases/*.json) loaded and linked, with the set values given so far."""

    def __init__(self, path, set=None):
        sets = [_set_text(name, value) for name, value in (set or {}).items()]
        self._handle = CaseHandle(os.fspath(path), sets)

    @property
    def name(self) -> str:
        return self._handle.name

    @property
    def sets(self) -> list:
        """The set values so far, as diagram_run's --set arguments."""
        return list(self._handle.sets)

    def set(self, name: str, value) -> None:
        """Sets a parameter ("instance.PARAM", or "PARAM" where one instance has it) as
        diagram_run --set does; the case is linked again at once, and stays as it was if the
        value is refused (InputError)."""
        self._handle.set(_set_text(name, value))

    def parameters(self) -> dict:
        """Every parameter of every instance, "instance.PARAM" -> Parameter."""
        return {p.pop("name"): Parameter(**p) for p in self._handle.parameters()}

    def signals(self) -> dict:
        """Every global signal, name -> Signal."""
        return {s.pop("name"): Signal(**s) for s in self._handle.signals()}

    def run(self, record=(), units=None, max_recorded_values=MAX_RECORDED_VALUES, **options) -> Run:
        """Runs the case to its stop condition or end time.

        record: signals to record besides the case's own, "NAME" or "NAME:UNIT" as
        diagram_run's --record takes them ("VF:kt"); units: signal -> unit to return it
        in ("kt", "psi", "ft"); options: diagram_run's run options by name (rtol=1e-8,
        solver="cvode", t_end=40), checked as the command line's are."""
        texts = {name: _text(name, value, "run option") for name, value in options.items()}
        return Run(self._handle.run(list(record), dict(units or {}), texts, float(max_recorded_values)))

    def __repr__(self) -> str:
        return f"<skidflow.Case {self._handle.path}{''.join(' --set ' + s for s in self.sets)}>"


def load(path, set=None) -> Case:
    """Loads and links a case; set: {"airplane.VF0": "130 kt", "runway.SURFACE": "wet"}."""
    return Case(path, set)


def study(path, jobs=None):
    """Runs a study file (studies/*.json; README "Studies") as diagram_study does, on `jobs`
    threads (default: the cores), and returns its table, a row per run (diagram_study's
    table.csv: run, the factors, status, message, the metrics, wall_time_s): a pandas
    DataFrame when pandas is importable, else a numpy structured array. The study's summary
    (diagram_study's summary.json) is the DataFrame's attrs["summary"], or the array's
    dtype.metadata["summary"]."""
    table, summary = run_study(os.fspath(path), int(jobs or os.cpu_count() or 1))
    summary = json.loads(summary)
    try:
        import pandas
    except ImportError:
        import numpy
        rows = numpy.genfromtxt(io.StringIO(table), delimiter=",", names=True, dtype=None, encoding="utf-8",
                                deletechars="", replace_space=" ", autostrip=True)
        return rows.astype(numpy.dtype(rows.dtype, metadata={"summary": summary}))
    frame = pandas.read_csv(io.StringIO(table), keep_default_na=False, na_values=[""])
    frame.attrs["summary"] = summary
    return frame
