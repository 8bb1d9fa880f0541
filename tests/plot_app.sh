#!/bin/sh
# The plots of every app that draws (jp-sim --plot, jp-fit --plot, jp-sweep
# -o DIR --plot, jp-lin --hq -o DIR's Bode plots) against hostile names and
# failures (apps/common/plot.c): a name is data, never a command (names that
# start with '|' or '<', a backquote, '~'), a line break in a name plots
# that very file, a plot that cannot be written whole (a file size limit)
# is removed and named, with status 2, an output gnuplot cannot read back
# (a FIFO, standard output) is refused before the run, a missing gnuplot
# is a clear error, a stop signal removes a plot's temporaries, and a
# figure's style is the one found first in $JETPACK_PLOT_PATH.
# Usage: plot_app.sh JP_SIM JP_FIT JP_SWEEP JP_LIN MEASURED_TRIMS_CSV
abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; } # the tests run in $tmp/w
sim=$(abs "$1")
fit=$(abs "$2")
sweep=$(abs "$3")
lin=$(abs "$4")
data=$(abs "$5")
src=$(cd "$(dirname "$0")/.." && pwd) # the figures' styles, apps/plots
. "$(dirname "$0")/testlib.sh"
gp=$(command -v gnuplot) || { bad "gnuplot is not installed (the quick start installs gnuplot-nox)"; finish; exit 1; }

# a whole PNG: its signature, and its last 12 bytes the IEND chunk; a whole SVG ends with </svg>
png_ok() {
    [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
        && [ "$(tail -c 12 "$1" | od -An -tx1 | tr -d ' \n')" = "0000000049454e44ae426082" ]
}
svg_ok() { tail -c 20 "$1" | grep -q '</svg>'; }
both_ok() { png_ok "$1.png" && svg_ok "$1.svg"; }
# no temporary of any output left in directory $1
no_tmp() { [ -z "$(ls -A "$1" | grep '\.tmp\.')" ]; }
nl=$(printf '\nx'); nl=${nl%x}
w=$tmp/w
mkdir "$w"
sim_run() { "$sim" --duration 1 --output-step 0.1 "$@"; }
fit_run() { "$fit" --free duct.position.z --trim-data "$data" "$@"; }
sweep_run() { "$sweep" --param duct.position.z=-0.4:0.4:0.4 --pitch 0:20:10 "$@"; }
lin_run() { "$lin" --closed-loop attitude --hq --speed 0 "$@"; }

# 1. names that gnuplot would take for commands: run in $w, where each
# would make a file PWNED...; every plot is made under its exact name
cd "$w" || exit 1
st=0; sim_run -o '|touch PWNED1;x.csv' --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ ! -e PWNED1 ] && both_ok '|touch PWNED1;x' && ok || bad "jp-sim -o '|...': $st $(cat "$tmp/err")"
st=0; sim_run -o '<touch PWNED2;x.csv' --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ ! -e PWNED2 ] && both_ok '<touch PWNED2;x' && ok || bad "jp-sim -o '<...': $st $(cat "$tmp/err")"
st=0; sim_run -o '~q`touch PWNED3`.csv' --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ ! -e PWNED3 ] && both_ok '~q`touch PWNED3`' && ok || bad "jp-sim -o '~...\`...\`': $st $(cat "$tmp/err")"
st=0; fit_run --plot '|touch PWNED4;f' > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ ! -e PWNED4 ] && both_ok '|touch PWNED4;f-trims' && ok || bad "jp-fit --plot '|...': $st $(cat "$tmp/err")"
st=0; fit_run --plot '<touch PWNED5;f' > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ ! -e PWNED5 ] && both_ok '<touch PWNED5;f-trims' && ok || bad "jp-fit --plot '<...': $st $(cat "$tmp/err")"
for d in '<touch PWNED6;d' '|touch PWNED7;d'; do
    p=$(printf '%s' "$d" | sed 's/.*\(PWNED.\).*/\1/')
    st=0; sweep_run -o "$d" --plot > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 0 ] && [ ! -e "$p" ] && both_ok "$d/trim-curves" && both_ok "$d/summary" && no_tmp "$d" \
        && ok || bad "jp-sweep -o '$d' --plot: $st $(cat "$tmp/err")"
    # again into the existing DIR: the plots replaced, each through a temporary
    st=0; sweep_run -o "$d" --plot > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 0 ] && [ ! -e "$p" ] && both_ok "$d/trim-curves" && no_tmp "$d" \
        && ok || bad "jp-sweep -o '$d' --plot into the existing DIR: $st $(cat "$tmp/err")"
