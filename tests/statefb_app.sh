#!/bin/sh
# Controller files in the apps: an LQR schedule designed by Octave's
# control package (lqr on jp-lin's own A, B at 0 and 10 m/s, the climb
# rate's integral from jp-lin's C of climb_rate) written as a controller
# file; jp-lin --closed-loop FILE's roots equal Octave's eig(A - B K) at
# each scheduled airspeed; jp-sim --controller FILE flies it (a pitch step
# tracked, a climb-rate step held by the integral, the schedule left and
# said); K = 0 with the trim flies as --controller none; --hq with a file;
# a bad file is an error with file and line, status 2.
# jp-fit --controller FILE fits through it: the duct height of a flight
# flown by the file with the ducts 5 cm lower comes back from noise-free
# data.
# Usage: statefb_app.sh JP_LIN JP_SIM JP_FIT
lin=$1
sim=$2
fit=$3
. "$(dirname "$0")/testlib.sh"
command -v octave > /dev/null || { bad "octave is not installed (./quickstart installs octave and octave-control)"; finish; exit 1; }

# the design: jp-lin's matrices, Octave's lqr, the controller file
"$lin" --speed 0:10:10 --outputs climb_rate -o "$tmp/lin" --print modes > /dev/null 2> "$tmp/err" \
    && ok || bad "jp-lin -o: $(cat "$tmp/err")"
