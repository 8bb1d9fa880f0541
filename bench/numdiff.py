#!/usr/bin/env python3
"""How two same-bytes runs (bench/same-bytes.sh OUT_A OUT_B) differ where
they are meant to differ only in rounding's digits (issue 33: f's last bits
may move, and an output may change only in the digits its bounds allow).

For every pair of text files: the words that are not numbers must be the
same, and the numbers are compared; the report gives per file how many
numbers changed and the largest change relative to the scale of its kind
(the largest |value| of its CSV column, of its JSON key, or of its place
on the line, in either run).  Words that differ (a mode's dominant states
in another order where two tie, an entry's kind at a decision's margin)
are listed, not counted as failures.
For jp-lin's point files (V*.json, pitch*.json) every entry of A and B is
checked against its bounds: |A_a - A_b| <= errA_a + errA_b + 1e-14 of its
row's largest entry (each is within its bound of the true derivative at
its own point, and the point, a trim, moves by about 1e-15 of its scale);
a mode's root against err_1ps likewise (and 1e-7, jp-lin's zero).
Images that differ are listed (they are drawn from the data).
Usage: numdiff.py OUT_A OUT_B   (exit 1 if an entry or a root moved
beyond its bounds or a file is in one run only)"""
import json
import os
import re
import sys

NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:inf|nan)\b", re.I)


def split(text):
    """the words between the numbers (white space runs as one space: a
    table's alignment follows its numbers' widths) and each number with
    its scale key: its CSV column (header name, or position), or the JSON
    key before it, or its position on its line"""
    words, nums, keys = [], [], []
    header = None
    for ln, line in enumerate(text.split("\n")):
        cells = line.split(",") if "," in line else None
        if ln == 0 and cells and not NUM.search(line.split(",")[0] or "x"):
            header = cells
        pos = 0
        col = 0
        for m in NUM.finditer(line):
            before = line[pos:m.start()]
            words.append(re.sub(r"\s+", " ", before))
            if cells is not None:
                col = line.count(",", 0, m.start())
                key = ("col", header[col] if header and col < len(header) else col)
            else:
                km = re.findall(r'"([^"]+)":\s*\[*\s*$', line[:m.start()])
                key = ("key", km[-1]) if km else ("pos", len(nums) and col)
                col += 1
            nums.append(float(m.group()))
            keys.append(key)
            pos = m.end()
        words.append(re.sub(r"\s+", " ", line[pos:]) + "\n")
    return words, nums, keys


def rel(a, b):
    if a == b or (a != a and b != b):
        return 0.0
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def check_point(pa, pb, name, problems):
    """A, B and the modes of a jp-lin point file, within their bounds"""
    ja, jb = json.load(open(pa)), json.load(open(pb))
    worst = 0.0
    for key, err in (("A", "errA"), ("B", "errB")):
        if key not in ja:
            continue
        for i, (ra, rb) in enumerate(zip(ja[key], jb[key])):
            row = max([abs(v) for v in ra] + [abs(v) for v in rb] + [0.0])
            for j, (a, b) in enumerate(zip(ra, rb)):
                # each within its bound of the true derivative at its own
                # point; the point (a trim) moves too, by about 1e-15 of
                # its scale, which moves an entry by about that of its row
                bound = ja[err][i][j] + jb[err][i][j] + 1e-14 * row
                d = abs(a - b)
                if bound > 0:
                    worst = max(worst, d / bound)
                if d > bound:
                    problems.append("%s: %s[%d][%d] %.17g vs %.17g: %.3g apart, bounds %.3g"
                                    % (name, key, i, j, a, b, d, bound))
    for ma, mb in zip(ja.get("modes", []), jb.get("modes", [])):
        bound = (ma.get("err_1ps") or 0) + (mb.get("err_1ps") or 0)
        d = abs(complex(ma["re"], ma["im"]) - complex(mb["re"], mb["im"]))
        if bound > 0 and d > 1e-7:
            worst = max(worst, d / bound)
        if d > bound and d > 1e-7:
            problems.append("%s: mode %s moved by %.3g, bounds %.3g" % (name, ma["name"], d, bound))
    return worst


def main(a, b):
    problems, rows, images, qualitative = [], [], [], []
    worst_bound = 0.0
    for root, _, files in os.walk(a):
        for f in sorted(files):
            pa = os.path.join(root, f)
            rp = os.path.relpath(pa, a)
            pb = os.path.join(b, rp)
            if not os.path.exists(pb):
                problems.append("%s: only in %s" % (rp, a))
                continue
            da, db = open(pa, "rb").read(), open(pb, "rb").read()
            if da == db:
                continue
            if f.endswith((".png", ".svg")):
                images.append(rp)
                continue
            wa, na, ka = split(da.decode("utf-8", "replace"))
            wb, nb, kb = split(db.decode("utf-8", "replace"))
            if len(na) != len(nb):
                qualitative.append("%s: %d numbers against %d (a row or column that is there in one "
                                   "run only, e.g. a derivative of rounding's size)" % (rp, len(na), len(nb)))
                continue
            worded = [(x, y) for x, y in zip(wa, wb) if x != y]
            if worded:
                qualitative.append("%s: %d words differ, e.g. %r vs %r"
                                   % (rp, len(worded), worded[0][0].strip()[:50], worded[0][1].strip()[:50]))
            scale = {}
            for x, y, k in zip(na, nb, ka):
                if x == x and y == y and abs(x) != float("inf"):
                    scale[k] = max(scale.get(k, 0.0), abs(x), abs(y))
            changed = []
            for x, y, k in zip(na, nb, ka):
                if x != y and not (x != x and y != y):
                    sc = scale.get(k, 0.0)
                    changed.append(abs(x - y) / sc if sc > 0 and abs(x - y) == abs(x - y) else float("inf"))
            rows.append((rp, len(changed), len(na), max(changed) if changed else 0.0))
            if re.match(r"(V|pitch)[-0-9p.]*\.json$", f):
                worst_bound = max(worst_bound, check_point(pa, pb, rp, problems))
    for rp in sorted(os.listdir(b)):
        if not os.path.exists(os.path.join(a, rp)):
            problems.append("%s: only in %s" % (rp, b))
    rows.sort()
    print("%-40s %9s %9s %12s" % ("file", "changed", "numbers", "max_change"))
    for rp, c, n, m in rows:
        print("%-40s %9d %9d %12.3g" % (rp, c, n, m))
    print("images redrawn: %d (%s)" % (len(images), ", ".join(images[:6]) + (" ..." if len(images) > 6 else "")))
    print("jp-lin point files: A, B and the roots moved by at most %.3g of their bounds" % worst_bound)
    for q in qualitative:
        print("words:", q)
    for p in problems:
        print("PROBLEM:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: numdiff.py OUT_A OUT_B")
    sys.exit(main(sys.argv[1], sys.argv[2]))
