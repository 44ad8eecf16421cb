# SPDX-License-Identifier: GPL-3.0-or-later
"""The resetlab module against the command line: the same metrics as `resetlab analyze --json`,
the same responses as `resetlab frf` and runs as `resetlab simulate`; the design reader's messages
as ValueErrors; the round trip of a design; Ctrl-C, threads and memory."""
import _thread
import csv
import hashlib
import io
import json
import math
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import resetlab

BINARY = os.environ["RESETLAB_BINARY"]
SOURCE = os.environ["RESETLAB_SOURCE_DIR"]
SANITIZED = os.environ.get("RESETLAB_SANITIZED_BUILD") == "1"
SECOND_STAGE = os.path.join(SOURCE, "tests", "data", "second_stage.json")
HIGS = os.path.join(SOURCE, "resources", "examples", "higs_design.json")


def command(*args):
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)  # the binary has its sanitizer linked in
    return subprocess.run([BINARY, *args], check=True, capture_output=True, text=True, env=env).stdout


def at(obj, path):
    for key in path.split("."):
        obj = obj[key]
    return obj


@pytest.fixture(scope="module")
def paper():
    return resetlab.study(resetlab.paper_design())


@pytest.mark.parametrize("design_file", [None, SECOND_STAGE, HIGS], ids=["paper", "second_stage", "higs"])
def test_metrics_are_those_of_analyze_json(design_file, paper):
    expected = json.loads(command("analyze", "--json", *([design_file] if design_file else [])))
    study = paper if design_file is None else resetlab.study(resetlab.load_design(design_file))
    assert set(study.metrics) == set(expected["controllers"])
    for name, metrics in study.metrics.items():
        assert len(metrics) >= 19  # 21 in the table; a linear loop has no harmonics
        for metric_id, value in metrics.items():
            want = at(expected["controllers"][name], metric_id)
            if isinstance(value, float):
                assert want == pytest.approx(value, rel=1e-12, abs=0.0), (name, metric_id)
            else:
                assert want == value, (name, metric_id)
        stability = study.stability[name]
        assert stability["h_beta"] == expected["controllers"][name]["stability"]["h_beta"]
        assert stability["reason"]
        for key in ("certificates", "circle_criterion_detail", "h_beta_lmi"):
            assert stability[key] == expected["controllers"][name]["stability"][key], (name, key)


def test_the_question_of_the_readme(paper):
    b = paper.metrics["reset_b"]
    assert b["crossover_hz"] == pytest.approx(200.0, rel=1e-6)
    assert b["phase_margin_deg"] == pytest.approx(45.0, abs=1e-6)
    assert b["gamma"] is not None and -1.0 < b["gamma"] < 1.0


def test_frf_is_that_of_the_command_line(paper):
    hz = np.array([10.0, 150.0, 1000.0])
    rows = list(csv.DictReader(io.StringIO(command("frf", "--controller", "reset_a", "--response", "loop",
                                                   "--hz", "10,150,1000"))))
    values = paper.frf("reset_a", "loop", hz=hz)
    assert values.dtype == np.complex128 and values.shape == (3,)
    for v, row in zip(values, rows):
        assert v.real == pytest.approx(float(row["re"]), rel=1e-9)
        assert v.imag == pytest.approx(float(row["im"]), rel=1e-9)
    # At the design crossover |L_DF| = 1 (the gain rule), and S = 1/(1 + L).
    at_crossover = paper.frf("reset_a", hz=[150.0])[0]
    assert abs(at_crossover) == pytest.approx(1.0, rel=1e-6)
    s = paper.frf("reset_a", "sensitivity", hz=[150.0])[0]
    assert s == pytest.approx(1.0 / (1.0 + at_crossover), rel=1e-12)


