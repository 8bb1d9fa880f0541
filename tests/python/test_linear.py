"""linearise against jp-lin -o DIR's JSON, its modal and derivative tables."""
import json
import os

import numpy as np
import pytest

from conftest import num, read_csv, run, same_bits


def lin_json(tmp_path, *args):
    d = tmp_path / ("lin%d" % len(os.listdir(tmp_path)))
    run("jp-lin", *args, "-o", d)
    return d


def check_point(lin, ref):
    for k in ("A", "B", "errA", "errB", "errC", "errD", "C", "D", "kindA", "kindB", "kindC",
              "kindD"):
        r = ref[k]
        if k.startswith("kind"):  # the JSON's names of jp_fd_kind
            r = [[["smooth", "one-sided", "kink"].index(v) for v in row] for row in r]
        r = np.array(r, dtype=float)
        g = getattr(lin, k).astype(float)
        if r.size == 0:
            assert g.size == 0, k
            continue
        assert same_bits(g, r), (k, np.argwhere(g != r)[:4])
    for k in ("states", "inputs", "outputs", "state_units", "input_units", "output_units"):
        assert list(getattr(lin, k)) == ref[k], k
    assert same_bits(lin.airspeed_mps, ref["airspeed_mps"])
    assert same_bits(lin.pitch_down_deg, ref["pitch_down_deg"])
    assert same_bits(lin.x0, ref["trim"]["x"]) and same_bits(lin.u0, ref["trim"]["u"])
    assert same_bits(lin.steps_x, ref["steps_x"]) and same_bits(lin.steps_u, ref["steps_u"])
    assert lin.trim_status == ref["trim"]["status"] and lin.stencil == ref["stencil"]
    m = lin.modes()
    assert m["mode"] == [r["name"] for r in ref["modes"]]
    assert m["kind"] == [r["kind"] for r in ref["modes"]]
    for a, b in (("track", "track"), ("re_1ps", "re"), ("im_radps", "im"), ("err_1ps", "err_1ps"),
                 ("damping", "damping"), ("wn_radps", "wn_radps")):
        assert same_bits(m[a], [r[b] for r in ref["modes"]]), a
    assert m["modal_states"] == ref["modal_states"]


@pytest.mark.parametrize("speed", [0, 10])
def test_linearise_equals_jp_lin_json(jetpack, tmp_path, speed):
    ac = jetpack.load()
    d = lin_json(tmp_path, "--speed", speed, "--outputs", "airspeed,nz,climb_rate")
    ref = json.load(open(d / ("V%d.json" % speed)))
    lin = ac.linearise(float(speed), outputs=["airspeed", "nz", "climb_rate"])
    check_point(lin, ref)
    assert lin.C.shape == (3, 13) and lin.D.shape == (3, 4)
    # without outputs, and the stencil 2 and the longitudinal model
    d = lin_json(tmp_path, "--speed", speed, "--stencil", "2", "--model", "long")
    check_point(ac.linearise(speed, stencil=2, model="long"),
                json.load(open(d / ("V%d.json" % speed))))


def test_curve_and_tables(jetpack, tmp_path):
    """An array of speeds is jp-lin's curve (modes tracked along it); the
    modal table and the derivatives are jp-lin's --format csv tables."""
    ac = jetpack.load()
    d = lin_json(tmp_path, "--speed", "0:10:5")
    lins = ac.linearise(np.array([0, 5, 10]))
    assert len(lins) == 3
    for v, lin in zip((0, 5, 10), lins):
        check_point(lin, json.load(open(d / ("V%d.json" % v))))
    out, _, _ = run("jp-lin", "--speed", "0:10:5", "--print", "modes", "--format", "csv")
    head, rows = read_csv(out)
    got = []
    for lin in lins:
        m = lin.modes()
        for k in range(len(m["mode"])):
            got.append([m[c][k] for c in head])
    assert len(got) == len(rows)
    for g, r in zip(got, rows):
        for c, a, b in zip(head, g, r):
            if isinstance(a, str):
                assert a == b, c
            else:
                assert same_bits(a, num(b)), (c, a, b)
    out, _, _ = run("jp-lin", "--speed", "0:10:5", "--print", "derivatives", "--format", "csv")
    head, rows = read_csv(out)
    # jp-lin lists the textbook set and every other that exceeds its
    # bound at some point of the curve; each point's derivatives() those of
    # the point
    tabs = [lin.derivatives(all=True) for lin in lins]
    names = tabs[0]["derivative"]
    shown = [n for i, n in enumerate(names)
             if tabs[0]["classic"][i] or any(abs(t["raw"][i]) > t["error"][i] for t in tabs)]
    assert [r[0] for r in rows] == shown
    for r in rows:
        i = names.index(r[0])
        assert tabs[0]["unit"][i] == r[1]
        for k in range(3):
            assert same_bits(tabs[k]["value"][i], num(r[2 + k])), r[0]
            if tabs[k]["classic"][i] or abs(tabs[k]["raw"][i]) > tabs[k]["error"][i]:
                assert same_bits(lins[k].derivatives()[r[0]], num(r[2 + k]))


