"""sweep against jp-sweep --format csv bit for bit; threads=2 equals threads=1."""
import numpy as np
import pytest

from conftest import num, read_csv, run, same_bits


def test_sweep_equals_jp_sweep_and_threads(jetpack):
    ac = jetpack.load()
    z = np.array([-0.2, -0.1, 0.0, 0.1, 0.2])
    area = np.array([0.05, 0.08])
    s1 = ac.sweep({"duct.position.z": z, "vane.pitch.area": area}, modes_at=[0, 10], threads=1)
    s2 = ac.sweep({"duct.position.z": z, "vane.pitch.area": area}, modes_at=[0, 10], threads=2)
    assert s1.shape == (5, 2)
    for c in s1.columns:
        a, b = s1[c], s2[c]
        if a.dtype == object or a.dtype.kind == "U":
            assert (a == b).all(), c
        else:
            assert same_bits(a, b), c
    for k in ("x", "u", "residual"):
        assert same_bits(s1.trims[k], s2.trims[k])
    out, _, _ = run("jp-sweep", "--param", "duct.position.z=-0.2:0.2:0.1", "--param",
                    "vane.pitch.area=0.05,0.08", "--modes-at", "0,10", "--format", "csv",
                    "--threads", "2")
    head, rows = read_csv(out)
    mine = [c if c not in ("duct.position.z", "vane.pitch.area") else
            {"duct.position.z": "duct.position.z_m", "vane.pitch.area": "vane.pitch.area_m2"}[c]
            for c in s1.columns]
    assert mine == head
    flat = {c: np.asarray(s1[c]).reshape(-1) for c in s1.columns}
    for i, r in enumerate(rows):
        for c, h, v in zip(s1.columns, head, r):
            g = flat[c][i]
            if isinstance(g, str):
                assert g == v, (h, i)
            else:
                assert same_bits(float(g), num(v)), (h, i, g, v)
    # each design's trims: the designs' first trims start from the base
    # aircraft's trim, the curve warm-started (sweep.h); converged where
    # n_trimmed counts them
    assert (np.sum(s1.trims["status"] == "converged", axis=-1) == s1.n_trimmed).all()


def test_sweep_arguments(jetpack):
    ac = jetpack.load()
    with pytest.raises(ValueError, match="unknown parameter"):
        ac.sweep({"duct.position.q": [0, 1]})
    with pytest.raises(TypeError, match="^params: "):
        ac.sweep([0, 1])
    with pytest.raises(ValueError, match="^threads 0"):
        ac.sweep({"duct.position.z": [0]}, threads=0)
    with pytest.raises(ValueError, match=r"^params\['duct.position.z'\]: expected finite"):
        ac.sweep({"duct.position.z": [0, np.nan]})
    s = ac.sweep({"mass.mass": [-1, 150]}, pitch_down_deg=[0, 10])
    assert list(s.status) == ["invalid", "ok"] and "mass" in s.reason[0]
