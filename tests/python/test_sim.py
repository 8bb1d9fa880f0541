"""simulate against jp-sim -o FILE's CSV bit for bit; the linear model's
step response (to_scipy) against the simulation's."""
import os

import numpy as np
import pytest

from conftest import SOURCE, num, read_csv, run, same_bits

FIG13 = os.path.join(SOURCE, "studies", "fig13", "command.csv")


def jp_sim(tmp_path, *args):
    out = tmp_path / ("h%d.csv" % len(os.listdir(tmp_path)))
    run("jp-sim", *args, "-o", out)
    head, rows = read_csv(out.read_text())
    return head, np.array([[num(v) for v in r] for r in rows])


def test_fig13_equals_jp_sim(jetpack, tmp_path):
    ac = jetpack.load()
    head, ref = jp_sim(tmp_path, "--command", FIG13, "--duration", "60", "--output-step", "0.01")
    s = ac.simulate(command=FIG13, duration=60.0, output_step=0.01)
    assert s.columns == head and s.data.shape == ref.shape == (6001, len(head))
    assert same_bits(s.data, ref), np.argwhere(s.data != ref)[:5]
    assert s.status == "done" and s.t_end == 60.0
    assert same_bits(s["theta_deg"], ref[:, head.index("theta_deg")])
    assert same_bits(s.cmd_pitch_deg, ref[:, head.index("cmd_pitch_deg")])
    # the command as arrays: the same run
    lines = [l for l in open(FIG13) if not l.startswith("#") and l.strip()]
    cols = lines[0].strip().split(",")
    data = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    s2 = ac.simulate(command={c: data[:, i] for i, c in enumerate(cols)}, duration=60.0)
    assert same_bits(s2.data, ref)
    pd = pytest.importorskip("pandas")
    s3 = ac.simulate(command=pd.DataFrame({c: data[:, i] for i, c in enumerate(cols)}),
                     duration=60.0)
    assert same_bits(s3.data, ref)
    assert list(s3.to_pandas().columns) == head


def test_options_equal_jp_sim(jetpack, tmp_path):
    ac = jetpack.load()
    cases = [
        (dict(controller="rate", step="pitch:5:1", doublet=["roll:3:2:0.5"], duration=4.0),
         ["--controller", "rate", "--step", "pitch:5:1", "--doublet", "roll:3:2:0.5",
          "--duration", "4"]),
        (dict(speed=5.0, ramp="climb_rate:1:0.5:2", gust=(0, -3, 0, 1, 1.5), duration=3.0,
              output_step=0.05),
         ["--speed", "5", "--ramp", "climb_rate:1:0.5:2", "--gust", "0,-3,0:1:1.5",
          "--duration", "3", "--output-step", "0.05"]),
        (dict(controller="none", pitch_down_deg=5.0, duration=2.0, tolerance=1e-9),
         ["--controller", "none", "--pitch", "5", "--duration", "2", "--tolerance", "1e-9"]),
        (dict(on_ground=True, step="climb_rate:1:0.5", duration=3.0, schedule=False),
         ["--on-ground", "--step", "climb_rate:1:0.5", "--duration", "3", "--no-schedule"]),
        (dict(wind=[0, -5, 0], duration=2.0), ["--wind", "0,-5,0", "--duration", "2"]),
    ]
    for kw, args in cases:
        head, ref = jp_sim(tmp_path, *args)
        s = ac.simulate(**kw)
        assert s.columns == head, args
        assert same_bits(s.data, ref), (args, np.argwhere(s.data != ref)[:3])
    q = jetpack.load("quad")
    head, ref = jp_sim(tmp_path, "--aircraft", "quad", "--step", "pitch:2:0.5", "--duration", "2")
    s = q.simulate(step="pitch:2:0.5", duration=2.0)
    assert s.columns == head and same_bits(s.data, ref)


def test_sim_arguments(jetpack, tmp_path):
    ac = jetpack.load()
    with pytest.raises(ValueError, match=r"^controller 'auto': expected none, rate or attitude"):
        ac.simulate(controller="auto")
    with pytest.raises(ValueError, match=r"^duration -1: expected a time in \(0, 1e6\] s"):
        ac.simulate(duration=-1)
    with pytest.raises(ValueError, match=r"^output_step 0: expected a step > 0 s"):
        ac.simulate(output_step=0)
    with pytest.raises(ValueError, match=r"^step pitch:5: expected AXIS:AMP:T0"):
        ac.simulate(step="pitch:5")
    with pytest.raises(ValueError, match=r"unknown axis 'yaw'"):
        ac.simulate(doublet="yaw:1:0:1")
    with pytest.raises(ValueError, match=r"the amplitude 100 is beyond \+-90"):
        ac.simulate(step="pitch:100:0")
    with pytest.raises(FileNotFoundError, match="command .*none.csv"):
        ac.simulate(command=str(tmp_path / "none.csv"))
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,pitch_deg\n0,0\n1,abc\n")
    _, err, st = run("jp-sim", "--command", bad, check=False)
    with pytest.raises(ValueError) as e:
        ac.simulate(command=str(bad), duration=2.0)
    assert st == 2 and err.strip() == "jp-sim: " + str(e.value)
    with pytest.raises(ValueError, match="command"):
        ac.simulate(command={"time_s": [0, 1], "pitch_deg": [0, np.nan]}, duration=1.0)
    with pytest.raises(ValueError, match="one length"):
        ac.simulate(command={"time_s": [0, 1], "pitch_deg": [0]}, duration=1.0)
    with pytest.raises(ValueError, match="^gust: "):
        ac.simulate(gust=(0, 0, 0, 1, -1))
    with pytest.raises(ValueError, match="one operating point"):
        ac.simulate(speed=[1, 2])
    with pytest.raises(TypeError, match="unknown option"):
        ac.simulate(durations=1)
    with pytest.raises(jetpack.ModelError, match="no trim at the start point"):
        jetpack.load("p11-original").simulate(pitch_down_deg=30)


def test_step_response_of_the_linear_model(jetpack):
    """The closed loop at hover (attitude controller, feed-forward held):
    the linear model's step response to a pitch command (scipy) against
    the simulation's.  The difference is the nonlinearity, second order in
    the amplitude: 2e-4 of a 0.1 deg step, and about 5 times that share for
    a step 5 times larger."""
    signal = pytest.importorskip("scipy.signal")
    ac = jetpack.load()
    lin = ac.linearise(0.0, closed_loop="attitude")
    ss = lin.to_scipy()
    j = lin.inputs.index("cmd_pitch")
    T = np.arange(0, 5.0 + 1e-9, 0.01)
    _, y = signal.step((ss.A, ss.B[:, j:j + 1], ss.C, ss.D[:, j:j + 1]), T=T)
    th = lin.states.index("theta")
    err = []
    for amp_deg in (0.1, 0.5):
        s = ac.simulate(step="pitch:%g:0" % amp_deg, duration=5.0, schedule=False)
        amp = np.deg2rad(amp_deg)
        sim = np.deg2rad(s.theta_deg - s.theta_deg[0])
        assert len(sim) == len(T)
        assert abs(sim[-1] / amp - y[-1, th]) < 1e-3 and y[:, th].max() > 0.9
        err.append(np.max(np.abs(sim - amp * y[:, th])) / amp)
    assert err[0] < 2e-4, err
    assert 3 < err[1] / err[0] < 8, err
