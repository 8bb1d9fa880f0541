"""The model: ac.f and ac.breakdown against jp-eval bit for bit, the
loading, parameters, broadcasting and the errors."""
import numpy as np
import pytest

from conftest import AIRCRAFT, num, random_points, read_csv, run, same_bits


def stdin_points(x, u):
    return "".join(",".join(repr(float(v)) for v in row) + "\n" for row in np.hstack([x, u]))


@pytest.mark.parametrize("name", AIRCRAFT)
def test_f_equals_jp_eval(jetpack, name):
    """3,000 random states and controls (the reference test's ranges): ac.f
    gives jp-eval --format csv's numbers bit for bit."""
    ac = jetpack.load(name)
    x, u = random_points(ac, 3000, 31 + len(name))
    out, _, _ = run("jp-eval", "--aircraft", name, "--format", "csv", stdin=stdin_points(x, u))
    head, rows = read_csv(out)
    assert head[0] == "point" and len(head) == ac.nx + 1
    ref = np.array([[num(v) for v in r[1:]] for r in rows])
    got = ac.f(x, u)
    assert got.shape == (3000, ac.nx)
    assert same_bits(got, ref), np.argwhere(got != ref)[:5]
    # one point at a time: the same
    for k in (0, 1234, 2999):
        assert same_bits(ac.f(x[k], u[k]), ref[k])
    # not contiguous, other dtypes: converted, the same numbers
    xf = np.asfortranarray(x)
    assert same_bits(ac.f(xf, u), ref)
    assert same_bits(ac.f(x[::2], u[::2]), ref[::2])


@pytest.mark.parametrize("name", ["p11", "single-duct", "quad"])
def test_breakdown_equals_jp_eval(jetpack, name):
    ac = jetpack.load(name)
    x, u = random_points(ac, 40, 7)
    # keep off the gear: every point evaluates
    out, _, _ = run("jp-eval", "--aircraft", name, "--breakdown", "--format", "csv",
                    stdin=stdin_points(x, u))
    head, rows = read_csv(out)
    assert head == ["point", "part", "quantity", "value"]
    b = ac.breakdown(x, u)
    seen = 0
    for r in rows:
        k = int(r[0]) - 1
        key = r[1] + "." + r[2]
        if r[1] == "xdot":  # named by jp-eval's units: compared below through f
            continue
        assert key in b, key
        assert same_bits(b[key][k], num(r[3])), (key, k, b[key][k], r[3])
        seen += 1
    assert seen > 40 * 20
    assert same_bits(b["total.Fx_N"].shape, (40,))
    # the breakdown's xdot is f's
    xd = np.stack([b["xdot.%s_dot" % s] for s in ac.states], axis=-1)
    assert same_bits(xd, ac.f(x, u))


def test_broadcasting(jetpack):
    ac = jetpack.load()
    x0, u0 = ac.hover_point()
    xs = np.tile(x0, (5, 1, 1)) + np.linspace(0, 4, 5)[:, None, None] * np.eye(13)[0]
    us = np.tile(u0, (3, 1)) + np.linspace(0, 0.1, 3)[:, None] * np.eye(4)[1]
    got = ac.f(xs, us)
    assert got.shape == (5, 3, 13)
    for i in range(5):
        for j in range(3):
            assert same_bits(got[i, j], ac.f(xs[i, 0], us[j]))
    # a wind per point, and one for all
    w = np.array([[0, -5, 0], [3, 0, 0]])
    g = ac.f(x0, u0, wind=w)
    assert g.shape == (2, 13)
    assert same_bits(g[1], ac.f(x0, u0, wind=[3, 0, 0]))
    assert not same_bits(g[0], g[1])
    # a wind equal to the model's (zero) is f without one
    assert same_bits(ac.f(xs, us, wind=np.zeros(3)), got)
    # an empty batch
    assert ac.f(np.zeros((0, 13)), u0).shape == (0, 13)
    # integer and list input
    assert same_bits(ac.f(list(x0), [0, 0, 0, 1]), ac.f(x0, np.array([0, 0, 0, 1.0])))


def test_errors_are_the_librarys(jetpack):
    ac = jetpack.load()
    x0, u0 = ac.hover_point()
    for i, v in [(0, np.nan), (0, 1e200), (7, np.pi / 2), (12, -1.0), (3, np.inf)]:
        x = np.tile(x0, (4, 1))
        x[2, i] = v
        if np.isfinite(v):
            line = ",".join(repr(float(t)) for t in list(x[2]) + list(u0)) + "\n"
            _, err, st = run("jp-eval", "--format", "csv", stdin=line, check=False)
            assert st == 2
            lib = err.strip().split("stdin:1: ", 1)[1]
        else:  # jp-eval reads no NaN or inf: the library's words (model.c)
            lib = "state %s (index %d) is %s: expected a finite number" % (
                ac.states[i], i, "nan" if np.isnan(v) else "inf")
        with pytest.raises(jetpack.ModelError) as e:
            ac.f(x, u0)
        assert str(e.value) == "point (2,): " + lib
        assert e.value.index == (2,) and e.value.reason == lib and e.value.status > 0
        with pytest.raises(jetpack.ModelError) as e:
            ac.f(x[2], u0)
        assert str(e.value) == "cannot evaluate: " + lib
        with pytest.raises(jetpack.ModelError):
            ac.breakdown(x, u0)
    assert issubclass(jetpack.ModelError, ValueError)
    with pytest.raises(ValueError, match=r"^x: expected an array of shape \(\.\.\., 13\)"):
        ac.f(np.zeros(12), u0)
    with pytest.raises(ValueError, match=r"^u: expected an array of shape \(\.\.\., 4\)"):
        ac.f(x0, np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"^x and u: the point shapes"):
        ac.f(np.zeros((3, 13)), np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"^wind: expected an array of shape \(\.\.\., 3\)"):
        ac.f(x0, u0, wind=[1, 2])
    with pytest.raises(TypeError, match=r"^x: "):
        ac.f("abc", u0)
    with pytest.raises(TypeError, match=r"^u: "):
        ac.f(x0, np.array([1j, 0, 0, 0]))
    with pytest.raises(TypeError, match=r"^x: "):
        ac.f([None] * 13, u0)
    with pytest.raises(ValueError, match=r"^x: "):
        ac.f(5.0, u0)


