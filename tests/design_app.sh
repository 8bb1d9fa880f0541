#!/bin/sh
# jp-design (tests/design_check.m says what Octave checks):
#  - p11 from hover to 28 m/s and the quad from hover to 20 m/s: every
#    point designed, its closed loop stable (the largest real part < 0);
#  - the JSON's A and B are jp-lin's at the same points, bit for bit (jp-lin
#    -o DIR's VNN.json, its rigid model's rows and columns);
#  - Octave: K against lqr, the closed-loop eigenvalues against
#    eig(A - B K), the margins against margin() (design_check.m);
#  - the controller file: the agreed sections and keys, one row of K per
#    control of the aircraft, as long as the states; a point that has no
#    design (no trim, or no stabilising solution) is left out and says why;
#  - --integrals climb_rate (p11 and the quad): the design model augmented
#    by the integral of (climb-rate command - climb rate), int_climb_rate:
#    the JSON's A and B are jp-lin's in their first rows and columns, bit
#    for bit, A's last row -C of climb_rate (jp-lin --outputs climb_rate's
#    C, bit for bit) and 0, B's 0; its range 0.1 m (weight 100); the
#    controller file's integrals = climb_rate and K rows of the states'
#    gains then the integral's; Octave's lqr on the augmented matrices;
#  - option errors: status 2 and a message naming the option and value.
# Usage: design_app.sh JP_DESIGN JP_LIN
design=$1
lin=$2
. "$(dirname "$0")/testlib.sh"
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$design" --speed 0:28:2 -o "$tmp/p11.ini" --json "$tmp/p11.json" > "$tmp/p11.txt" 2> "$tmp/err" \
    && ok || bad "jp-design p11 0:28:2: $(cat "$tmp/err")"
"$design" --aircraft quad --speed 0:20:2 -o "$tmp/quad.ini" --json "$tmp/quad.json" > /dev/null 2> "$tmp/err" \
    && ok || bad "jp-design quad 0:20:2: $(cat "$tmp/err")"
"$lin" --speed 0:28:2 -o "$tmp/lin" > /dev/null 2>&1 && ok || bad "jp-lin p11 -o"
"$lin" --aircraft quad --speed 0:20:2 -o "$tmp/linq" > /dev/null 2>&1 && ok || bad "jp-lin quad -o"
# with the climb rate's integral
"$design" --speed 0:28:2 --integrals climb_rate -o "$tmp/p11i.ini" --json "$tmp/p11i.json" > "$tmp/p11i.txt" 2> "$tmp/err" \
    && ok || bad "jp-design p11 --integrals climb_rate: $(cat "$tmp/err")"
"$design" --aircraft quad --speed 0:20:2 --integrals climb_rate -o "$tmp/quadi.ini" --json "$tmp/quadi.json" > /dev/null 2> "$tmp/err" \
    && ok || bad "jp-design quad --integrals climb_rate: $(cat "$tmp/err")"
"$lin" --speed 0:28:2 --outputs climb_rate -o "$tmp/lini" > /dev/null 2>&1 && ok || bad "jp-lin p11 --outputs climb_rate -o"
"$lin" --aircraft quad --speed 0:20:2 --outputs climb_rate -o "$tmp/linqi" > /dev/null 2>&1 && ok || bad "jp-lin quad --outputs climb_rate -o"
# the same JSON on stdout with --format json
"$design" --speed 0:28:2 --format json > "$tmp/stdout.json" 2> /dev/null && cmp -s "$tmp/stdout.json" "$tmp/p11.json" \
    && ok || bad "--format json differs from --json FILE"
"$py" - "$tmp" <<'PYEOF' > "$tmp/py.out" 2>&1 && ok || bad "the JSON and controller checks: $(cat "$tmp/py.out")"
import json, sys, os, configparser
tmp = sys.argv[1]
fails = []
def check(c, what):
    if not c:
        fails.append(what)
