"""jetpack.fit against jp-fit --format json bit for bit: trims with the
noise given and estimated, a parameter the trims cannot see, a bound, a
flight flown through the attitude controller; the library's words as
exceptions."""
import json
import os

import numpy as np
import pytest

from conftest import SOURCE, run, same_bits

TRIMS = os.path.join(SOURCE, "tests", "data", "measured-trims.csv")
SIG = {"eta_deg": 0.5, "airspeed_mps": 0.3, "throttle": 0.005}
SIG_ARGS = ["--sigma", "eta_deg=0.5", "--sigma", "airspeed_mps=0.3", "--sigma", "throttle=0.005"]


def jp_fit(*args):
    out, _err, _st = run("jp-fit", *args, "--format", "json")
    return json.loads(out)


def same_as_app(r, ref):
    est = [e["estimate"] for e in ref["estimates"]]
    se = [np.nan if e["std_error"] is None else e["std_error"] for e in ref["estimates"]]
    assert same_bits(r.estimate, est), (r.estimate, est)
    # (JSON null: infinite or NaN; the status says which)
    fin = np.isfinite(r.std_error)
    assert same_bits(np.asarray(r.std_error)[fin], np.asarray(se)[fin])
    assert r.status == [e["status"] for e in ref["estimates"]]
    cor = np.array([[np.nan if v is None else v for v in row] for row in ref["correlation"]])
    assert same_bits(r.correlation, cor)
    assert r.chi2 == ref["chi2"] and r.dof == ref["dof"]
    assert (np.isnan(r.p_value) and ref["p_value"] is None) or r.p_value == ref["p_value"]
    assert r.goodness_of_fit == ref["goodness_of_fit"] and r.warnings == ref["warnings"]
    for row in ref["residuals"]:
        mine = r.residuals[row["column"]]
        assert mine["rows"] == row["rows"] and mine["rms"] == row["rms"]
        assert mine["sigma"] == row["sigma"] and mine["sigma_from"] == row["sigma_from"]


def test_trims_noise_given(jetpack):
    free = ["duct.position.z", "vane.pitch.area", "duct.cp_height_max"]
    ref = jp_fit(*sum((["--free", f] for f in free), []), "--trim-data", TRIMS, *SIG_ARGS)
    r = jetpack.fit(free, trims=TRIMS, sigma=SIG)
    same_as_app(r, ref)
    assert abs(r.estimates["duct.position.z"] - 0.30) < 1e-12


def test_trims_noise_estimated_and_unseen(jetpack):
    ref = jp_fit("--free", "duct.position.z", "--free", "gear.stiffness", "--trim-data", TRIMS)
    # the same data as arrays (a dict of columns)
    import csv
    with open(TRIMS) as fh:
        rows = list(csv.DictReader(fh))
    cols = {k: np.array([float(r[k]) for r in rows])
            for k in ("pitch_down_deg", "airspeed_mps", "eta_deg", "throttle")}
    r = jetpack.load().fit(["duct.position.z", "gear.stiffness"], trims=cols)
    same_as_app(r, ref)
    assert r.status[1] == "not_identifiable" and np.isinf(r.std_error[1])
    assert np.isnan(r.p_value) and r.goodness_of_fit == "untested"
    assert any("gear.stiffness is not identifiable" in w for w in r.warnings)


def test_bound(jetpack):
    ref = jp_fit("--free", "duct.position.z=0.2:0.28", "--trim-data", TRIMS, *SIG_ARGS)
    r = jetpack.fit([("duct.position.z", 0.2, 0.28)], trims=TRIMS, sigma=SIG)
    same_as_app(r, ref)
    assert r.status == ["at_upper_bound"] and r.estimate[0] == 0.28 and np.isnan(r.std_error[0])


def test_flight_attitude(jetpack, tmp_path):
    h = tmp_path / "step.csv"
    run("jp-sim", "--set", "vane.pitch.area=0.07", "--step", "pitch:-10:1", "--duration", "4",
        "--output-step", "0.02", "-o", h)
    args = ["--free", "vane.pitch.area", "--controller", "attitude", "--commands", "hold",
            "--flight-data", h, "--columns", "theta_deg,q_radps", "--sigma", "theta_deg=0.2",
            "--sigma", "q_radps=0.01"]
    ref = jp_fit(*args)
    import pandas
    df = pandas.read_csv(h, float_precision="round_trip")[["t_s", "cmd_roll_deg", "cmd_pitch_deg", "cmd_yaw_rate_degps",
                             "cmd_climb_rate_mps", "theta_deg", "q_radps"]]
    r = jetpack.fit("vane.pitch.area", flight=df, sigma={"theta_deg": 0.2, "q_radps": 0.01},
                    controller="attitude", commands="hold")
    same_as_app(r, ref)
    assert abs(r.estimate[0] - 0.07) < 1e-6


def test_flight_open_loop(jetpack, tmp_path):
    """jp-fit's default: the recorded controls replayed from the recorded
    initial state (every state and control of the history), at 100 Hz and
    at 10 Hz (coarse: warned)"""
    for step in ("0.01", "0.1"):
        h = tmp_path / ("f%s.csv" % step)
        run("jp-sim", "--set", "vane.pitch.area=0.07", "--command",
            os.path.join(SOURCE, "studies", "fig13", "command.csv"), "--duration", "12",
            "--output-step", step, "-o", h)
        ref = jp_fit("--free", "vane.pitch.area", "--flight-data", h, "--columns", "theta_deg,q_radps",
                     "--sigma", "theta_deg=0.2", "--sigma", "q_radps=0.01")
        r = jetpack.fit("vane.pitch.area", flight=h, sigma={"theta_deg": 0.2, "q_radps": 0.01},
                        columns=["theta_deg", "q_radps"])
        same_as_app(r, ref)
        assert any("coarse" in w for w in r.warnings) == (step == "0.1")


def test_errors(jetpack, tmp_path):
    with pytest.raises(ValueError, match="unknown parameter"):
        jetpack.fit("duct.nonsense", trims=TRIMS)
    with pytest.raises(ValueError, match="not a measured column"):
        jetpack.fit("duct.position.z", trims=TRIMS, sigma={"eta": 1})
    with pytest.raises(ValueError, match="no pitch_down_deg column"):
        jetpack.fit("duct.position.z", trims={"eta_deg": [1, 2, 3]})
    one = tmp_path / "one.csv"
    one.write_text("".join(open(TRIMS).readlines()[:2]))
    # the library's words: one row cannot estimate a column's noise
    with pytest.raises(ValueError, match="cannot be estimated from its residuals"):
        jetpack.fit(["duct.position.z", "vane.pitch.area"], trims=one)
    with pytest.raises(ValueError, match="free twice"):
        jetpack.fit(["duct.position.z", "duct.position.z"], trims=TRIMS)
    with pytest.raises(ValueError, match="no command column"):
        jetpack.fit("vane.pitch.area", flight={"time_s": [0, 0.1, 0.2], "theta_deg": [0, 0, 0]},
                    controller="attitude")
    with pytest.raises(ValueError, match="no u_mps column: the open-loop replay needs every state"):
        jetpack.fit("vane.pitch.area", flight={"time_s": [0, 0.1, 0.2], "theta_deg": [0, 0, 0]})
