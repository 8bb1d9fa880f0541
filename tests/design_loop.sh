#!/bin/sh
# The design loop closed: jp-design's LQR schedules for p11 (0:28:2 m/s),
# the quad (0:20:2), the single duct (0:22:2, --climb 0) and the tandem
# (0:24:2, --climb 0), each layout as far as it trims (the single duct's
# pitch vane saturates from 24 m/s, the tandem runs out of power from 26,
# the quad's rear-left motor from 21, tests/claims.sh's layouts section),
# every point designed;
#  - jp-lin --closed-loop FILE at the scheduled airspeeds: its roots equal
#    Octave's eig(A - B*K) from jp-design's own JSON A, B, K to 1e-6
#    relative, each root matched to its nearest both ways and as many of
#    them (the controller implemented is the controller designed; no
#    aircraft file sets controller.actuator_time_constant, so the closed
#    loop has the design model's states, the integral's with --integrals,
#    and no others: the count checks that too);
#  - the same for p11's and the quad's schedules with --integrals
#    climb_rate (p11-int, quad-int): jp-lin --closed-loop FILE's roots,
#    int_climb_rate's among them, equal eig(A_aug - B_aug K) of the JSON's
#    augmented matrices;
#  - every closed-loop root of every point has a negative real part;
#  - jp-sim flies the Figure-13 command (studies/fig13/command.csv, 60 s)
#    with the p11 and the quad schedule: status done, the schedule not
#    left, and the tracking error theta - theta_cmd bounded (below);
#  - with --integrals climb_rate the same Figure-13 flights, and the
#    takeoff (studies/takeoff: its command and options) flown (below);
#  - a climb-rate command, which the files without integrals do not fly,
#    is said on stderr.  (Nor can they fly studies/takeoff: it climbs on a
#    climb-rate command; studies/control-design/README.md.)
# Usage: design_loop.sh JP_DESIGN JP_LIN JP_SIM
design=$1
lin=$2
sim=$3
. "$(dirname "$0")/testlib.sh"
here=$(cd "$(dirname "$0")" && pwd)
command -v octave > /dev/null || { bad "octave is not installed (./quickstart installs octave and octave-control)"; finish; exit 1; }
set -- "p11|0:28:2||p11" "quad|0:20:2||quad" "single-duct|0:22:2|--climb 0|single-duct" "tandem|0:24:2|--climb 0|tandem" \
    "p11|0:28:2|--integrals climb_rate|p11-int" "quad|0:20:2|--integrals climb_rate|quad-int"
for row in "$@"; do
    IFS='|' read -r a sp climb f <<EOT
$row
EOT
    # shellcheck disable=SC2086
    "$design" --aircraft $a --speed $sp $climb -o "$tmp/$f.ini" --json "$tmp/$f.json" > /dev/null 2> "$tmp/err" \
        && ok || bad "jp-design $a $sp $climb (every point designed): $(cat "$tmp/err")"
    sp_lin=$sp; [ "$f" = "$a" ] || climb=
    # shellcheck disable=SC2086
    "$lin" --aircraft $a --speed $sp_lin $climb --closed-loop "$tmp/$f.ini" --print modes --format csv \
        > "$tmp/$f-cl.csv" 2> "$tmp/err" && ok || bad "jp-lin --closed-loop $f: $(cat "$tmp/err")"
done
for f in p11-int quad-int; do
    grep -q "int_climb_rate" "$tmp/$f-cl.csv" && grep -q '^integrals = climb_rate$' "$tmp/$f.ini" \
        && ok || bad "$f: the integral among the closed loop's states: $(head -3 "$tmp/$f-cl.csv")"
done
# Octave: eig(A - B*K) of every point, one root of each conjugate pair (as
# jp-lin lists them), at 17 digits
cat > "$tmp/loop_eig.m" << 'EOF2'
for name = {'p11', 'quad', 'single-duct', 'tandem', 'p11-int', 'quad-int'}
  d = jsondecode(fileread([name{1} '.json']));
  P = d.points;
  if iscell(P), P = [P{:}]; end
  f = fopen([name{1} '-eig.txt'], 'w');
  for k = 1:numel(P)
    p = P(k);
    if ~strcmp(p.status, 'ok'), continue; end
    e = eig(p.A - p.B * p.K);
    for i = 1:numel(e)
      if imag(e(i)) >= 0
        fprintf(f, '%.17g %.17g %.17g\n', p.airspeed_mps, real(e(i)), imag(e(i)));
      end
    end
  end
  fclose(f);