def test_simulate_is_that_of_the_command_line(paper):
    run = paper.simulate("reset_b", "noise")
    rows = list(csv.DictReader(io.StringIO(command("simulate", "--controller", "reset_b", "--case", "noise"))))
    assert len(rows) == len(run["t"])
    for i in (0, 1, len(rows) // 2, len(rows) - 1):
        for key in ("t", "r", "y", "e", "u"):
            assert run[key][i] == pytest.approx(float(rows[i][key]), rel=1e-9, abs=1e-300), (i, key)
        assert bool(run["reset"][i]) == (rows[i]["reset"] == "1")
    np.testing.assert_array_equal(run["e"], run["r"] - run["y"])
    reset_rows = [float(row["t"]) for row in rows if row["reset"] == "1"]
    assert len(run["reset_times"]) == len(reset_rows) > 0
    np.testing.assert_allclose(run["reset_times"], reset_rows, rtol=1e-9)
    assert np.allclose(np.diff(run["t"]), 1.0 / 20000.0)
    assert not run["diverged"]


def test_identified_and_harmonics_are_arrays(paper):
    ident = paper.identified("reset_a")
    assert ident["hz"].shape == ident["sensitivity"].shape
    assert max(ident["resets_per_period"]) == paper.metrics["reset_a"]["harmonics.max_resets_per_period"]
    h = paper.harmonics("reset_a")
    peak_db = 20.0 * math.log10(np.max(h["pseudo_sensitivity"]))
    assert peak_db == pytest.approx(paper.metrics["reset_a"]["harmonics.pseudo_sensitivity_peak_db"], abs=1e-9)
    with pytest.raises(resetlab.InputError, match="linear"):
        paper.harmonics("pid")


def test_a_design_round_trips_through_the_one_reader():
    design = resetlab.paper_design()
    d = design.to_dict()
    assert d["schema"] == "resetlab.design/1"
    again = resetlab.Design.from_dict(d)
    assert again == design
    with open(os.path.join(SOURCE, "resources", "examples", "paper_design.json"), encoding="utf-8") as f:
        assert resetlab.Design.from_dict(json.load(f)) == design
    assert design.controllers == ["pid", "reset_a", "reset_b"]
    edited = design.with_parameters("reset_b", gamma=-0.3)
    assert edited.controller("reset_b")["gamma"] == -0.3
    assert design.controller("reset_b")["gamma"] == "auto"  # the original is untouched


def test_bad_input_is_a_value_error_naming_the_key():
    design = resetlab.paper_design()
    with pytest.raises(ValueError, match=r"controllers\[2\]\.alpha must be > 0"):
        design.with_parameters("reset_b", alpha=-1.0)
    with pytest.raises(resetlab.InputError, match=r"unknown key controllers\[2\]\.gama"):
        design.with_parameters("reset_b", gama=0.1)
    with pytest.raises(ValueError, match="no controller named 'reset_c'"):
        design.with_parameters("reset_c", gamma=0.1)
    with pytest.raises(ValueError, match="schema"):
        resetlab.Design.from_dict({"schema": "something else"})
    with pytest.raises(ValueError, match="must be JSON"):
        resetlab.Design.from_dict({"schema": "resetlab.design/1", "x": {1, 2}})
    with pytest.raises(ValueError, match="no such file|cannot"):
        resetlab.load_design("/nonexistent/design.json")
    with pytest.raises(ValueError, match="'frequency', 'harmonics', 'time', 'identification'"):
        resetlab.study(design, parts=["frequency", "bode"])
    with pytest.raises(ValueError, match="hz must hold finite frequencies > 0 Hz, got 0"):
        resetlab.study(design, parts=["frequency"]).frf("pid", hz=[0.0])


def test_a_controller_that_cannot_be_computed_is_none_and_says_why():
    design = resetlab.paper_design().with_parameters("reset_b", phase_margin_deg=89.0)
    s = resetlab.study(design, parts=["frequency"])
    assert s.errors["reset_b"] and s.errors["pid"] is None
    assert all(v is None for v in s.metrics["reset_b"].values())
    with pytest.raises(resetlab.DesignError):
        s.frf("reset_b", hz=[100.0])


def test_progress_is_reported_up_to_the_total():
    seen = []
    resetlab.study(resetlab.paper_design(), parts=["frequency", "time"], progress=lambda k, n: seen.append((k, n)))
    assert seen and seen[-1] == (2, 2)
    assert [k for k, _ in seen] == sorted(k for k, _ in seen)


def long_identification():
    d = resetlab.paper_design().to_dict()
    d["scenario"]["identification"].update(points=2000, settle_s=4.0)  # seconds of work, not tenths
    return resetlab.study(resetlab.Design.from_dict(d), parts=["frequency", "identification"])


def long_tune():
    return resetlab.tune(resetlab.paper_design(), "reset_b", budget=100000)


@pytest.mark.parametrize("work", [long_identification, long_tune], ids=["identification", "tune"])
def test_ctrl_c_stops_long_work(work):
    limit = 1.0 if SANITIZED else 0.1
    interrupted = []

    def interrupt():
        time.sleep(0.3)
        interrupted.append(time.monotonic())
        _thread.interrupt_main()

    interrupter = threading.Thread(target=interrupt)
    interrupter.start()
    with pytest.raises(KeyboardInterrupt):
        work()
    interrupter.join()
    latency = time.monotonic() - interrupted[0]
    assert latency < limit, f"KeyboardInterrupt {latency * 1e3:.0f} ms after Ctrl-C"


def test_other_python_threads_run_during_a_study():
    counts = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counts[0] += 1

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.05)
    before = counts[0]
    resetlab.study(resetlab.paper_design(), parts=["frequency", "time"])
    during = counts[0] - before
    stop.set()
    t.join()
    assert during > 10000, f"the other thread counted only {during} while the study ran"