for name, lindir, n in (("p11", "lin", 15), ("quad", "linq", 11), ("p11i", "lini", 15), ("quadi", "linqi", 11)):
    d = json.load(open(os.path.join(tmp, name + ".json")))
    integ = name.endswith("i")
    check(d.get("integrals") == (["climb_rate"] if integ else None), "%s: integrals %s" % (name, d.get("integrals")))
    if integ:
        check(d["state_ranges"][-1] == 0.1, "%s: the integral's range %s" % (name, d["state_ranges"]))
    pts = d["points"]
    check(len(pts) == n, "%s: %d points" % (name, len(pts)))
    for p in pts:
        lab = "%s %g m/s" % (name, p["airspeed_mps"])
        check(p["status"] == "ok" and p["reason"] == "ok", "%s: %s %s" % (lab, p["status"], p["reason"]))
        if p["status"] != "ok":
            continue
        check(max(e["re"] for e in p["eigenvalues"]) < 0, "%s: closed loop not stable" % lab)
        # jp-lin's matrices at the same point, bit for bit
        L = json.load(open(os.path.join(tmp, lindir, "V%g.json" % p["airspeed_mps"])))
        xi = L["index"]["rigid"]["states"]
        ui = L["index"]["rigid"]["inputs"]
        check([L["states"][i] for i in xi] + (["int_climb_rate"] if integ else []) == p["states"], "%s: states %s" % (lab, p["states"]))
        check([L["inputs"][j] for j in ui] == p["inputs"], "%s: inputs %s" % (lab, p["inputs"]))
        A = [[L["A"][i][j] for j in xi] for i in xi]
        B = [[L["B"][i][j] for j in ui] for i in xi]
        if integ: # dz/dt = cmd - climb_rate: the row -C, B's 0
            check(L["outputs"] == ["climb_rate"], "%s: jp-lin's outputs %s" % (lab, L["outputs"]))
            A = [r + [0.0] for r in A] + [[-L["C"][0][j] + 0.0 for j in xi] + [0.0]]
            B = B + [[0.0] * len(ui)]
            check(p["Q"][-1][-1] == 100, "%s: the integral's weight %s" % (lab, p["Q"][-1][-1]))
        check(A == p["A"], "%s: A is not jp-lin's" % lab)
        check(B == p["B"], "%s: B is not jp-lin's" % lab)
        # the margins: LQR's (the loop at each input, R diagonal) at least 60 deg
        for m in p["margins"]:
            check(m["pm_deg"] is not None and m["pm_deg"] >= 60, "%s %s: phase margin %s" % (lab, m["input"], m["pm_deg"]))
    # the controller file
    cf = configparser.ConfigParser(inline_comment_prefixes=(";",), interpolation=None)
    cf.optionxform = str
    cf.read(os.path.join(tmp, name + ".ini"))
    c = cf["controller"]
    check(c["type"] == "state_feedback" and c["schedule"] == "airspeed_mps", "%s: [controller] %s" % (name, dict(c)))
    states = [s.strip() for s in c["states"].split(",")]
    inputs = [s.strip() for s in c["inputs"].split(",")]
    check(states + (["int_climb_rate"] if integ else []) == pts[0]["states"], "%s: states %s" % (name, states))
    check(c.get("integrals") == ("climb_rate" if integ else None), "%s: integrals %s" % (name, c.get("integrals")))
    check(c["commands"] == "phi:roll, theta:pitch, r:yaw_rate", "%s: commands %s" % (name, c["commands"]))
    secs = [s for s in cf.sections() if s != "controller"]
    check(secs == ["point %d" % (k + 1) for k in range(n)], "%s: sections %s" % (name, secs))
    last = -1
    for k, s in enumerate(secs):
        P = cf[s]
        V = float(P["airspeed_mps"])
        check(V > last and V == pts[k]["airspeed_mps"], "%s: [%s] airspeed %g" % (name, s, V))
        last = V
        check(len(P["x_trim"].split(",")) == len(states), "%s: [%s] x_trim" % (name, s))
        check(len(P["u_trim"].split(",")) == len(inputs), "%s: [%s] u_trim" % (name, s))
        check(sorted(P.keys()) == sorted(["airspeed_mps", "x_trim", "u_trim"] + ["K." + u for u in inputs]), "%s: [%s] keys %s" % (name, s, list(P.keys())))
        for u in inputs:
            row = [float(v) for v in P["K." + u].split(",")]
            want = pts[k]["K"][pts[k]["inputs"].index(u)] if u in pts[k]["inputs"] else [0.0] * len(pts[k]["states"])
            check(row == want, "%s: [%s] K.%s is not the JSON's" % (name, s, u))
if fails:
    print("\n".join(fails))
    sys.exit(1)
PYEOF
# Octave: K, the eigenvalues, the margins
command -v octave > /dev/null || { bad "octave is not installed (./quickstart installs octave and octave-control)"; finish; exit 1; }
(cd "$tmp" && JP_DESIGN_FILES="$tmp/p11.json:$tmp/quad.json:$tmp/p11i.json:$tmp/quadi.json" JP_DESIGN_MARGINS="$tmp/p11.json:$tmp/p11i.json" \
    octave --no-gui --quiet --norc "$here/design_check.m") > "$tmp/out" 2> "$tmp/err"
