"""The Python module gaitgen against the command-line apps it wraps (same code, same numbers), its
errors, the GIL released during simulations, and Ctrl-C.

Run by ctest (Python.Tests) with PYTHONPATH=<build>/python and GAIT_BINARY_DIR=<build>.
"""
import csv
import json
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import gaitgen

BIN = os.path.join(os.environ["GAIT_BINARY_DIR"], "apps")
SOURCE = os.environ["GAIT_SOURCE_DIR"]


def run_app(app, *args, cwd):
    return subprocess.run([os.path.join(BIN, app), *args], cwd=cwd, capture_output=True, text=True)


def read_csv(path):
    """Rows of a CSV written by the apps (a first '#' line is metadata)."""
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines))


# ---- evaluate: the kernels, as gait_eval gives them ----

def test_evaluate_matches_gait_eval(tmp_path):
    q = {"x": 0.1, "y": 0.9, "a2": 0.3, "a22": 0.1, "thA": 0.02, "thB": -0.2, "b2": 0.05}
    qd = {"x": 1.2, "a2": -0.7, "a22": 2.0}
    params = {"l_t2": 0.41}
    (tmp_path / "state.json").write_text(json.dumps({"q": q, "qd": qd, "params": params}))
    cli = run_app("gait_eval", "--model", "prosthesis", "--states", "state.json", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads(cli.stdout)["results"][0]
    r = gaitgen.evaluate("prosthesis", q, qd, params)
    for key in ("M", "h", "N", "xi", "Phi", "dPhi_dt_qd"):
        np.testing.assert_array_equal(r[key], np.array(expected[key]), err_msg=key)
    assert r["M"].shape == (7, 7) and r["Phi"].shape == (2, 7)
    assert r["kinetic_energy"] == expected["kinetic_energy"]
    np.testing.assert_array_equal(r["points"]["heel2"]["jacobian"], np.array(expected["points"]["heel2"]["jacobian"]))
    assert r["joints"]["knee2"]["angle"] == pytest.approx(0.3 - 0.1)
    assert r["names"]["coordinates"] == ["x", "y", "a2", "a22", "thA", "thB", "b2"]


def test_evaluate_takes_arrays_in_the_models_order():
    names = gaitgen.evaluate("double_pendulum")["names"]["coordinates"]
    by_name = gaitgen.evaluate("double_pendulum", {"th1": 0.4, "th2": -0.2}, {"th1": 1.0})
    by_order = gaitgen.evaluate("double_pendulum", np.array([0.4, -0.2]), [1.0, 0.0])
    assert names == ["th1", "th2"]
    np.testing.assert_array_equal(by_name["M"], by_order["M"])
    np.testing.assert_array_equal(by_name["h"], by_order["h"])


def test_evaluate_bad_input_raises_with_the_apps_message():
    with pytest.raises(gaitgen.BadInput, match="unknown coordinate 'knee'"):
        gaitgen.evaluate("prosthesis", {"knee": 0.3})
    with pytest.raises(gaitgen.BadInput, match="unknown model 'no_such_model'"):
        gaitgen.evaluate("no_such_model")
    with pytest.raises(gaitgen.BadInput, match="has 3 values"):
        gaitgen.evaluate("double_pendulum", [0.1, 0.2, 0.3])
    with pytest.raises(gaitgen.BadInput, match="q.th1 is not finite"):
        gaitgen.evaluate("double_pendulum", {"th1": float("nan")})
    assert issubclass(gaitgen.BadInput, ValueError)


# ---- the driven prosthesis, the fit, the sweep, the walk: the apps' numbers ----

def test_simulate_prosthesis_matches_prosthesis_sim(tmp_path):
    cli = run_app("prosthesis_sim", "--k", "20400", "--c", "1020", "--cycles", "10", "--out", "out", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    rows = read_csv(tmp_path / "out" / "knee.csv")
    run = gaitgen.simulate_prosthesis(k=20400, c=1020, cycles=10)
    assert run["outcome"] == "completed"
    np.testing.assert_allclose(np.degrees(run["knee_model"]), [float(r["knee_model_deg"]) for r in rows], rtol=0, atol=1e-9)
    assert run["rms_deg"] == pytest.approx(13.7, abs=0.05)
    assert run["section"].shape == (11, 3)
    assert set(("t", "a22", "knee2")) <= set(run["trajectory"])


def test_model_selects_the_prosthesis_description(tmp_path):
    """model= is the apps' --model: the single-axis knee, driven, as prosthesis_sim gives it; its k, c
    default to params/prosthesis_single_axis.yaml; the walker takes it too; an unknown name is bad input."""
    cli = run_app("prosthesis_sim", "--model", "prosthesis_single_axis", "--cycles", "2", "--out", "out", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    rows = read_csv(tmp_path / "out" / "knee.csv")
    run = gaitgen.simulate_prosthesis(cycles=2, model="prosthesis_single_axis")
    assert (run["k"], run["c"]) == (20, 1)  # N m/rad, N m s/rad
    assert "thA" not in run["trajectory"]
    np.testing.assert_allclose(np.degrees(run["knee_model"]), [float(r["knee_model_deg"]) for r in rows], rtol=0, atol=1e-9)
    w = gaitgen.walk(strides=1, model="prosthesis_single_axis")
    assert "thA" not in w["trajectory"] and "knee2" in w["trajectory"]
    with pytest.raises(gaitgen.BadInput, match="prosthesis_single_axis"):
        gaitgen.simulate_prosthesis(cycles=1, model="no_such_knee")


def test_simulate_prosthesis_takes_k_and_c_from_the_parameter_folder():
    run = gaitgen.simulate_prosthesis(cycles=1)
    assert (run["k"], run["c"]) == (20400, 1020)  # params/prosthesis.yaml


def test_the_events_method_chooses_the_heel_strikes():
    force_plate = gaitgen.simulate_prosthesis(cycles=1)
    kinematic = gaitgen.simulate_prosthesis(cycles=1, events_method="kinematic")
    assert "'kinematic' events" in kinematic["experiment"]
    assert kinematic["period"] != force_plate["period"]  # another pair of heel strikes bounds the cycle
    with pytest.raises(gaitgen.BadInput, match="grf_200N"):
        gaitgen.simulate_prosthesis(cycles=1, events_method="grf_200N")


def test_simulate_prosthesis_bad_input_raises():
    with pytest.raises(gaitgen.BadInput, match="missing.csv"):
        gaitgen.simulate_prosthesis(data="missing.csv")
    with pytest.raises(gaitgen.BadInput, match="k"):
        gaitgen.simulate_prosthesis(k=-5)
    with pytest.raises(gaitgen.BadInput, match="cycles"):
        gaitgen.simulate_prosthesis(cycles=0)


def test_fit_knee_matches_the_app(tmp_path):
    cli = run_app("fit_knee", "--out", "fit", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads((tmp_path / "fit" / "fit.json").read_text())
    fit = gaitgen.fit_knee()
    assert fit["converged"]
    assert fit["k"] == pytest.approx(expected["k_N_per_m"], rel=1e-9)
    assert fit["rms_deg"] == pytest.approx(expected["rms_deg"], rel=1e-9)
    assert fit["best"]["knee_model"].shape == fit["best"]["knee_measured"].shape
    k = fit["parameters"]["hydraulic_stiffness"]
    assert k["interval_lower"] == pytest.approx(expected["parameters"]["hydraulic_stiffness"]["interval_95"]["lower"], rel=1e-9)
    assert k["identified"] and not fit["parameters"]["hydraulic_damping"]["identified"]


def test_period_sweep_matches_the_app(tmp_path):
    args = dict(param="k", start=20400, stop=14000, points=4, cycles=8, transient=4)
    cli = run_app("period_sweep", "--param", "k", "--from", "20400", "--to", "14000", "--points", "4", "--cycles", "8",
                  "--transient", "4", "--out", "sweep", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    rows = read_csv(tmp_path / "sweep" / "sweep.csv")
    sweep = gaitgen.period_sweep(**args)
    np.testing.assert_array_equal(sweep["value"], [float(r["value1"]) for r in rows])
    np.testing.assert_array_equal(sweep["period"], [int(r["period"]) for r in rows])
    np.testing.assert_allclose(sweep["spread"], [float(r["spread"]) for r in rows], rtol=1e-12)
    assert sweep["outcome"] == ["completed"] * 4


def test_walk_matches_the_app(tmp_path):
    cli = run_app("walk", "--strides", "2", "--quiet", "--out", "walk", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    summary = json.loads((tmp_path / "walk" / "summary.json").read_text())
    w = gaitgen.walk(strides=2)
    assert w["outcome"] == "completed" and w["strides"] == 2
    assert w["mean_stride_time"] == pytest.approx(summary["stride_time_s"], rel=1e-12)
    assert len(w["trajectory"]["t"]) > 100


def test_walk_a_named_gait_matches_the_app(tmp_path):
    cli = run_app("walk", "--gait", "amputee_tf19", "--strides", "2", "--quiet", "--out", "walk", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    summary = json.loads((tmp_path / "walk" / "summary.json").read_text())
    w = gaitgen.walk(strides=2, gait="amputee_tf19")
    assert w["outcome"] == "completed" and w["strides"] == 2
    assert w["mean_stride_time"] == pytest.approx(summary["stride_time_s"], rel=1e-12)
    with pytest.raises(gaitgen.BadInput, match="not a named gait"):
        gaitgen.walk(gait="nobody")


def test_walk_bad_input_raises():
    with pytest.raises(gaitgen.BadInput, match="give one of"):
        gaitgen.walk(paper_g=True, eta=[0.0] * 10)
    with pytest.raises(gaitgen.BadInput, match="10 numbers"):
        gaitgen.walk(eta=[0.0] * 3)


# ---- the GIL and Ctrl-C ----

def test_simulations_release_the_gil():
    """While a walk runs in another thread, this thread keeps executing Python code."""
    done = threading.Event()
    result = {}

    def work():
        result["walk"] = gaitgen.walk(strides=4)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
    t.join()
    assert result["walk"]["outcome"] == "completed"
    assert ticks > 10000, "the main thread did not run while the walk was simulated"


def test_ctrl_c_stops_a_sweep_and_raises_keyboard_interrupt():
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        gaitgen.period_sweep(start=20400, stop=8000, points=200, cycles=60, threads=1)
    timer.join()
    # The module stays usable afterwards.
    assert gaitgen.simulate_prosthesis(cycles=1)["outcome"] == "completed"


def test_python_defaults_are_the_command_lines():
    """walk(strides=...) and simulate_prosthesis(cycles=...) default to what walk and prosthesis_sim
    --help state as their defaults (apps/command_line.hpp shows every default)."""
    import re
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        walk_help = run_app("walk", "--help", cwd=d).stdout
        sim_help = run_app("prosthesis_sim", "--help", cwd=d).stdout
    strides = int(re.search(r"--strides INT=(\d+)", walk_help).group(1))
    cycles = int(re.search(r"--cycles INT=(\d+)", sim_help).group(1))
    assert f"strides: int = {strides}" in gaitgen.walk.__doc__
    assert f"cycles: int = {cycles}" in gaitgen.simulate_prosthesis.__doc__