cat > "$tmp/design.m" << 'EOF'
pkg load control
speeds = [0 10];
f = fopen('lqr.ini', 'w');
g = fopen('lqr-eig.txt', 'w');
fprintf(f, '; an LQR schedule from Octave (tests/statefb_app.sh)\n[controller]\ntype = state_feedback\n');
fprintf(f, 'aircraft = p11\nstates = u, v, w, p, q, r, phi, theta, Pe\ninputs = xi, eta, zeta, thr\n');
fprintf(f, 'commands = phi:roll, theta:pitch\nintegrals = climb_rate\nschedule = airspeed_mps\n');
names = {'xi', 'eta', 'zeta', 'thr'};
for k = 1:numel(speeds)
  run(sprintf('lin/V%d.m', speeds(k)));
  r = rigid;
  % the integral of (command - climb rate): dz/dt = -C_climb x
  Aa = [A(r, r) zeros(9, 1); -C(1, r) 0];
  Ba = [B(r, :); zeros(1, 4)];
  xs = [1 1 1 0.1 0.1 0.1 0.1 0.1 2000 1];   % Bryson: the states' sizes, and 1 m of the integral
  us = [0.1 0.1 0.1 0.05];
  K = lqr(Aa, Ba, diag(1 ./ xs.^2), diag(1 ./ us.^2));
  fprintf(f, '\n[point %d]\nairspeed_mps = %d\nx_trim = %s\nu_trim = %s\n', k, speeds(k), ...
          strjoin(arrayfun(@(v) sprintf('%.17g', v), xtrim(r)', 'UniformOutput', false), ', '), ...
          strjoin(arrayfun(@(v) sprintf('%.17g', v), utrim', 'UniformOutput', false), ', '));
  for i = 1:4
    fprintf(f, 'K.%s = %s\n', names{i}, strjoin(arrayfun(@(v) sprintf('%.17g', v), K(i, :), 'UniformOutput', false), ', '));
  end
  e = eig(Aa - Ba * K);
  for i = 1:numel(e)
    if imag(e(i)) >= 0
      fprintf(g, '%d %.17g %.17g\n', speeds(k), real(e(i)), imag(e(i)));
    end
  end
end
fclose(f);
fclose(g);
EOF
(cd "$tmp" && octave --no-gui --quiet --norc design.m) > "$tmp/oct.out" 2>&1 && [ -s "$tmp/lqr.ini" ] \
    && ok || bad "octave lqr: $(cat "$tmp/oct.out")"

# the closed loop's roots: jp-lin's modes = Octave's eig(A - B K), 1e-6 relative
"$lin" --speed 0:10:10 --closed-loop "$tmp/lqr.ini" --print modes --format csv > "$tmp/cl.csv" 2> "$tmp/err" \
    && ok || bad "jp-lin --closed-loop FILE: $(cat "$tmp/err")"
awk -F, 'NR == FNR { split($0, f, " "); v[NR] = f[1]; re[NR] = f[2]; im[NR] = f[3]; n = NR; next }
    FNR > 1 { m++; V[m] = $1; R[m] = $6; I[m] = $7; D[m] = $16 }
    END {
        if (n < 10) { print "only " n " roots from octave"; exit 1 }
        if (m != n) { print m " modes from jp-lin, " n " roots from octave"; exit 1 }
        for (i = 1; i <= n; i++) {
            best = 1e300
            for (j = 1; j <= m; j++) if (V[j] == v[i]) {
                d = (R[j] - re[i]) ^ 2 + (I[j] - im[i]) ^ 2
                if (d < best) best = d
            }
            s = re[i] ^ 2 + im[i] ^ 2; if (s < 1) s = 1
            if (sqrt(best / s) > 1e-6) { print "V " v[i] ": root " re[i] "+" im[i] "i: nearest off by " sqrt(best / s); exit 1 }
            if (re[i] >= 0) { print "unstable design root " re[i]; exit 1 }
        }
    }' "$tmp/lqr-eig.txt" "$tmp/cl.csv" > "$tmp/cmp" && ok || bad "closed-loop roots against octave: $(cat "$tmp/cmp")"
grep -q "int_climb_rate" "$tmp/cl.csv" && ok || bad "the integral state among the modes' dominant states: $(head -3 "$tmp/cl.csv")"
# the table names the controller by its file
"$lin" --speed 0 --closed-loop "$tmp/lqr.ini" --print modes > "$tmp/cl.txt" 2>&1 \
    && grep -q "^== p11, closed loop, controller $tmp/lqr.ini: airspeed 0 m/s" "$tmp/cl.txt" \
    && ok || bad "jp-lin --closed-loop FILE table: $(head -2 "$tmp/cl.txt")"
# -o DIR: the states of the closed loop, the integral's named, B over the commands
"$lin" --speed 10 --closed-loop "$tmp/lqr.ini" -o "$tmp/clo" --print modes > /dev/null 2> "$tmp/err" \
    && grep -q "'int_climb_rate \[m\]'" "$tmp/clo/V10.m" && grep -q "cmd_climb_rate" "$tmp/clo/V10.m" \
    && [ "$(grep -c . "$tmp/clo/V10_A.csv")" -eq 15 ] \
    && ok || bad "jp-lin --closed-loop FILE -o: $(cat "$tmp/err"; head -3 "$tmp/clo/V10.m")"
# --hq: the metrics of the closed loop, pitch and roll attitude-commanded
"$lin" --speed 0 --closed-loop "$tmp/lqr.ini" --hq --format csv > "$tmp/hq.csv" 2> "$tmp/err" \
    && awk -F, 'NR == 2 { if ($3 != c || !($4 <= 1e-9) || !($5 > 0) || $5 == "NaN" || $10 == "NaN") exit 1; ok = 1 } END { exit !ok }' c="$tmp/lqr.ini" "$tmp/hq.csv" \
    && ok || bad "jp-lin --closed-loop FILE --hq: $(cat "$tmp/err" "$tmp/hq.csv")"

# jp-sim flies it: a pitch step followed (to -3.8 deg: the design also holds u
# at the trim's, so theta stops short of the command; without the command's
# reference it would stay at 0), the climb rate brought to its command by the
# integral (1 m/s within 0.02 at 30 s; 1.096 at 15 s)
"$sim" --controller "$tmp/lqr.ini" --step pitch:-5:1 --step climb_rate:1:1 --duration 30 --output-step 0.05 \
    -o "$tmp/fly.csv" > "$tmp/fly.out" 2> "$tmp/fly.err" && ok || bad "jp-sim --controller FILE: $(cat "$tmp/fly.out" "$tmp/fly.err")"
grep -q "^done: ran to t = 30.000 s ($tmp/lqr.ini)" "$tmp/fly.out" && ok || bad "summary: $(cat "$tmp/fly.out")"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { t = $c["t_s"] } t >= 29.99 { th = $c["theta_deg"]; cr = $c["climb_rate_mps"]; cp = $c["cmd_pitch_deg"]; found = 1 }
    END { if (!found || cp != -5 || !(th < -3 && th > -5) || (cr - 1) ^ 2 > 0.02 ^ 2) { print "theta " th " cmd " cp " climb " cr; exit 1 } }' \
    "$tmp/fly.csv" > "$tmp/cmp" && ok || bad "the flight's end: $(cat "$tmp/cmp")"
# within the schedule (the flight reaches 3 m/s) nothing is said; with the
# second point at 2 m/s the flight leaves it, said once
! grep -q "schedule" "$tmp/fly.err" && ok || bad "inside the schedule: $(cat "$tmp/fly.err")"
sed 's/^airspeed_mps = 10$/airspeed_mps = 2/' "$tmp/lqr.ini" > "$tmp/lqr2.ini"
"$sim" --controller "$tmp/lqr2.ini" --step pitch:-5:1 --duration 30 > /dev/null 2> "$tmp/fly.err" \
    && [ "$(grep -c "left the schedule" "$tmp/fly.err")" -eq 1 ] \
    && grep -q "warning: the flight left the schedule at t = [0-9.]* s (the controller file's airspeeds are 0 to 2 m/s" "$tmp/fly.err" \
    && ok || bad "the schedule left, said once: $(cat "$tmp/fly.err")"

# a long decimal (0.000...01, 203 characters) is a number (it was "not a
# number" past 127 characters)
awk -v z="0.$(printf '%0200d' 0)1" '/^K.thr/ { sub(/= [^,]*/, "= " z) } { print }' "$tmp/lqr.ini" > "$tmp/long.ini"
grep -q "^K.thr = 0\.0\{200\}1," "$tmp/long.ini" && "$lin" --speed 0 --closed-loop "$tmp/long.ini" --print modes > /dev/null 2> "$tmp/err" \
    && ok || bad "a 203-character number in a controller file: $(cat "$tmp/err")"

# jp-fit --controller FILE: the flight the file flies with the ducts at
# 0.30 m (p11's 0.25), noise-free, fitted from 0.25 through the same file:
# 0.30 again (to 1e-6 of it: the fit's own precision on data its model
# made; 6e-10 today); the recorded commands are the file's (attitude)
# pitch_deg, a step at a sample (--commands hold: linear ones would put a
# ramp there, and 0.2997 comes back)
"$sim" --set duct.position.z=0.30 --controller "$tmp/lqr.ini" --step pitch:-5:1 --duration 10 \
    --output-step 0.05 -o "$tmp/fitfly.csv" > /dev/null 2> "$tmp/err" \
    && "$fit" --free duct.position.z --controller "$tmp/lqr.ini" --flight-data "$tmp/fitfly.csv" \
        --columns theta_deg,q_radps --sigma theta_deg=0.1 --sigma q_radps=0.01 --commands hold --format csv > "$tmp/fit.csv" 2> "$tmp/fit.err" \
    && awk -F, 'NR == 2 { e = $4 - 0.30; if (e < 0) e = -e; if ($1 == "duct.position.z" && e < 3e-7) ok = 1 } END { exit !ok }' "$tmp/fit.csv" \
    && ok || bad "jp-fit --controller FILE: $(cat "$tmp/err" "$tmp/fit.err" "$tmp/fit.csv")"
# the same flight fitted through the paper's attitude controller instead
# (another controller than the one that flew it) does not come back to 0.30
"$fit" --free duct.position.z --controller attitude --flight-data "$tmp/fitfly.csv" \
    --columns theta_deg,q_radps --sigma theta_deg=0.1 --sigma q_radps=0.01 --commands hold --format csv > "$tmp/fita.csv" 2> /dev/null
awk -F, 'NR == 2 { e = $4 - 0.30; if (e < 0) e = -e; if (e > 1e-3) ok = 1 } END { exit !ok }' "$tmp/fita.csv" \
    && ok || bad "the wrong controller fits the file's flight: $(cat "$tmp/fita.csv")"
sed 's/^K.thr = \(.*\), [^,]*$/K.thr = \1/' "$tmp/lqr.ini" > "$tmp/fshort.ini"
st=0; "$fit" --free duct.position.z --controller "$tmp/fshort.ini" --flight-data "$tmp/fitfly.csv" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "fshort.ini:[0-9]*: K.thr: 9 numbers, expected 10" "$tmp/err" \
    && ok || bad "jp-fit --controller with a bad file (exit $st): $(cat "$tmp/err")"

# K = 0 and the trim: the flight of --controller none, state for state
awk '/^\[point 2\]/ { exit } /^K\./ { sub(/=.*/, "= 0, 0, 0, 0, 0, 0, 0, 0, 0, 0") } { print }' "$tmp/lqr.ini" > "$tmp/k0.ini"
"$sim" --controller "$tmp/k0.ini" --step pitch:-5:1 --duration 5 -o "$tmp/k0.csv" > /dev/null 2> "$tmp/err" \
    && "$sim" --controller none --duration 5 -o "$tmp/none.csv" > /dev/null 2>> "$tmp/err" \
    && cut -d, -f1-27 "$tmp/k0.csv" > "$tmp/k0s.csv" && cut -d, -f1-27 "$tmp/none.csv" > "$tmp/nones.csv" \
    && csv_near "$tmp/k0s.csv" "$tmp/nones.csv" 1e-9 \
    && ok || bad "K = 0 against --controller none: $(cat "$tmp/err"; diff "$tmp/k0s.csv" "$tmp/nones.csv" | head -4)"

# a bad file: file and line, status 2; a missing one; the help says so
sed 's/^K.thr = \(.*\), [^,]*$/K.thr = \1/' "$tmp/lqr.ini" > "$tmp/short.ini"
line=$(grep -n '^K.thr' "$tmp/short.ini" | head -1 | cut -d: -f1)
for app in "$sim --controller" "$lin --closed-loop"; do
    st=0; $app "$tmp/short.ini" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -q "$tmp/short.ini:$line: K.thr: 9 numbers, expected 10" "$tmp/err" \
        && ok || bad "$app short K row (exit $st): $(cat "$tmp/err")"
    st=0; $app "$tmp/nothere.ini" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -q "nothere.ini: expected .*rate or attitude, or a controller file: no such file" "$tmp/err" \
        && ok || bad "$app missing file (exit $st): $(cat "$tmp/err")"
done
printf 'x_trim = nan\n' > "$tmp/nan.ini"
st=0; "$sim" --controller "$tmp/nan.ini" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "nan.ini:1: x_trim: key before any \[section\]" "$tmp/err" && ok || bad "key before a section: $(cat "$tmp/err")"
"$sim" --help | grep -q "Any other value is the path of a controller file" && ok || bad "jp-sim --help"
"$lin" --help | grep -q "closed-loop rate|attitude|FILE" && ok || bad "jp-lin --help"
"$fit" --help | grep -q "controller none|rate|attitude|FILE" && ok || bad "jp-fit --help"
finish