st=$?
grep -q '^design-octave: [0-9]* passed, 0 failed$' "$tmp/out" && [ "$st" -eq 0 ] && ok \
    || bad "octave (exit $st): $(cat "$tmp/out") $(grep -v 'X11\|GUI\|execution_exception' "$tmp/err")"
# the report: every weight, and per point K, the modes, the margins
grep -q '^   Q Pe  *4.4958.*(range 14914 W)$' "$tmp/p11.txt" && grep -q '^   R thr  *4  *(range 0.5 -)$' "$tmp/p11.txt" \
    && [ "$(grep -c '^   [QR] ' "$tmp/p11.txt")" -eq 13 ] && ok || bad "the weights: $(grep '^   [QR]' "$tmp/p11.txt")"
grep -q '^== p11: LQR design over u v w p q r phi theta Pe int_climb_rate ' "$tmp/p11i.txt" \
    && grep -q '^   Q int_climb_rate 100  *(range 0.1 m)$' "$tmp/p11i.txt" \
    && [ "$(grep -c '^input .* Pe  *int_climb_rate$' "$tmp/p11i.txt")" -eq 15 ] \
    && ok || bad "the report with the integral: $(head -14 "$tmp/p11i.txt")"
[ "$(grep -c '^   gain K:$' "$tmp/p11.txt")" -eq 15 ] && [ "$(grep -c '^   closed-loop modes:$' "$tmp/p11.txt")" -eq 15 ] \
    && [ "$(grep -c '^   margins' "$tmp/p11.txt")" -eq 15 ] && ok || bad "the report's sections"
"$design" --speed 10 --q theta=400,phi=400 --r thr=10 > "$tmp/given.txt" 2>&1 \
    && grep -q '^   Q theta  *400  *(given)$' "$tmp/given.txt" && grep -q '^   R thr  *10  *(given)$' "$tmp/given.txt" \
    && ok || bad "given weights: $(cat "$tmp/given.txt" | head -20)"
# a point with no design: no stabilising solution (the yaw vanes removed:
# the yaw rate is neutral and no control reaches it); with another point
# that has one, the file holds that one and the run exits 1 (0 with
# --keep-going)
st=0; "$design" --set vane.yaw.area=0 --speed 0 -o "$tmp/none.ini" --json "$tmp/none.json" > "$tmp/out" 2> "$tmp/err" || st=$?
[ "$st" -eq 1 ] && [ ! -e "$tmp/none.ini" ] && grep -q 'speed 0: no design: .*not stabilisable' "$tmp/err" \
    && grep -q '"status": "no_design", "reason": "the stable deflating subspace' "$tmp/none.json" \
    && ok || bad "unstabilisable (exit $st): $(cat "$tmp/err")"
# the tandem trims level only at hover (not laterally symmetric)
st=0; "$design" --aircraft tandem --speed 0:2:2 -o "$tmp/t.ini" --json "$tmp/t.json" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 1 ] && grep -q '^\[point 1\]$' "$tmp/t.ini" && ! grep -q '^\[point 2\]' "$tmp/t.ini" \
    && grep -q '"airspeed_mps": 2, "status": "no_trim", "reason": "no linearisation: not converged' "$tmp/t.json" \
    && ok || bad "a point that does not trim (exit $st): $(cat "$tmp/err")"
