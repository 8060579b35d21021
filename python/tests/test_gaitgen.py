"""The Python module gaitgen against the command-line apps it wraps (same code, same numbers), its
errors, the GIL released during simulations, and Ctrl-C.

Run by ctest (Python.Tests) with PYTHONPATH=<build>/python and GAIT_BINARY_DIR=<build>.
"""
import csv
import doctest
import inspect
import json
import os
import re
import signal
import subprocess
import tempfile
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


def test_a_description_file_is_compiled_and_gives_the_built_in_models_bits(tmp_path, monkeypatch):
    """model="PATH.yaml": the description compiled and loaded at run time (the apps' --model PATH.yaml);
    a copy of the built-in single-axis description gives the built-in model's knee to the last bit."""
    monkeypatch.setenv("GAIT_MODEL_CACHE", os.path.join(os.environ["GAIT_BINARY_DIR"], "model_cache"))
    copy = tmp_path / "single_axis_copy.yaml"
    with open(os.path.join(SOURCE, "models", "prosthesis_single_axis.yaml")) as f:
        copy.write_text(f.read())  # `model: prosthesis_single_axis`: its constants file is that name's
    built_in = gaitgen.simulate_prosthesis(model="prosthesis_single_axis", cycles=2)
    loaded = gaitgen.simulate_prosthesis(model=str(copy), cycles=2)
    assert loaded["outcome"] == "completed", loaded["message"]
    assert np.array_equal(loaded["knee_model"], built_in["knee_model"])
    r = gaitgen.evaluate(str(copy), {"a2": 0.3})
    assert np.array_equal(r["M"], gaitgen.evaluate("prosthesis_single_axis", {"a2": 0.3})["M"])
    with pytest.raises(gaitgen.BadInput, match="no such description file"):
        gaitgen.simulate_prosthesis(model=str(tmp_path / "missing.yaml"), cycles=1)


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


def test_tune_prosthesis_bad_input_raises_naming_the_value(tmp_path):
    for kwargs, shown in (({"designs": 30}, "designs 30"), ({"free": ["nonsense"]}, "'nonsense'"),
                          ({"ranges": {"k": (0.01, 10)}}, "outside its fit_range"), ({"gait": "nobody"}, "nobody")):
        with pytest.raises(gaitgen.BadInput) as e:
            gaitgen.tune_prosthesis(out=str(tmp_path), **kwargs)
        assert shown in str(e.value) and "\n" not in str(e.value), (kwargs, str(e.value))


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


def app_help(app):
    with tempfile.TemporaryDirectory() as d:
        return run_app(app, "--help", cwd=d).stdout


def test_python_defaults_are_the_command_lines():
    """walk(strides=...), simulate_prosthesis(cycles=...) and every fit_knee parameter that is an
    option of the app default to what the apps' --help states (runtime/interface/command_line.hpp shows every
    default)."""
    strides = int(re.search(r"--strides INT=(\d+)", app_help("walk")).group(1))
    cycles = int(re.search(r"--cycles INT=(\d+)", app_help("prosthesis_sim")).group(1))
    assert inspect.signature(gaitgen.walk).parameters["strides"].default == strides
    assert inspect.signature(gaitgen.simulate_prosthesis).parameters["cycles"].default == cycles
    fit_help = app_help("fit_knee")
    python = inspect.signature(gaitgen.fit_knee).parameters
    checked = set()
    for option, value in re.findall(r"^\s+--([a-z-]+) (?:INT|UINT|FLOAT|TEXT)=(\S+)", fit_help, re.M):
        if option == "out":
            continue  # the app's output folder: the Python result is the return value
        default = python[option.replace("-", "_")].default
        if option == "fit-window":
            assert value == "[]" and "default 0,100" in fit_help and default == (0.0, 100.0)
        elif value.startswith("["):  # a list: [k,c], or [] (not given: None in Python)
            assert (default or []) == ([] if value == "[]" else value[1:-1].split(",")), option
        elif value == "nan":
            assert default is None, option  # not given: from the data
        else:
            assert default == type(default)(value), option
        checked.add(option)
    assert {"cycles", "max-iterations", "landscape", "validation-cycle", "fit-cycles", "free", "model"} <= checked
    assert python["profiles"].default is True and "--no-profiles" in fit_help
    assert python["sensitivities"].default is False and python["fresh"].default is False


def test_every_option_of_the_fit_app_is_a_parameter():
    # --cache is process-wide in Python: gaitgen.set_model_cache
    options = set(re.findall(r"^\s+--([a-z-]+)", app_help("fit_knee"), re.M)) - {"help", "out", "cache"}
    python = {o.replace("-", "_").removeprefix("no_") for o in options}
    assert python <= set(inspect.signature(gaitgen.fit_knee).parameters), python - set(inspect.signature(gaitgen.fit_knee).parameters)
    assert {"fit_cycles", "validation_cycle", "fit_window", "profiles", "landscape", "max_iterations", "start"} <= python


# ---- the fit's options: the app's numbers ----