def test_load_and_params(jetpack, tmp_path):
    ac = jetpack.load("p11")
    assert ac.nx == 13 and ac.nu == 4
    out, _, _ = run("jp-eval", "--list")
    states = [l.split()[1] for l in out.splitlines() if l.startswith("state ")]
    controls = [l.split()[1] for l in out.splitlines() if l.startswith("control ")]
    assert ac.states == states and ac.controls == controls
    q = jetpack.load("quad")
    out, _, _ = run("jp-eval", "--aircraft", "quad", "--list")
    assert q.states == [l.split()[1] for l in out.splitlines() if l.startswith("state ")]
    assert q.controls == [l.split()[1] for l in out.splitlines() if l.startswith("control ")]
    # parameters: read only, units, ranges
    assert ac.params["mass.mass"] > 0 and "mass.mass" in ac.params
    assert len(list(ac.params)) == len(ac.params) > 50
    with pytest.raises(TypeError):
        ac.params["mass.mass"] = 1
    with pytest.raises(KeyError, match="unknown parameter 'mass.mas'"):
        ac.params["mass.mas"]
    assert ac.param_unit("duct.position.z") == "m"
    assert ac.param_unit("vanes.max_deflection") == "deg"
    lo, hi = ac.param_range("mass.mass")
    assert lo < ac.params["mass.mass"] < hi
    # with_params and set: --set's rules, the same numbers as jp-eval --set
    b = ac.with_params({"duct.position.z": 0.1})
    assert b.params["duct.position.z"] == 0.1 and ac.params["duct.position.z"] != 0.1
    c = jetpack.load("p11", set={"duct.position": [0, 0.55, 0.1]})
    assert c.params["duct.position.y"] == 0.55
    x, u = random_points(ac, 50, 3)
    line = "".join(",".join(repr(float(v)) for v in r) + "\n" for r in np.hstack([x, u]))
    out, _, _ = run("jp-eval", "--set", "duct.position.z=0.1", "--format", "csv", stdin=line)
    ref = np.array([[float(v) for v in r[1:]] for r in read_csv(out)[1]])
    assert same_bits(b.f(x, u), ref)
    # the loader's words
    with pytest.raises(ValueError) as e:
        jetpack.load("p11", set={"mass.mas": 1})
    _, err, st = run("jp-eval", "--set", "mass.mas=1", "--hover", check=False)
    assert st == 2 and err.splitlines()[0] == str(e.value).splitlines()[0]
    with pytest.raises(ValueError, match="mass"):
        ac.with_params({"mass.mass": -1})
    with pytest.raises(TypeError, match="^set: "):
        jetpack.load("p11", set=["mass.mass=1"])
    with pytest.raises(TypeError, match="^set: "):
        jetpack.load("p11", set={"mass.mass": None})
    with pytest.raises(FileNotFoundError, match="aircraft 'no-such' not found"):
        jetpack.load("no-such")
    with pytest.raises(FileNotFoundError, match="no such aircraft file"):
        jetpack.load(str(tmp_path / "none.ini"))
    with pytest.raises(FileNotFoundError, match="is a directory"):
        jetpack.load(str(tmp_path) + "/")
    bad = tmp_path / "bad.ini"
    bad.write_bytes(b"\xef\xbb\xbf[mass]\r\nmass = abc\r\n")
    with pytest.raises(ValueError, match="bad.ini"):
        jetpack.load(str(bad))
    nul = tmp_path / "nul.ini"
    nul.write_bytes(open(jetpack.find_aircraft("p11"), "rb").read() + b"\0x")
    with pytest.raises(ValueError):
        jetpack.load(str(nul))
    with pytest.raises(TypeError, match="^aircraft: "):
        jetpack.load(3)
    # JETPACK_AIRCRAFT_PATH first
    import os
    (tmp_path / "mine.ini").write_bytes(open(jetpack.find_aircraft("p11"), "rb").read())
    old = os.environ.get("JETPACK_AIRCRAFT_PATH")
    os.environ["JETPACK_AIRCRAFT_PATH"] = str(tmp_path)
    try:
        assert jetpack.load("mine").path == str(tmp_path / "mine.ini")
    finally:
        if old is None:
            del os.environ["JETPACK_AIRCRAFT_PATH"]
        else:
            os.environ["JETPACK_AIRCRAFT_PATH"] = old
