"""Trims against jp-trim --format csv bit for bit."""
import numpy as np
import pytest

from conftest import num, read_csv, run, same_bits


def compare(res, text):
    head, rows = read_csv(text)
    assert res.columns == head
    assert len(res) == len(rows)
    for j, c in enumerate(head):
        col = res[c]
        for k, r in enumerate(rows):
            if c in ("status", "reason", "warning"):
                assert col[k] == r[j], (c, k, col[k], r[j])
            else:
                assert same_bits(col[k], num(r[j])), (c, k, col[k], r[j])


@pytest.mark.parametrize("name", ["p11", "p11-original", "single-duct", "tandem", "quad"])
def test_trim_level_equals_jp_trim(jetpack, name):
    ac = jetpack.load(name)
    t = ac.trim_level(np.arange(31))
    out, _, _ = run("jp-trim", "--aircraft", name, "--pitch", "0:30:1", "--format", "csv",
                    "--keep-going")
    compare(t, out)
    # the default is Figure 12's curve
    assert same_bits(ac.trim_level().airspeed_mps, t.airspeed_mps)


def test_trim_level_speed_and_cold(jetpack):
    ac = jetpack.load()
    out, _, _ = run("jp-trim", "--speed", "0:28:2", "--format", "csv", "--keep-going")
    compare(ac.trim_level(speed=np.arange(0, 29, 2)), out)
    out, _, _ = run("jp-trim", "--pitch", "0:30:5", "--cold", "--format", "csv")
    compare(ac.trim_level(pitch_down_deg=np.arange(0, 31, 5), cold=True), out)


def test_general_trims_equal_jp_trim(jetpack):
    ac = jetpack.load()
    cases = [
        (dict(speed=[0, 5, 10], climb=2.0), ["--speed", "0:10:5", "--climb", "2"]),
        (dict(speed=0, wind=[0, -5, 0]), ["--speed", "0", "--wind", "0,-5,0"]),
        (dict(speed=10, turn_rate=10), ["--speed", "10", "--turn-rate", "10"]),
        (dict(speed=8, sideslip=20, heading=30, altitude=50),
         ["--speed", "8", "--sideslip", "20", "--heading", "30", "--altitude", "50"]),
        (dict(pitch_down_deg=[5, 10], climb=0.0), ["--pitch", "5:10:5", "--climb", "0"]),
        (dict(speed=[0, 4], climb=-3.0), ["--speed", "0:4:4", "--climb", "-3"]),
    ]
    for kw, args in cases:
        out, _, _ = run("jp-trim", *args, "--format", "csv", "--keep-going")
        compare(ac.trim(**kw), out)
    sd = jetpack.load("single-duct")
    out, _, _ = run("jp-trim", "--aircraft", "single-duct", "--speed", "0:6:3", "--climb", "0",
                    "--format", "csv", "--keep-going")
    compare(sd.trim(speed=[0, 3, 6]), out)


def test_failed_points_are_data(jetpack):
    ac = jetpack.load("p11-original")
    t = ac.trim_level(np.arange(31))
    assert not t.converged.all()
    k = int(np.argmin(t.converged))
    assert t.status[k] != "converged" and t.reason[k] and np.isnan(t.eta_deg[k])
    # at -90 deg pitch f cannot be evaluated: the trim says so, no exception
    t = ac.trim_level([90])
    assert t.status[0] == "invalid"
    assert t.x.shape == (1, 13) and t.u.shape == (1, 4)
    assert t.to_dict()["status"][0] == "invalid"


def test_trim_arguments(jetpack):
    ac = jetpack.load()
    with pytest.raises(ValueError, match=r"^altitude -1: expected a height >= 0 m$"):
        ac.trim_level(altitude=-1)
    with pytest.raises(ValueError, match=r"^pitch_down_deg: expected finite numbers"):
        ac.trim_level([0, np.nan])
    with pytest.raises(ValueError, match=r"^speed: expected at least one value"):
        ac.trim_level(speed=[])
    with pytest.raises(ValueError, match=r"^speed: expected a number or a 1-D array"):
        ac.trim(speed=np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"^wind: expected 3 numbers"):
        ac.trim(wind=[1, 2])
    with pytest.raises(ValueError, match=r"^wind: expected finite numbers"):
        ac.trim(wind=[1, np.inf, 2])
    with pytest.raises(TypeError, match=r"^climb: expected a number"):
        ac.trim(climb="2")
    with pytest.raises(TypeError, match=r"^speed: "):
        ac.trim(speed="fast")
    with pytest.raises(ValueError, match="one of"):
        ac.trim_level(pitch_down_deg=1, speed=1)
    # the wind is the call's: the aircraft is unchanged
    a = ac.trim(speed=0).throttle[0]
    ac.trim(speed=0, wind=[0, -5, 0])
    assert ac.params["environment.wind.y"] == 0 and ac.trim(speed=0).throttle[0] == a