def test_fit_cycles_and_the_validation_cycle_are_the_apps(tmp_path):
    """fit_cycles, validation_cycle, max_iterations, landscape, fit_window and profiles reach the same
    fit as the app's options (a short fit: 3 simulated cycles, few iterations, no profiles)."""
    cli = run_app("fit_knee", "--cycles", "3", "--max-iterations", "4", "--landscape", "3", "--no-profiles",
                  "--fit-cycles", "2", "--validation-cycle", "1", "--fit-window", "10,100", "--out", "fit", cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads((tmp_path / "fit" / "fit.json").read_text())
    fit = gaitgen.fit_knee(cycles=3, max_iterations=4, landscape=3, profiles=False, fit_cycles=[2], validation_cycle=1,
                           fit_window=(10, 100))
    assert fit["k"] == pytest.approx(expected["k_N_per_m"], rel=1e-9)
    assert fit["rms_per_cycle"][0] == pytest.approx(expected["fitted_cycles"][0]["rms_deg"], rel=1e-9)
    assert fit["validation_cycle"] == expected["validation"]["cycle"] == 1
    assert fit["validation_rms_deg"] == pytest.approx(expected["validation"]["rms_deg"], rel=1e-9)
    assert fit["validation"]["rms_deg"] == pytest.approx(fit["validation_rms_deg"], rel=1e-12)
    assert np.isnan(fit["parameters"]["hydraulic_stiffness"]["interval_lower"])  # profiles off
    landscape = read_csv(tmp_path / "fit" / "fit_landscape.csv")
    assert fit["landscape"]["rms_deg"].shape == (3, 3)
    np.testing.assert_allclose(fit["landscape"]["rms_deg"].ravel(), [float(r["rms_deg"]) for r in landscape], rtol=1e-8)

    both = gaitgen.fit_knee(cycles=3, grid_points=2, max_iterations=3, landscape=0, profiles=False, fit_cycles=[1, 2])
    assert both["fit_cycles"] == [1, 2] and both["rms_per_cycle"].shape == (2,) and len(both["best_per_cycle"]) == 2
    assert both["validation_cycle"] == 0 and both["validation"] is None and np.isnan(both["validation_rms_deg"])
    assert both["landscape"] is None
    with pytest.raises(gaitgen.BadInput, match=r"^validation_cycle \(the record's events have 2 cycles\) = 3"):
        gaitgen.fit_knee(validation_cycle=3)
    with pytest.raises(gaitgen.BadInput, match=r"^fit_cycles .* = 0"):
        gaitgen.fit_knee(fit_cycles=[0])
    with pytest.raises(gaitgen.BadInput, match="start: 'ankle_damping' is not a free parameter"):
        gaitgen.fit_knee(start={"ankle_damping": 1.0})


# ---- the docstrings ----

FUNCTIONS = ["models", "set_model_cache", "evaluate", "simulate_prosthesis", "fit_knee", "period_sweep", "walk",
             "tune_prosthesis"]
APPS = {"evaluate": "gait_eval", "simulate_prosthesis": "prosthesis_sim", "fit_knee": "fit_knee",
        "period_sweep": "period_sweep", "walk": "walk", "tune_prosthesis": "tune_prosthesis"}


def sections(doc):
    """numpydoc sections: {title: lines}, the text before the first one under ''."""
    out, title, lines = {}, "", doc.splitlines()
    for i, line in enumerate(lines):
        if i + 1 < len(lines) and lines[i + 1] and set(lines[i + 1]) == {"-"} and len(lines[i + 1]) == len(line):
            title = line
            continue
        if line and set(line) == {"-"}:
            continue
        out.setdefault(title, []).append(line)
    return out


def entries(lines, indent):
    """{name: (type, description)} of numpydoc entries 'name : type' (or 'a, b : type') at `indent`."""
    out, name = {}, None
    for line in lines:
        m = re.match(" " * indent + r"(\w+(?:, \w+)*) : (.+)$", line)
        if m:
            names = m.group(1).split(", ")
            for n in names:
                out[n] = [m.group(2), ""]
            name = names
        elif name and line.startswith(" " * (indent + 4)):
            for n in name:
                out[n][1] += line.strip() + " "
        elif line.strip() and not line.startswith(" " * (indent + 4)):
            name = None
    return out


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_function_has_a_numpydoc_docstring(name):
    f = getattr(gaitgen, name)
    doc = inspect.getdoc(f)
    s = sections(doc)
    summary = [l for l in s[""] if l.strip()]
    assert summary[0].endswith(".") and len(summary[0]) <= 79, summary[0]
    if name in APPS:
        assert f"``{APPS[name]}" in " ".join(summary), "the extended summary names the app it mirrors"
    signature = inspect.signature(f)
    documented = entries(s.get("Parameters", []), 0)
    assert set(documented) == set(signature.parameters)
    for p in signature.parameters.values():
        type_, text = documented[p.name]
        if p.default is inspect.Parameter.empty:
            continue
        if p.default is None:
            assert type_.endswith("optional") and "Default" in text, p.name
        else:
            assert f"default {p.default!r}" in type_, (p.name, type_, p.default)
        assert len(text) > 20, p.name
    assert [l for l in s["Returns"] if l and not l.startswith(" ")], "the returned type"
    raises = [l for l in s["Raises"] if l and not l.startswith(" ")]
    assert raises == (["TypeError"] if name == "models" else ["BadInput"])
    assert any(l.startswith(">>> ") for l in s["Examples"])
    assert "(" in str(signature) and "->" in str(signature), "help() shows the real signature"


def test_the_module_docstring_lists_every_function():
    s = sections(gaitgen.__doc__)
    assert [l for l in s[""] if l][0].endswith(".")
    listed = [l for l in s["Routine listings"] if l and not l.startswith(" ")]
    assert listed == FUNCTIONS + ["BadInput"]
    assert "Examples" in s


def returned_keys(doc):
    return set(entries(sections(doc)["Returns"], 4))


def test_the_documented_keys_are_the_returned_ones():
    results = {
        "evaluate": gaitgen.evaluate("double_pendulum"),
        "simulate_prosthesis": gaitgen.simulate_prosthesis(cycles=1),
        "period_sweep": gaitgen.period_sweep(start=20400, stop=14000, points=2, cycles=4, transient=2),
        "walk": gaitgen.walk(strides=1),
        "fit_knee": gaitgen.fit_knee(cycles=2, grid_points=0, max_iterations=1, landscape=2, profiles=False),
    }
    for name, result in results.items():
        assert returned_keys(inspect.getdoc(getattr(gaitgen, name))) == set(result), name
    best = results["fit_knee"]["best"]
    assert set(best) == returned_keys(gaitgen.simulate_prosthesis.__doc__) - {"k", "c"}
    assert set(results["fit_knee"]["landscape"]) == {"x", "y", "xs", "ys", "rms_deg"}


def test_the_docstrings_examples_run():
    finder, runner = doctest.DocTestFinder(recurse=False), doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    tests = [t for name in FUNCTIONS for t in finder.find(getattr(gaitgen, name), name, globs={"gaitgen": gaitgen})]
    tests += finder.find(gaitgen, "gaitgen", globs={})
    assert len([t for t in tests if t.examples]) == len(FUNCTIONS) + 1
    for t in tests:
        runner.run(t)
    assert runner.failures == 0


# ---- errors from Python: one line, the Python names ----

@pytest.mark.parametrize("call, parameter, shown", [
    (lambda: gaitgen.fit_knee(k_start="abc"), "k_start", "'abc'"),
    (lambda: gaitgen.walk(strides="x"), "strides", "'x'"),
    (lambda: gaitgen.simulate_prosthesis(cycles=2.5), "cycles", "2.5"),
    (lambda: gaitgen.period_sweep(points="4"), "points", "'4'"),
    (lambda: gaitgen.fit_knee(fit_cycles=["a"]), "fit_cycles", "['a']"),
    (lambda: gaitgen.evaluate("prosthesis", None, None, 3), "params", "3"),
    (lambda: gaitgen.evaluate("prosthesis", q="abc"), "q", "'abc'"),
    (lambda: gaitgen.fit_knee(threads=-1), "threads", "-1"),
])
def test_a_wrong_type_is_bad_input_naming_the_parameter(call, parameter, shown):
    with pytest.raises(gaitgen.BadInput) as e:
        call()
    message = str(e.value)
    assert "\n" not in message and re.search(rf"\b{parameter}\b", message) and shown in message, message


def test_a_wrong_name_stays_a_type_error_in_one_line():
    with pytest.raises(TypeError, match=r"^walk\(\): got an unexpected keyword argument 'stride'$"):
        gaitgen.walk(stride=2)


def test_messages_name_the_python_parameters_not_the_apps_options():
    cases = [
        (lambda: gaitgen.simulate_prosthesis(cycles=1, model="no_such_knee"), r"^model 'no_such_knee' is not"),
        (lambda: gaitgen.walk(gait="nobody"), r"^gait 'nobody' is not a named gait"),
        (lambda: gaitgen.walk(paper_g=True, eta=[0.0] * 10), r"^give one of eta, eta_file, state_file and paper_g$"),
        (lambda: gaitgen.walk(strides=1, cpg_phase=-0.5), r"^cpg_phase = -0.5 is outside the allowed range \[0, 1\)$"),
        (lambda: gaitgen.simulate_prosthesis(cycles=1, hip_y_scale=5), r"^hip_y_scale = 5 is outside"),
        (lambda: gaitgen.simulate_prosthesis(cycles=1, harmonics=0), r"^harmonics = 0 is outside"),
        (lambda: gaitgen.fit_knee(max_iterations=-1), r"^max_iterations = -1 is outside"),
        (lambda: gaitgen.fit_knee(free=[]), r"no free parameter \(free\)"),
    ]
    for call, message in cases:
        with pytest.raises(gaitgen.BadInput, match=message) as e:
            call()
        assert "--" not in str(e.value)
    cli = run_app("prosthesis_sim", "--model", "no_such_knee", cwd=SOURCE)
    assert cli.returncode == 2 and "--model 'no_such_knee'" in cli.stderr  # the app names its option