done
for d in '<touch PWNED8;l' '|touch PWNED9;l'; do
    p=$(printf '%s' "$d" | sed 's/.*\(PWNED.\).*/\1/')
    st=0; lin_run -o "$d" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 0 ] && [ ! -e "$p" ] && both_ok "$d/V0_bode" && ok || bad "jp-lin --hq -o '$d': $st $(cat "$tmp/err")"
done
# the kept plots.gp passes DIR as safely when a user runs it
(cd "$w" && "$gp" './<touch PWNED6;d/plots.gp' 2> "$tmp/err") && [ ! -e PWNED6 ] && ok || bad "plots.gp run by hand: $(cat "$tmp/err")"
[ -z "$(ls | grep -x 'PWNED.')" ] && ok || bad "a name ran a command: $(ls | grep -x 'PWNED.')"

# 2. a line break in a name: that file plotted, never the one without
# it (ab.csv here: a header only, whose plot gnuplot would refuse)
echo 't_s,theta_deg' > ab.csv
st=0; sim_run -o "a${nl}b.csv" --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && both_ok "a${nl}b" && [ ! -e ab.png ] && [ "$(cat ab.csv)" = t_s,theta_deg ] \
    && ok || bad "jp-sim -o 'a\\nb.csv': $st $(cat "$tmp/err")"
echo 'pitch_down_deg' > ab-trims.csv
st=0; fit_run --plot "a${nl}b" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && both_ok "a${nl}b-trims" && [ ! -e ab-trims.png ] && ok || bad "jp-fit --plot 'a\\nb': $st $(cat "$tmp/err")"
st=0; sweep_run -o "s${nl}w" --plot > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && both_ok "s${nl}w/trim-curves" && both_ok "s${nl}w/summary" && ok || bad "jp-sweep -o 's\\nw' --plot: $st $(cat "$tmp/err")"
st=0; lin_run -o "l${nl}n" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && both_ok "l${nl}n/V0_bode" && ok || bad "jp-lin --hq -o 'l\\nn': $st $(cat "$tmp/err")"