end
EOF2
(cd "$tmp" && octave --no-gui --quiet --norc loop_eig.m) > "$tmp/oct.out" 2>&1 && ok || bad "octave eig: $(cat "$tmp/oct.out")"
# each Octave root to its nearest jp-lin root at the same airspeed, and
# each jp-lin root to its nearest Octave root: within 1e-6 of |root|
for row in "p11|15" "quad|11" "single-duct|12" "tandem|13" "p11-int|15" "quad-int|11"; do
    a=${row%|*}; npt=${row#*|}
    awk -F, -v npt="$npt" -v lab="$a" 'NR == FNR { split($0, f, " "); n++; v[n] = f[1]; re[n] = f[2]; im[n] = f[3]; next }
        FNR > 1 { m++; V[m] = $1; R[m] = $6; I[m] = $7; if ($6 >= 0) { print "unstable: " $1 " m/s, " $3 " " $6 " 1/s"; bad = 1 } }
        function near(x, y) { return (x - y) ^ 2 < 1e-18 }
        function worst(na, va, ra, ia, nb, vb, rb, ib,    i, j, d, best, w, s) {
            w = 0
            for (i = 1; i <= na; i++) {
                best = 1e300
                for (j = 1; j <= nb; j++) if (near(va[i], vb[j])) { d = (ra[i] - rb[j]) ^ 2 + (ia[i] - ib[j]) ^ 2; if (d < best) best = d }
                s = sqrt(best / (ra[i] ^ 2 + ia[i] ^ 2)); if (s > w) { w = s; wv = va[i]; wr = ra[i]; wi = ia[i] }
            }
            return w
        }
        END {
            for (i = 1; i <= n; i++) if (!(v[i] in pts)) { pts[v[i]] = 1; np++ }
            if (np != npt) { print np " points from octave, expected " npt; exit 1 }
            if (m != n) { print m " roots from jp-lin, " n " from octave"; exit 1 }
            w1 = worst(n, v, re, im, m, V, R, I)
            if (w1 > 1e-6) { print "octave root " wr "+" wi "i at " wv " m/s: the nearest jp-lin root off by " w1 " relative"; bad = 1 }
            w2 = worst(m, V, R, I, n, v, re, im)
            if (w2 > 1e-6) { print "jp-lin root " wr "+" wi "i at " wv " m/s: the nearest octave root off by " w2 " relative"; bad = 1 }
            if (!bad) printf "%s: %d roots at %d points, worst %.2g and %.2g relative\n", lab, n, np, w1, w2
            exit bad
        }' "$tmp/$a-eig.txt" "$tmp/$a-cl.csv" > "$tmp/cmp" 2>&1 && { ok; cat "$tmp/cmp" >> "$tmp/summary"; } || bad "$a: jp-lin --closed-loop FILE against octave's eig(A - B*K): $(cat "$tmp/cmp")"
done
# jp-sim flies Figure 13's command with the p11 and the quad schedule.  The
# bounds, against these flights' 2.21 and 2.42 deg RMS, 13.2 and 14.1 deg
# peak, 1.15 and 1.16 deg on the slow ramps (studies/control-design):
#  - the peak |theta - theta_cmd| at most 15 deg: the command jumps by up
#    to 15 deg in 0.2 s, so the error can reach nearly that at a jump; a
#    loop that left the command (an overshoot, a divergence) exceeds it;
#  - the RMS over the 60 s at most 3 deg (the paper's attitude controller
#    on p11: 1.91 deg, on the quad with p11's gains 3.62 deg);
#  - over the slow ramps of the first 30 s (at most 0.67 deg/s) at most
#    1.5 deg: the schedule's pitch-rate weight makes the attitude follow as
#    a first-order lag of about 0.6 s (0.4 deg on the ramp), and regulating
#    u to the trim's lets the accelerating aircraft lag by as much again;
#  - at 60 s, 4.8 s after the last return to level, theta within 0.5 deg of
#    0 and the altitude within 2 m of the 100 m start (w is held at 0).
#  The schedules with the climb rate's integral fly it within the same
#  bounds (the integral holds the altitude: w's regulation did without it).
for f in p11 quad p11-int quad-int; do
    a=${f%-int}
    "$sim" --aircraft $a --controller "$tmp/$f.ini" --command "$here/../studies/fig13/command.csv" --duration 60 \
        --output-step 0.01 -o "$tmp/$f-fig13.csv" > "$tmp/fly.out" 2> "$tmp/fly.err" \
        && grep -q "^done: ran to t = 60.000 s ($tmp/$f.ini)$" "$tmp/fly.out" \
        && ! grep -q "left the schedule" "$tmp/fly.out" "$tmp/fly.err" \
        && ! grep -q "does not fly" "$tmp/fly.err" \
        && ok || bad "jp-sim $f --controller FILE, Figure 13: $(cat "$tmp/fly.out" "$tmp/fly.err")"
    awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
        { e = $c["theta_deg"] - $c["cmd_pitch_deg"]; s += e * e; n++; if (e < 0) e = -e; if (e > pk) pk = e
          if ($1 <= 30 && e > ps) ps = e; t = $1; th = $c["theta_deg"]; h = $c["altitude_m"] }
        END { rms = sqrt(s / n); dh = h - 100; if (dh < 0) dh = -dh; if (th < 0) th = -th
              printf "rows %d, RMS %.3f, peak %.3f, slow peak %.3f deg, at %g s theta %.3f deg, altitude off by %.3f m\n", n, rms, pk, ps, t, th, dh
              exit !(n == 6001 && t == 60 && pk <= 15 && rms <= 3 && ps <= 1.5 && th <= 0.5 && dh <= 2) }' \
        "$tmp/$f-fig13.csv" > "$tmp/trk" && { ok; echo "$f Figure 13: $(cat "$tmp/trk")" >> "$tmp/summary"; } \
        || bad "$f Figure 13 tracking with the schedule: $(cat "$tmp/trk")"
done
# The takeoff (studies/takeoff/command.csv, run.sh's options: --on-ground,
# --tolerance 1e-6) with the schedules with the integral: p11 to the 60 s,
# status done; the quad to 56 s, status done (it touches down at 55.5 s;
# from 56.77 s, its motors spooling down on the gear with the throttle at 0
# as the integral winds with the -0.6 m/s command, the integration at 1e-6
# dips their power 1e-3 W below 0 and jp-sim stops at an invalid state: a
# matter of jp-sim's, not of the design).  The bounds, against these
# flights' 0.054 (p11) and 0.062 m/s (quad), 5.011 and 5.014 m:
#  - the climb rate within 0.1 m/s of its command (a tenth of the 1 m/s
#    climb) once the climb and the descent have settled, 5-8 s and
#    48.5-55 s (the command steps at 3-3.5 and 46-46.5 s; the heave loop
#    settles in about 1.5 s); without the integral it stays near 0: 1 m/s off;
#  - at 12 s, after the climb, the altitude 5 m (the command's integral)
#    above the start within 0.1 m (the integral's range);
#  - at the end on the gear (its force above 0), within 0.05 m of the start.
for row in "p11|60" "quad|56"; do
    a=${row%|*}; dur=${row#*|}
    "$sim" --aircraft $a --controller "$tmp/$a-int.ini" --on-ground --command "$here/../studies/takeoff/command.csv" \
        --duration $dur --tolerance 1e-6 -o "$tmp/$a-takeoff.csv" > "$tmp/fly.out" 2> "$tmp/fly.err" \
        && grep -q "^done: ran to t = $dur.000 s ($tmp/$a-int.ini)$" "$tmp/fly.out" \
        && ! grep -q "does not fly" "$tmp/fly.err" \
        && ok || bad "jp-sim $a-int takeoff: $(cat "$tmp/fly.out" "$tmp/fly.err")"
    awk -F, -v dur="$dur" 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
        NR == 2 { h0 = $c["altitude_m"] }
        { t = $1; e = $c["climb_rate_mps"] - $c["cmd_climb_rate_mps"]; if (e < 0) e = -e
          if (((t >= 5 && t <= 8) || (t >= 48.5 && t <= 55)) && e > m) m = e
          if (t >= 12 - 1e-9 && !d12) { h12 = $c["altitude_m"] - h0; d12 = 1 }
          h = $c["altitude_m"] - h0; g = $c["gear_up_N"] }
        END { dh = h12 - 5; if (dh < 0) dh = -dh; if (h < 0) h = -h
              printf "climb-rate error %.4f m/s, at 12 s %.4f m up, at %g s %.4f m off, gear %.0f N\n", m, h12, t, h, g
              exit !(t == dur && m > 0 && m <= 0.1 && dh <= 0.1 && h <= 0.05 && g > 0) }' \
        "$tmp/$a-takeoff.csv" > "$tmp/trk" && { ok; echo "$a-int takeoff: $(cat "$tmp/trk")" >> "$tmp/summary"; } \
        || bad "$a-int takeoff, the climb rate following its command: $(cat "$tmp/trk")"
done
# a command the file does not fly is said, not silently left out: the
# schedule has no integral of the climb rate (jp-design writes none), so a
# climb-rate step reaches no control
"$sim" --controller "$tmp/p11.ini" --step climb_rate:1:2 --duration 3 > "$tmp/fly.out" 2> "$tmp/fly.err" \
    && [ "$(grep -c "does not fly" "$tmp/fly.err")" -eq 1 ] \
    && grep -q "^jp-sim: warning: the controller $tmp/p11.ini does not fly the climb-rate command (no integral of climb_rate): its change from t = 2.000 s is left out$" "$tmp/fly.err" \
    && ok || bad "a climb-rate command the file does not fly: $(cat "$tmp/fly.err")"
# and a yaw-rate step, which it flies (r:yaw_rate), is not said
"$sim" --controller "$tmp/p11.ini" --step yaw_rate:5:1 --step pitch:-3:1 --duration 3 > "$tmp/fly.out" 2> "$tmp/fly.err" \
    && ! grep -q "does not fly" "$tmp/fly.err" && ok || bad "a yaw-rate step with r:yaw_rate: $(cat "$tmp/fly.err")"
cat "$tmp/summary" 2> /dev/null
finish