"$design" --aircraft tandem --speed 0:2:2 --keep-going -o "$tmp/t.ini" > /dev/null 2>&1 && ok || bad "--keep-going"
# a general trim that fails has no airspeed (null): the point's speed_mps,
# its --speed value, names it (the tandem runs out of power from 26 m/s)
"$design" --aircraft tandem --climb 0 --speed 24:26:2 --keep-going --json "$tmp/t2.json" > /dev/null 2>&1 \
    && grep -q '"airspeed_mps": 23.99[0-9]*, "status": "ok", "reason": "ok", "speed_mps": 24,' "$tmp/t2.json" \
    && grep -q '"airspeed_mps": null, "status": "no_trim", "reason": "no linearisation: infeasible: .*", "speed_mps": 26,' "$tmp/t2.json" \
    && ok || bad "a general trim that fails, its speed_mps: $(grep -o '"airspeed_mps[^[]*' "$tmp/t2.json")"
# option errors: status 2, the option and the value named
err2() { # EXPECTED-MESSAGE ARGS...
    want=$1; shift
    st=0; "$design" "$@" -o "$tmp/bad.ini" > "$tmp/out" 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -q -- "$want" "$tmp/err" && [ ! -e "$tmp/bad.ini" ] && ok || bad "$* (exit $st): $(cat "$tmp/err")"
}
err2 "--q: 'bogus' is not a state of the design model (u v w p q r phi theta Pe)" --speed 0 --q bogus=1
err2 "--q u=nan: the weight of u, 'nan', is not a number" --speed 0 --q u=nan
err2 "--q u=-1: the weight of u is -1: expected 0 to 1e30" --speed 0 --q u=-1
err2 "--q: u is given twice" --speed 0 --q u=1,u=2
err2 "--q: u is given twice" --speed 0 --q u=1 --q u=2
err2 "--r xi=0: the weight of xi is 0: expected above 0 (R positive definite" --speed 0 --r xi=0
err2 "--r thr=inf: the weight of thr, 'inf', is not a number" --speed 0 --r thr=inf
err2 "--r: 'eta_deg' is not a control of the design model (xi eta zeta thr)" --speed 0 --r eta_deg=1
err2 "--q u: 'u' is not NAME=WEIGHT" --speed 0 --q u
err2 "--q u=1e400: the weight of u, '1e400', is not a number" --speed 0 --q u=1e400
err2 "--q: 'v' is not a state of the design model (u w q theta Pe)" --speed 0 --model long --q v=1
err2 "--speed: the speeds must be strictly increasing" --speed 10:0:-2
err2 "--pitch: jp-design schedules on airspeed" --pitch 0
err2 "--format csv: jp-design prints tables or JSON" --format csv
err2 "--commands phi:bank: 'phi:bank': expected a state" --commands phi:bank
err2 "--commands phi:roll,theta:roll: theta or roll given twice" --commands phi:roll,theta:roll
err2 "--json $tmp/bad.ini: the same file as -o" --json "$tmp/bad.ini"
err2 "--integrals altitude: expected climb_rate or none" --speed 0 --integrals altitude
err2 "--integrals climb_rate: the lat model has no climb rate" --speed 0 --model lat --integrals climb_rate
err2 "--commands int_climb_rate:pitch: 'int_climb_rate:pitch': expected a state" --speed 0 --integrals climb_rate --commands int_climb_rate:pitch
err2 "--q: 'int_climb_rate' is not a state of the design model (u v w p q r phi theta Pe)" --speed 0 --q int_climb_rate=1
st=0; "$design" --speed 0 --json - -o - > "$tmp/out" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q -- "--json -: the same file as -o (standard output holds one of them)" "$tmp/err" \
    && [ ! -s "$tmp/out" ] && ok || bad "--json - -o - (exit $st): $(cat "$tmp/err")"
# -o into a missing directory: status 2, nothing written
st=0; "$design" --speed 0 -o "$tmp/no/such.ini" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && ok || bad "-o into a missing directory (exit $st): $(cat "$tmp/err")"
# the long model: K's rows of the roll and yaw controls are zeros
"$design" --speed 10 --model long -o "$tmp/long.ini" > /dev/null 2>&1 \
    && grep -q '^states = u, w, q, theta, Pe$' "$tmp/long.ini" && grep -q '^commands = theta:pitch$' "$tmp/long.ini" \
    && grep -q '^K.xi = 0, 0, 0, 0, 0$' "$tmp/long.ini" && ok || bad "--model long: $(cat "$tmp/long.ini")"
# the Riccati solution's residual: about 1e-13 across p11's envelope, no
# warning; a weight of 1e30 beside Bryson's (allowed) leaves it loose at
# 5e-3, said (a K 0.75 % off was printed silently before)
"$design" --speed 0:28:14 --json "$tmp/res.json" > /dev/null 2> "$tmp/err" \
    && ! grep -q "loose" "$tmp/err" \
    && /usr/bin/python3 -c 'import json,sys; r=[p["riccati_residual"] for p in json.load(open(sys.argv[1]))["points"]]; sys.exit(not (len(r) == 3 and max(r) < 1e-11))' "$tmp/res.json" \
    && ok || bad "the residual across the envelope: $(cat "$tmp/err")"
"$design" --speed 10 --q theta=1e30 > /dev/null 2> "$tmp/err" \
    && grep -q "warning: speed 10: the Riccati solution is loose: its residual is 0.00[0-9]* of its terms" "$tmp/err" \
    && ok || bad "a weight of 1e30: $(cat "$tmp/err")"
finish