def rss_mb():
    with open("/proc/self/statm", encoding="ascii") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def test_a_thousand_studies_keep_the_memory_bounded():
    design = resetlab.paper_design()
    for _ in range(100):
        resetlab.study(design, parts=["frequency"]).metrics
    start = rss_mb()
    for _ in range(900):
        resetlab.study(design, parts=["frequency"]).metrics
    grown = rss_mb() - start
    assert grown < 32.0, f"RSS grew {grown:.1f} MB over 900 studies"


def test_frd_has_the_data_members_of_python_control(paper):
    # python-control's FrequencyResponseData keeps omega (rad/s, increasing) and fresp (outputs x
    # inputs x frequencies); control.frd(r.fresp, r.omega) reads just those.
    hz = np.geomspace(1.0, 1e4, 50)
    r = paper.frd("reset_b", "loop", hz=hz)
    assert r.fresp.shape == (1, 1, 50) and r.fresp.dtype == np.complex128
    np.testing.assert_allclose(r.omega, 2 * np.pi * hz, rtol=1e-15)
    assert np.all(np.diff(r.omega) > 0)
    np.testing.assert_array_equal(r.fresp[0, 0], paper.frf("reset_b", "loop", hz=hz))
    np.testing.assert_array_equal(np.asarray(r), r.response)
    with pytest.raises(ValueError, match="must increase"):
        paper.frd("reset_b", hz=[100.0, 10.0])


def test_tune_is_that_of_the_command_line(tmp_path):
    args = ["--controller", "reset_b", "--budget", "30", "--seed", "1", "--constraint", "pm>=40"]
    expected = json.loads(command("tune", *args, "--json", "-o", str(tmp_path / "tuned.json")))
    got = resetlab.tune(resetlab.paper_design(), "reset_b", budget=30, seed=1, constraints=["pm>=40"])
    assert got.found == expected["found"]
    assert got.best["values"] == expected["best"]["values"]
    assert [p["values"] for p in got.pareto] == [p["values"] for p in expected["pareto"]]
    assert got.design == resetlab.load_design(tmp_path / "tuned.json")
    tuned = got.design.controller("reset_b")
    assert tuned["gamma"] == pytest.approx(got.best["values"]["gamma"], rel=1e-15)
    with pytest.raises(ValueError, match="pm>=40|constraint"):
        resetlab.tune(resetlab.paper_design(), "reset_b", budget=30, constraints=["pm>>40"])


def test_export_is_that_of_the_command_line(tmp_path):
    design = resetlab.paper_design()
    paths = resetlab.export(design, "reset_a", path=tmp_path / "py")
    assert sorted(p.name for p in paths) == ["resetlab_reset_a.c", "resetlab_reset_a.h"]
    command("export", "--controller", "reset_a", "-o", str(tmp_path / "cli"))
    sha = hashlib.sha256(design.to_json().encode()).hexdigest()
    for name in ("resetlab_reset_a.h", "resetlab_reset_a.c"):
        ours = (tmp_path / "py" / name).read_text().splitlines()
        theirs = (tmp_path / "cli" / name).read_text().splitlines()
        assert len(ours) == len(theirs)
        for a, b in zip(ours, theirs):
            if "SHA-256" in a or "SHA256" in a:
                assert sha in a  # the design as ResetLab writes it; the command line names its file's text
            else:
                assert a == b
    assert json.loads(resetlab.export(design, "reset_a", format="json", path=tmp_path / "j")[0].read_text())["schema"]
    with pytest.raises(ValueError, match="format"):
        resetlab.export(design, "reset_a", format="cpp", path=tmp_path / "x")
