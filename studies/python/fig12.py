#!/usr/bin/env python3
"""Figure 12 with the Python package: trim airspeed, pitch vane angle and
throttle against pitch-down attitude (level flight), as jp-trim
--pitch 0:30:1 computes them.  Writes fig12.png into DIR.
Usage: fig12.py DIR [AIRCRAFT]"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import jetpack

out = sys.argv[1]
ac = jetpack.load(sys.argv[2] if len(sys.argv) > 2 else "p11")
t = ac.trim_level(pitch_down_deg=np.arange(31))

fig, axes = plt.subplots(3, 1, sharex=True, figsize=(6, 7))
for ax, col, label in zip(axes, ["airspeed_mps", "eta_deg", "throttle"],
                          ["airspeed [m/s]", "pitch vane eta [deg]", "throttle [-]"]):
    ax.plot(t.pitch_down_deg, t[col], "o-", ms=3)
    ax.set_ylabel(label)
    ax.grid(True)
axes[-1].set_xlabel("pitch-down attitude [deg]")
axes[0].set_title("Figure 12: level-flight trims of %s" % ac.name)
fig.tight_layout()
path = os.path.join(out, "fig12.png")
fig.savefig(path + ".tmp.png", dpi=100)
os.replace(path + ".tmp.png", path)  # the figure whole or not at all
print(path)