# 3. a plot that cannot be written whole: a file size limit of 16 KB
# (sh's ulimit -f counts 512-byte blocks) that the history (6 KB) and
# jp-fit's data (8 KB) fit in and no image does.  With SIGXFSZ at its
# default gnuplot is killed; ignored, gnuplot goes on and leaves the
# image cut short (caught by its check).  Either way: status 2, the
# image and its temporary removed, each named "not written"
for xfsz in default ignored; do
    trapcmd=:; [ $xfsz = ignored ] && trapcmd="trap '' XFSZ"
    st=0; (eval "$trapcmd"; ulimit -f 32; exec "$sim" --duration 1 --output-step 0.1 -o lim.csv --plot theta_deg) \
        > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ -s lim.csv ] && [ ! -e lim.png ] && [ ! -e lim.svg ] && no_tmp . \
        && grep -q -- "--plot lim.png: not written (" "$tmp/err" && grep -q -- "--plot lim.svg: not written (" "$tmp/err" \
        && ok || bad "jp-sim --plot under ulimit -f, SIGXFSZ $xfsz: $st $(cat "$tmp/err")"
    st=0; (eval "$trapcmd"; ulimit -f 32; exec "$fit" --free duct.position.z --trim-data "$data" --plot lim) \
        > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ -s lim-trims.csv ] && [ ! -e lim-trims.png ] && [ ! -e lim-trims.svg ] && no_tmp . \
        && grep -q -- "--plot lim-trims.png: not written (" "$tmp/err" \
        && ok || bad "jp-fit --plot under ulimit -f, SIGXFSZ $xfsz: $st $(cat "$tmp/err")"
    # jp-sweep's and jp-lin's data are larger than their images: the limit
    # on gnuplot alone (a gnuplot on PATH that sets it)
    mkdir -p "$tmp/lim-bin"
    printf '#!/bin/sh\n%s\nulimit -f 32\nexec "%s" "$@"\n' "$trapcmd" "$gp" > "$tmp/lim-bin/gnuplot"
    chmod +x "$tmp/lim-bin/gnuplot"
    st=0; PATH="$tmp/lim-bin:$PATH" sweep_run -o swl --plot > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ ! -e swl ] && [ -z "$(ls | grep '^swl')" ] && grep -q -- "trim-curves.png: not written (" "$tmp/err" \
        && grep -q -- "-o swl: not written" "$tmp/err" \
        && ok || bad "jp-sweep -o DIR --plot, plots over the limit (SIGXFSZ $xfsz): DIR must not appear: $st $(cat "$tmp/err")"
    # into an existing DIR: its data replaced, its plots left as they were
    sweep_run -o swe --plot > /dev/null 2>&1
    cp swe/summary.png "$tmp/summary-before.png"
    st=0; PATH="$tmp/lim-bin:$PATH" sweep_run -o swe --plot > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && cmp -s swe/summary.png "$tmp/summary-before.png" && no_tmp swe \
        && grep -q -- "summary.png: not written (" "$tmp/err" \
        && ok || bad "jp-sweep -o existing DIR --plot over the limit (SIGXFSZ $xfsz): $st $(ls swe; cat "$tmp/err")"
    rm -rf swe
    st=0; PATH="$tmp/lim-bin:$PATH" lin_run -o lnl > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ ! -e lnl ] && [ -z "$(ls | grep '^lnl')" ] && grep -q -- "V0_bode.png: not written (" "$tmp/err" \
        && ok || bad "jp-lin --hq -o DIR, Bode plots over the limit (SIGXFSZ $xfsz): $st $(cat "$tmp/err")"
done

# 4. outputs gnuplot cannot read back, refused before the run: a FIFO
# (with a reader: the history would go to it and gnuplot wait on it for
# ever) and standard output (a '-.png' otherwise)
mkfifo fifo
cat fifo > /dev/null & reader=$!
st=0; timeout 20 "$sim" --duration 1 -o fifo --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
kill $reader 2> /dev/null; wait $reader 2> /dev/null
[ "$st" -eq 2 ] && grep -q -- "--plot: -o fifo is not a regular file" "$tmp/err" && [ ! -e fifo.png ] \
    && ok || bad "jp-sim -o FIFO --plot: $st $(cat "$tmp/err")"
st=0; timeout 20 "$sim" --duration 1 -o - --plot theta_deg > "$tmp/out" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "--plot draws from the file -o names: it cannot go with -o -" "$tmp/err" \
    && [ -z "$(ls | grep '^-')" ] && ok || bad "jp-sim -o - --plot: $st $(cat "$tmp/err")"

# and a history its own plot would replace (-o h.png: gnuplot would draw
# h.png over the history it reads)
st=0; sim_run -o own.png --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -e own.png ] && grep -q -- "--plot: -o own.png would be replaced by its own plot" "$tmp/err" \
    && ok || bad "jp-sim -o NAME.png --plot: $st $(cat "$tmp/err")"

# 5. jp-fit's PREFIX: one ending in / would name the files -trims.*; its
# files' errors name --plot, not -o
mkdir pd
st=0; fit_run --plot pd/ > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ -z "$(ls -A pd)" ] && grep -q -- "--plot pd/: PREFIX begins the files' names" "$tmp/err" \
    && ok || bad "jp-fit --plot DIR/: $st $(ls -A pd; cat "$tmp/err")"