def test_pitch_closed_loop_and_other_aircraft(jetpack, tmp_path):
    ac = jetpack.load()
    d = lin_json(tmp_path, "--pitch", "10")
    check_point(ac.linearise(pitch_down_deg=10), json.load(open(d / "pitch10.json")))
    d = lin_json(tmp_path, "--speed", "5", "--closed-loop", "attitude")
    lin = ac.linearise(5, closed_loop="attitude")
    check_point(lin, json.load(open(d / "V5.json")))
    assert lin.inputs == ["cmd_roll", "cmd_pitch", "cmd_yaw_rate", "cmd_climb_rate"]
    # a trim result's points
    t = ac.trim_level(pitch_down_deg=[10])
    check_point(ac.linearise(t)[0], json.load(open(lin_json(tmp_path, "--pitch", "10")
                                                   / "pitch10.json")))
    q = jetpack.load("quad")
    d = lin_json(tmp_path, "--aircraft", "quad", "--speed", "4")
    check_point(q.linearise(4), json.load(open(d / "V4.json")))
    q = jetpack.load("tandem")  # not laterally symmetric: the 6-DOF trim
    d = lin_json(tmp_path, "--aircraft", "tandem", "--speed", "4", "--climb", "0")
    check_point(q.linearise(4, climb=0.0), json.load(open(d / "V4.json")))
    # general: a climb
    d = lin_json(tmp_path, "--speed", "6", "--climb", "1")
    check_point(ac.linearise(6, climb=1.0), json.load(open(d / "V6.json")))


def test_linearise_arguments(jetpack):
    ac = jetpack.load()
    with pytest.raises(ValueError, match=r"^stencil 3: expected 2 or 4$"):
        ac.linearise(0, stencil=3)
    with pytest.raises(ValueError, match=r"^model 'pitch': expected rigid, long or lat$"):
        ac.linearise(0, model="pitch")
    with pytest.raises(ValueError, match=r"^closed_loop 'fast'"):
        ac.linearise(0, closed_loop="fast")
    with pytest.raises(ValueError, match=r"^outputs: unknown output 'speed'"):
        ac.linearise(0, outputs=["speed"])
    with pytest.raises(TypeError, match=r"^outputs: "):
        ac.linearise(0, outputs=[1])
    with pytest.raises(TypeError, match=r"unknown option"):
        ac.linearise(0, climbrate=1)
    # a point that does not trim: the trim's reason
    o = jetpack.load("p11-original")
    t = o.trim_level(np.arange(31))
    bad = float(np.arange(31)[~t.converged][0])
    with pytest.raises(jetpack.ModelError, match="no linearisation"):
        o.linearise(pitch_down_deg=bad)
    assert o.linearise(pitch_down_deg=[0, bad], keep_going=True)[1] is None


def test_to_scipy(jetpack):
    signal = pytest.importorskip("scipy.signal")
    lin = jetpack.load().linearise(10.0, outputs=["airspeed"])
    ss = lin.to_scipy()
    assert isinstance(ss, signal.StateSpace)
    assert same_bits(ss.A, lin.A) and same_bits(ss.C, lin.C)
    ss = jetpack.load().linearise(0.0).to_scipy()
    assert ss.C.shape == (13, 13)
