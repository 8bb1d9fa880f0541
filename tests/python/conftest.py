"""Shared by the package's tests: the build's apps and a runner for them."""
import csv
import io
import os
import subprocess

import numpy as np
import pytest

BUILD = os.environ.get("JETPACK_BUILD", os.path.join(os.path.dirname(__file__), "..", "..", "build"))
SOURCE = os.environ.get("JETPACK_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
AIRCRAFT = ["p11", "single-duct", "tandem", "quad"]


def app(name):
    return os.path.join(BUILD, "apps", name)


def run(name, *args, stdin=None, check=True):
    """Runs an app of the build; (stdout, stderr, status)."""
    p = subprocess.run([app(name), *map(str, args)], input=stdin, capture_output=True,
                       text=True)
    if check and p.returncode != 0:
        raise AssertionError("%s %s: status %d: %s" % (name, " ".join(map(str, args)),
                                                       p.returncode, p.stderr))
    return p.stdout, p.stderr, p.returncode


def read_csv(text):
    """CSV text -> (header, rows as lists of str)."""
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


def num(s):
    return float(s)  # NaN, inf and the shortest round-trip forms read back exactly


def same_bits(a, b):
    """Equal bit for bit (NaN equal to NaN of any sign; 0.0 and -0.0 equal:
    the apps print -0 as 0 in places)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def random_points(ac, n, seed):
    """The reference test's kind of random states and controls
    (tests/test_reference.c), for any layout: velocities, rates, attitude,
    position (sometimes on the gear), each engine's power up to twice its
    hover power, the controls across their ranges."""
    rng = np.random.default_rng(seed)
    x = np.zeros((n, ac.nx))
    x[:, 0] = rng.uniform(-30, 30, n)
    x[:, 1] = rng.uniform(-10, 10, n)
    x[:, 2] = rng.uniform(-10, 10, n)
    x[:, 3:6] = rng.uniform(-1, 1, (n, 3))
    x[:, 6] = rng.uniform(-1, 1, n)
    x[:, 7] = rng.uniform(-1.3, 1.3, n)
    x[:, 8] = rng.uniform(-3, 3, n)
    x[:, 9] = rng.uniform(-100, 100, n)
    x[:, 10] = rng.uniform(-100, 100, n)
    x[:, 11] = rng.uniform(-20, 0.5, n)
    xh, _ = ac.hover_point()
    for i in range(12, ac.nx):
        x[:, i] = rng.uniform(0, 2 * xh[i], n)
    u = np.zeros((n, ac.nu))
    for i, c in enumerate(ac.control_info()):
        lo, hi = (max(c["lo"], -0.6), min(c["hi"], 0.6)) if c["angle"] else (c["lo"], c["hi"])
        u[:, i] = rng.uniform(lo, hi, n)
    return x, u


@pytest.fixture(scope="session")
def jetpack():
    import jetpack as jp
    return jp