st=0; fit_run --plot nodir/fit > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q -- "--plot nodir/fit-trims.csv: cannot create" "$tmp/err" && ! grep -q -- "-o nodir" "$tmp/err" \
    && ok || bad "jp-fit --plot into a missing directory: $st $(cat "$tmp/err")"

# 6. gnuplot missing (PATH without it): the figures asked for are not
# made, so status 2 and a message that says so; jp-lin's Bode plots (no
# option asks for them) are left out with a note, status 0
mkdir "$tmp/empty-bin"
st=0; PATH="$tmp/empty-bin" sim_run -o ng.csv --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ -s ng.csv ] && [ ! -e ng.png ] && no_tmp . && grep -q "gnuplot is not installed" "$tmp/err" \
    && grep -q -- "--plot ng.png: not written" "$tmp/err" && ok || bad "jp-sim, no gnuplot: $st $(cat "$tmp/err")"
st=0; PATH="$tmp/empty-bin" fit_run --plot ng > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ -s ng-trims.csv ] && [ ! -e ng-trims.png ] && grep -q "gnuplot is not installed" "$tmp/err" \
    && ok || bad "jp-fit, no gnuplot: $st $(cat "$tmp/err")"
st=0; PATH="$tmp/empty-bin" sweep_run -o ngs --plot > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ -z "$(ls | grep '^ngs')" ] && grep -q "gnuplot is not installed" "$tmp/err" \
    && ok || bad "jp-sweep, no gnuplot: $st $(cat "$tmp/err")"
st=0; PATH="$tmp/empty-bin" lin_run -o ngl > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ -s ngl/hq.csv ] && [ -s ngl/V0_bode.csv ] && [ ! -e ngl/V0_bode.png ] && no_tmp ngl \
    && grep -q "note: gnuplot is not installed (not found on PATH): the --hq plots are not drawn" "$tmp/err" \
    && ok || bad "jp-lin --hq, no gnuplot: $st $(ls ngl; cat "$tmp/err")"

# 7. a gnuplot that fails draws nothing: status 2, no image, no temporary
printf '#!/bin/sh\ncat > /dev/null\nexit 1\n' > "$tmp/lim-bin/gnuplot"
st=0; PATH="$tmp/lim-bin:$PATH" sim_run -o gf.csv --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -e gf.png ] && no_tmp . && grep -q -- "--plot gf.png: not written (gnuplot failed, exit status 1" "$tmp/err" \
    && ok || bad "jp-sim, gnuplot fails: $st $(cat "$tmp/err")"

# 8. stopped by SIGTERM while gnuplot draws (a gnuplot that waits): the
# plots' temporaries removed and named, gnuplot stopped, the run ended by
# the signal
printf '#!/bin/sh\necho $$ > "%s/gp.pid"\nexec sleep 60\n' "$tmp" > "$tmp/lim-bin/gnuplot"
PATH="$tmp/lim-bin:$PATH" "$sim" --duration 1 --output-step 0.1 -o sg.csv --plot theta_deg > /dev/null 2> "$tmp/err" & pid=$!
k=0; while [ ! -s "$tmp/gp.pid" ] && [ $k -lt 2000 ] && kill -0 $pid 2> /dev/null; do sleep 0.01; k=$((k + 1)); done
sleep 0.1
kill -TERM $pid 2> /dev/null; st=0; wait $pid || st=$?
gpid=$(cat "$tmp/gp.pid" 2> /dev/null)
[ "$st" -eq 143 ] && [ -n "$gpid" ] && ! kill -0 "$gpid" 2> /dev/null && [ ! -e sg.png ] && no_tmp . \
    && grep -q -- "--plot sg.png: not written (stopped by SIGTERM)" "$tmp/err" \
    && ok || bad "jp-sim --plot stopped by SIGTERM: $st $(cat "$tmp/err")"
