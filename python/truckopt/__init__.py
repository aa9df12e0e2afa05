"""truckopt from Python: cases, curve entries, critical speeds and a study's curving problem,
by the same code as the command line (the native module _truckopt).

    import truckopt
    case = truckopt.Case("radial", set={"run.speed": "40 mph"})
    summary, histories = truckopt.simulate(case)
    print(summary["peak_flange_force_N"], histories["ws1_aoa_rad"].max())

Errors are truckopt.InputError (a ValueError) with the CLI's one-line message; its .key
names the case key.
"""
import json
import os

import numpy as np

from . import _truckopt

__all__ = ["Case", "InputError", "Problem", "contact", "modes", "simulate", "stability"]


class InputError(ValueError):
    """Bad input, as the CLI's exit code 2: the message names file, line and key."""

    def __init__(self, message, key=""):
        super().__init__(message)
        self.key = key


def _translated(call, *args, **kwargs):
    try:
        return call(*args, **kwargs)
    except _truckopt.InputError as e:
        message, key = e.args if len(e.args) == 2 else (str(e), "")
        raise InputError(message, key) from None


class Case:
    """A case: a catalog name ("baseline", "radial", ...), a case file, or a dict in the
    YAML's structure (values with units as strings, "2.46 ft"). `set` overrides keys by
    their documented paths ("run.speed": "40 mph"), as --set does."""

    def __init__(self, source="baseline", set=None, directory="."):
        if isinstance(source, dict):
            self._case = _translated(_truckopt._case_from_text, json.dumps(source), os.path.abspath(directory))
        else:
            self._case = _translated(_truckopt._load_case, str(source))
        for key, value in (set or {}).items():
            self.set(key, value)

    def set(self, key, value):
        """Overrides `key` (a documented path); numbers in SI or strings with a unit."""
        text = json.dumps(value) if isinstance(value, (list, dict)) else str(value)
        _translated(self._case.set, key, text)
        return self

    @property
    def name(self):
        return _translated(lambda: self._case.name)

    def resolved(self):
        """The case as config.resolved.yaml writes it: every parameter in SI."""
        return _translated(self._case.resolved)


def simulate(case):
    """Runs the curve entry: (summary, histories). The summary is the dict summary.json
    holds; the histories a numpy structured view, one field per unit-suffixed column
    (time_s, distance_m, ws1_aoa_rad, ...), over one array the run filled (no copy)."""
    summary, data, names = _translated(_truckopt._simulate, case._case)
    dtype = np.dtype({"names": names, "formats": [np.float64] * len(names)})
    return json.loads(summary), data.view(dtype).reshape(-1)


def stability(case):
    """The case's critical speed as its `stability` section asks (linear by default):
    {speed_m_s, status, frequency_Hz, mode}."""
    return _translated(_truckopt._stability, case._case)


def modes(case, speeds):
    """The linear modes on tangent track at each speed (m/s), least stable first:
    [{speed_m_s, modes: [{real_per_s, imag_per_s, frequency_Hz, damping_ratio,
    description}]}], the root loci `truckopt stability` writes to eigen.csv."""
    return _translated(_truckopt._modes, case._case, [float(v) for v in speeds])


def contact(case):
    """The case's contact table as numpy arrays by column (y_m, r_left_m, r_right_m,
    delta_left_rad, delta_right_rad, roll_rad) and its source: built from the case's
    profiles (contact.type profiles, e.g. Case("worn").set("contact.wheel", "my.prw")),
    or its analytic wheel, or read from its table file."""
    return _translated(_truckopt._contact, case._case)


class Problem:
    """A study's curving problem (optimize or pareto), as its solver sees it: designs in the
    unit box (`bounds`), `fitness(x)` the objectives then constraints g <= 0,
    `batch_fitness(X)` many designs on `threads` threads with the GIL released."""

    def __init__(self, study, set=(), threads=0):
        self._p = _translated(_truckopt._open_problem, str(study), [f"{k}={v}" for k, v in dict(set).items()]
                              if isinstance(set, dict) else list(set), threads)

    @property
    def bounds(self):
        return self._p.bounds

    @property
    def variables(self):
        return self._p.variables

    @property
    def threads(self):
        return self._p.threads

    def fitness(self, x):
        return np.asarray(_translated(self._p.fitness, list(map(float, x))))

    def batch_fitness(self, xs):
        return np.asarray(_translated(self._p.batch_fitness, [list(map(float, x)) for x in xs]))

    def values(self, x):
        """The design's variables in SI."""
        return dict(zip(self.variables, self._p.values(list(map(float, x)))))
