"""One Aircraft shared by four Python threads; studies/python/fig12.py."""
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

from conftest import SOURCE, random_points, same_bits


def test_four_threads_one_aircraft(jetpack):
    ac = jetpack.load()
    x, u = random_points(ac, 20000, 5)
    ref_f = ac.f(x, u)
    ref_t = ac.trim_level(np.arange(31))
    results, errors = [], []

    def work(k):
        try:
            for _ in range(3):
                f = ac.f(x, u)
                t = ac.trim_level(np.arange(31))
                w = ac.trim(speed=[0, 5], wind=[0, -3, 0])  # the call's own model
                results.append((same_bits(f, ref_f), same_bits(t.x, ref_t.x),
                                same_bits(t.eta_deg, ref_t.eta_deg), w.status[0]))
        except Exception as e:  # reported below, with the thread
            errors.append((k, repr(e)))

    th = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in th:
        t.start()
    for t in th:
        t.join()
    assert not errors, errors
    assert len(results) == 12
    assert all(r[0] and r[1] and r[2] for r in results), results
    assert ac.params["environment.wind.y"] == 0.0


def test_fig12_script(jetpack, tmp_path):
    pytest.importorskip("matplotlib")
    script = os.path.join(SOURCE, "studies", "python", "fig12.py")
    p = subprocess.run([sys.executable, script, str(tmp_path)], capture_output=True, text=True,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stderr
    png = tmp_path / "fig12.png"
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and b"IEND" in data[-16:]
    assert len(data) > 20000
    assert not [f for f in os.listdir(tmp_path) if "tmp" in f]