[ -n "$gpid" ] && kill "$gpid" 2> /dev/null
# 9. the figures' styles (apps/plots/*.gp, loaded by the scripts after the
# variables the apps set): a restyled copy in a directory of
# $JETPACK_PLOT_PATH is the one drawn (a smaller PNG canvas), and
# jp-sweep's DIR/plots.gp carries that copy; a directory of that name or
# an empty entry is passed over (the build's style drawn)
png_width() { od -An -tu1 -j16 -N4 "$1" | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}'; }
mkdir "$tmp/style" "$tmp/style-dirs" "$tmp/style-dirs/sweep-maps.gp"
sed 's/pngcairo size 1300,560/pngcairo size 640,300/' "$src/apps/plots/sweep-maps.gp" > "$tmp/style/sweep-maps.gp"
sed 's/pngcairo size 1000,/pngcairo size 700,/' "$src/apps/plots/sim-history.gp" > "$tmp/style/sim-history.gp"
sed 's/pngcairo size 1000,700/pngcairo size 600,500/' "$src/apps/plots/lin-bode.gp" > "$tmp/style/lin-bode.gp"
st=0; JETPACK_PLOT_PATH="$tmp/style-dirs::$tmp/style" sweep_run -o rs --plot > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ "$(png_width rs/trim-curves.png)" = 640 ] && [ "$(png_width rs/summary.png)" = 640 ] \
    && grep -q "pngcairo size 640,300" rs/plots.gp && svg_ok rs/summary.svg \
    && ok || bad "jp-sweep --plot, a restyled sweep-maps.gp: $st $(png_width rs/summary.png) $(cat "$tmp/err")"
rm -rf rs/*.png && (cd rs/.. && "$gp" rs/plots.gp 2> "$tmp/err") && [ "$(png_width rs/summary.png)" = 640 ] \
    && ok || bad "jp-sweep's plots.gp does not redraw the restyled figures: $(cat "$tmp/err")"
st=0; JETPACK_PLOT_PATH="$tmp/style-dirs" sweep_run -o rd --plot > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ "$(png_width rd/summary.png)" = 1300 ] && ! grep -q "640,300" rd/plots.gp \
    && ok || bad "jp-sweep --plot, a directory named sweep-maps.gp: $st $(png_width rd/summary.png) $(cat "$tmp/err")"
st=0; JETPACK_PLOT_PATH="$tmp/style" sim_run -o rs.csv --plot theta_deg,q_radps > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ "$(png_width rs.png)" = 700 ] && svg_ok rs.svg \
    && ok || bad "jp-sim --plot, a restyled sim-history.gp: $st $(png_width rs.png) $(cat "$tmp/err")"
st=0; JETPACK_PLOT_PATH="$tmp/style" lin_run -o rl > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 0 ] && [ "$(png_width rl/V0_bode.png)" = 600 ] && svg_ok rl/V0_bode.svg \
    && ok || bad "jp-lin --hq, a restyled lin-bode.gp: $st $(png_width rl/V0_bode.png) $(cat "$tmp/err")"
# a style gnuplot stops at (a typing error in a user's copy): the plots
# not written, status 2, a new DIR not made, the message gnuplot's own
printf 'set terminal pngcairo\nplot nosuchfunction(x)\n' > "$tmp/style/sweep-maps.gp"
st=0; JETPACK_PLOT_PATH="$tmp/style" sweep_run -o rf --plot > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -e rf ] && [ -z "$(ls | grep '^rf')" ] && grep -q "nosuchfunction" "$tmp/err" \
    && grep -q -- "--plot .*trim-curves.png: not written (gnuplot failed" "$tmp/err" \
    && ok || bad "jp-sweep --plot, a broken style: $st $(cat "$tmp/err")"
# a style that plots nothing: the images empty, said so (not "it is not a
# PNG; is the disk full", which the old message said)
printf 'print "nothing drawn"\n' > "$tmp/style/sim-history.gp"
st=0; JETPACK_PLOT_PATH="$tmp/style" sim_run -o rn.csv --plot theta_deg > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -e rn.png ] && grep -q -- "--plot rn.png: not written (gnuplot left it empty: its style drew nothing" "$tmp/err" \
    && ! grep -q "not a PNG" "$tmp/err" \
    && ok || bad "jp-sim --plot, a style that plots nothing: $st $(cat "$tmp/err")"
cd / || exit 1
finish
