"""The Python module against the command line: the same numbers by the same code."""
import json
import os
import subprocess
import tempfile

import numpy as np
import pytest

import truckopt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXE = os.environ.get("TRUCKOPT_EXE", os.path.join(ROOT, "build", "bin", "truckopt"))
RADIAL_STUDY = os.path.join(ROOT, "results", "radial-truck", "study.yaml")

# What differs between two runs of one case: when and how fast it ran, and by which build.
VOLATILE = {"wall_time_s", "tool"}


def cli_summary(*args):
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([EXE, "simulate", *args, "--no-figures", "--out", os.path.join(d, "run")], check=True,
                       stdout=subprocess.DEVNULL)
        with open(os.path.join(d, "run", "summary.json")) as f:
            return json.load(f)


def test_simulate_equals_the_cli_summary_to_the_last_digit():
    summary, histories = truckopt.simulate(truckopt.Case("radial", set={"run.speed": "40 mph"}))
    cli = cli_summary("radial", "--set", "run.speed=40 mph")
    assert {k: v for k, v in summary.items() if k not in VOLATILE} == {k: v for k, v in cli.items() if k not in VOLATILE}
    # Named, unit-suffixed columns over the run's own samples.
    assert histories["time_s"][0] == 0.0
    assert np.isclose(histories["distance_m"][-1], 40 * 0.44704 * histories["time_s"][-1], rtol=1e-6)
    assert histories["ws1_aoa_rad"].max() == pytest.approx(summary["wheelsets"][0]["peak_aoa_rad"], rel=0.02)


def test_a_case_from_a_dict_and_its_keys_by_path():
    case = truckopt.Case("baseline").set("track.degree_of_curve", "3 deg")
    assert case.name.endswith("(with track.degree_of_curve=3 deg)")  # as the CLI titles it
    assert "radius: 582.19" in case.resolved()  # R = 50 ft / sin(1.5 deg)
    yaml = pytest.importorskip("yaml")
    as_dict = yaml.safe_load(truckopt.Case("radial").resolved())  # on/off come back as True/False
    as_dict["run"]["speed"] = "40 mph"  # units as strings, as in the files
    summary, _ = truckopt.simulate(truckopt.Case(as_dict))
    assert summary["speed_mps"] == pytest.approx(40 * 0.44704, rel=1e-12)


def test_an_input_error_is_the_clis_line_with_its_key():
    with pytest.raises(truckopt.InputError) as e:
        truckopt.simulate(truckopt.Case("radial", set={"run.speed": "fast"}))
    assert "run.speed" in str(e.value)
    assert e.value.key == "run.speed"
    with pytest.raises(truckopt.InputError, match="did you mean 'worn'"):
        truckopt.Case("wron")


def test_stability_gives_the_critical_speed_and_its_mode():
    v = truckopt.stability(truckopt.Case("baseline"))
    assert v["status"] == "found"
    assert 10 < v["speed_m_s"] < 60
    assert "carbody" in v["mode"]


def test_the_modes_cross_at_the_critical_speed():
    case = truckopt.Case("baseline")
    v = truckopt.stability(case)["speed_m_s"]
    below, above = truckopt.modes(case, [0.8 * v, 1.2 * v])
    # Least stable first: damped below the critical speed, growing above it.
    assert below["modes"][0]["real_per_s"] < 0 < above["modes"][0]["real_per_s"]
    assert len(below["modes"]) > 10 and below["modes"][0]["description"]


def test_contact_gives_the_table_from_the_measured_profiles():
    if not os.path.exists(os.path.join(ROOT, "..", "shared", "data", "profiles")):
        pytest.skip("no ../shared/data/profiles")
    t = truckopt.contact(truckopt.Case("worn"))
    assert len(t["y_m"]) == len(t["r_left_m"]) > 100
    assert np.all(np.diff(t["y_m"]) > 0)
    # The wheelset moved toward the left rail rolls on a larger radius there.
    assert t["r_left_m"][-1] > t["r_left_m"][0]
    assert "worn_high_mileage" in t["source"]


def test_a_scipy_optimisation_reaches_the_clis_bobyqa_objective_within_one_percent():
    scipy_optimize = pytest.importorskip("scipy.optimize")
    with open(os.path.join(ROOT, "results", "radial-truck", "optimize", "summary.json")) as f:
        bobyqa = json.load(f)["best_objective"]
    problem = truckopt.Problem(RADIAL_STUDY, threads=2)
    lower, upper = problem.bounds
    x0 = [0.5] * len(lower)
    best = scipy_optimize.minimize(lambda x: problem.fitness(np.clip(x, 0, 1))[0], x0, method="Powell",
                                   bounds=list(zip(lower, upper)), options={"maxfev": 400, "xtol": 1e-4, "ftol": 1e-6})
    assert best.fun <= bobyqa * 1.01, (best.fun, bobyqa)


def test_batch_fitness_equals_fitness_design_by_design():
    problem = truckopt.Problem(RADIAL_STUDY, threads=2)
    rng = np.random.default_rng(1)
    xs = rng.random((4, len(problem.bounds[0])))
    batch = problem.batch_fitness(xs)
    for x, f in zip(xs, batch):
        assert np.array_equal(problem.fitness(x), f)
