#!/bin/sh
# Output semantics of -o and of standard output, as a user (and CI, as
# root) meets them: new files get 0666 less the umask, a replaced file
# keeps its mode, a symbolic link stays a link and its target is written,
# a FIFO and a character device are written in place, a directory is an
# error, a write error on standard output is one line and status 2; a new
# DIR appears whole or not at all, also when a signal stops the run; a
# terminal's stderr shows progress.  Every link, FIFO and device is made
# here, in the test's own directory.
# Usage: io_app.sh JP_TRIM JP_LIN JP_SWEEP JP_SIM JP_EVAL JP_FIT
trim=$1
lin=$2
sweep=$3
simapp=$4
evalapp=$5
fitapp=$6
. "$(dirname "$0")/testlib.sh"

mode() { stat -c %a "$1"; }

# new files: 0666 less the umask
for um in 022 002 077; do
    rm -f "$tmp/new.csv"
    (umask $um && "$trim" --pitch 0 --format csv -o "$tmp/new.csv") && ok || bad "-o new file (umask $um)"
    want=$(printf '%o' $((0666 & ~0$um)))
    [ "$(mode "$tmp/new.csv")" = "$want" ] && ok || bad "umask $um: mode $(mode "$tmp/new.csv"), expected $want"
done
# a replaced file keeps its mode
echo old > "$tmp/kept.csv"
chmod 640 "$tmp/kept.csv"
"$trim" --pitch 0 --format csv -o "$tmp/kept.csv" && [ "$(mode "$tmp/kept.csv")" = 640 ] && grep -q '^pitch_down_deg' "$tmp/kept.csv" \
    && ok || bad "replaced file: mode $(mode "$tmp/kept.csv")"
# a symbolic link stays a link; the file it points to is written
echo old > "$tmp/target.csv"
ln -s target.csv "$tmp/link.csv"
"$trim" --pitch 0 --format csv -o "$tmp/link.csv" && [ -L "$tmp/link.csv" ] && grep -q '^pitch_down_deg' "$tmp/target.csv" \
    && ok || bad "symlink replaced or target not written"
# a dangling link: the file it names is created
ln -s made.csv "$tmp/dangling.csv"
"$trim" --pitch 0 --format csv -o "$tmp/dangling.csv" && [ -L "$tmp/dangling.csv" ] && [ -f "$tmp/made.csv" ] \
    && ok || bad "dangling symlink"
# a FIFO is written in place
mkfifo "$tmp/fifo"
cat "$tmp/fifo" > "$tmp/from-fifo" &
reader=$!
"$trim" --pitch 0 --format csv -o "$tmp/fifo"
st=$?
wait $reader
[ "$st" -eq 0 ] && [ -p "$tmp/fifo" ] && grep -q '^pitch_down_deg' "$tmp/from-fifo" && ok || bad "FIFO: status $st"
# character devices, made here: a null device stays one, a full one fails
if mknod "$tmp/null" c 1 3 2>/dev/null && mknod "$tmp/full" c 1 7 2>/dev/null; then
    "$trim" --pitch 0 --format csv -o "$tmp/null" && [ -c "$tmp/null" ] && ok || bad "-o a character device"
    st=0; "$trim" --pitch 0 --format csv -o "$tmp/full" 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && [ -c "$tmp/full" ] && grep -q "No space left on device" "$tmp/err" && ok || bad "-o full device: $st $(cat "$tmp/err")"
    # standard output that cannot be written: one line, status 2, for every app
    for app in "$trim --pitch 0" "$lin --speed 0" "$sweep --param vane.pitch.area=0.06 --pitch 0" \
               "$simapp --duration 1" "$evalapp --hover" "$trim --help"; do
        st=0; $app > "$tmp/full" 2> "$tmp/err" || st=$?
        [ "$st" -eq 2 ] && grep -q "write error on standard output: No space left on device" "$tmp/err" \
            && ok || bad "$app > full: status $st, $(cat "$tmp/err")"
    done
    # the write's own error for every -o, never an errno that came after
    # it: jp-sim's history is written by a writer thread, whose errno the
    # main thread's close never saw, and stdio drops the block that failed
    # (it said "Inappropriate ioctl for device", the isatty of its
    # progress line); jp-lin's and jp-sweep's files through links to the
    # device in a DIR that is there
    # (where the run stops after the error depends on the two threads:
    # the old build said ENOTTY in about 1 of 4 runs of 30 s, so 40 runs)
    for app in "$simapp --duration 1 --format json -o $tmp/full" "$evalapp --hover -o $tmp/full" \
               "$trim --pitch 0:30:1 -o $tmp/full"; do
        st=0; $app > /dev/null 2> "$tmp/err" || st=$?
        [ "$st" -eq 2 ] && grep -q -- "-o $tmp/full: write error: No space left on device" "$tmp/err" \
            && ok || bad "$app: status $st, $(cat "$tmp/err")"
    done
    nbad=0; nbado=0
    for k in $(seq 40); do
        st=0; "$simapp" --duration 30 -o "$tmp/full" > /dev/null 2> "$tmp/err" || st=$?
        [ "$st" -eq 2 ] && grep -qx "jp-sim: -o $tmp/full: write error: No space left on device" "$tmp/err" \
            || { nbad=$((nbad + 1)); cp "$tmp/err" "$tmp/err-sim"; }
        st=0; "$simapp" --duration 30 -o - > "$tmp/full" 2> "$tmp/err" || st=$?
        [ "$st" -eq 2 ] && grep -qx "jp-sim: write error on standard output: No space left on device" "$tmp/err" \
            || { nbado=$((nbado + 1)); cp "$tmp/err" "$tmp/err-simo"; }
    done
    [ "$nbad" -eq 0 ] && ok || bad "jp-sim -o full: $nbad of 40 runs another message: $(cat "$tmp/err-sim")"
    [ "$nbado" -eq 0 ] && ok || bad "jp-sim -o - > full: $nbado of 40 runs another message: $(cat "$tmp/err-simo")"
    rm -rf "$tmp/fulldir" && mkdir "$tmp/fulldir" && ln -s ../full "$tmp/fulldir/V10.json"
    st=0; "$lin" --speed 10 -o "$tmp/fulldir" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -q -- "-o $tmp/fulldir/V10.json: write error: No space left on device" "$tmp/err" \
        && ok || bad "jp-lin -o DIR with a full file: status $st, $(cat "$tmp/err")"
    rm -rf "$tmp/fulldir" && mkdir "$tmp/fulldir" && ln -s ../full "$tmp/fulldir/trims.csv"
    st=0; "$sweep" --param vane.pitch.area=0.06 --pitch 0:30:10 -o "$tmp/fulldir" > /dev/null 2> "$tmp/err" || st=$?
    [ "$st" -eq 2 ] && grep -q -- "-o $tmp/fulldir/trims.csv: write error: No space left on device" "$tmp/err" \
        && ok || bad "jp-sweep -o DIR with a full file: status $st, $(cat "$tmp/err")"
else
    echo "io_app: not root: mknod unavailable, device checks not run" >&2
    bad "cannot create character devices (the suite runs as root in CI)"
fi
# a directory is no file
mkdir "$tmp/adir"
st=0; "$trim" --pitch 0 -o "$tmp/adir" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "is a directory" "$tmp/err" && ok || bad "-o a directory: $st $(cat "$tmp/err")"
# directory outputs: DIR is made, not a chain of missing parents
st=0; "$lin" --speed 0 -o "$tmp/no/such/dir" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && [ ! -e "$tmp/no" ] && grep -q "cannot create the directory" "$tmp/err" && ok || bad "-o missing parents: $st $(cat "$tmp/err")"
"$lin" --speed 0 -o "$tmp/lindir" > /dev/null 2>&1 && [ -d "$tmp/lindir" ] && [ -s "$tmp/lindir/modes.csv" ] && ok || bad "-o new DIR"
# a DIR the run creates is written in a staging directory beside it and
# put in place at the end (cli_stage_dir), each file under its own name
# (out_open_staged): the same files and modes as in a DIR that was
# there, no temporary file left and no staging directory
for um in 022 077; do
    rm -rf "$tmp/fresh" "$tmp/there"
    mkdir "$tmp/there"
    (umask $um && "$lin" --speed 0:2:2 -o "$tmp/fresh" > /dev/null 2>&1 \
        && "$lin" --speed 0:2:2 -o "$tmp/there" > /dev/null 2>&1) || bad "jp-lin -o (umask $um)"
    diff -r "$tmp/fresh" "$tmp/there" > /dev/null && ok || bad "fresh DIR and existing DIR differ (umask $um)"
    want=$(printf '%o' $((0666 & ~0$um)))
    modes=$(cd "$tmp/fresh" && for f in *; do mode "$f"; done | sort -u)
    [ "$modes" = "$want" ] && [ -z "$(ls -A "$tmp/fresh" | grep '\.tmp\.')" ] && [ -s "$tmp/fresh/V2_A.csv" ] \
        && ok || bad "fresh DIR (umask $um): modes $modes, expected $want; $(ls -A "$tmp/fresh" | head -5)"
    dmode=$(printf '%o' $((0777 & ~0$um)))
    [ "$(mode "$tmp/fresh")" = "$dmode" ] && [ -z "$(ls -A "$tmp" | grep '^fresh\.tmp\.')" ] \
        && ok || bad "fresh DIR (umask $um): mode $(mode "$tmp/fresh"), expected $dmode; left: $(ls -A "$tmp" | grep '\.tmp\.')"
done
# ... an empty name is no directory
labs=$(cd "$(dirname "$lin")" && pwd)/$(basename "$lin") # run in $tmp: a wrong DIR lands there
st=0; (cd "$tmp" && "$labs" --speed 0 -o "" > /dev/null 2> "$tmp/err") || st=$?
[ "$st" -eq 2 ] && grep -q "cannot create the directory" "$tmp/err" && [ -z "$(ls -A "$tmp" | grep '^\.tmp\.')" ] \
    && ok || bad "-o '': status $st, $(cat "$tmp/err")"
# ... named with a trailing slash, as mkdir takes it
rm -rf "$tmp/slash"
"$lin" --speed 0 -o "$tmp/slash//" > /dev/null 2> "$tmp/err" && [ -s "$tmp/slash/modes.csv" ] \
    && [ -z "$(ls -A "$tmp" | grep '^slash\.tmp\.')" ] && ok || bad "-o DIR//: $(cat "$tmp/err"); $(ls -A "$tmp" | grep slash)"
# ... whole or not at all: a file that cannot be written (a file size
# limit, its signal ignored: EFBIG) fails the run with the file named,
# and leaves neither DIR nor its staging directory
rm -rf "$tmp/whole"
st=0; (trap '' XFSZ; ulimit -f 8; "$lin" --speed 0:2:2 -o "$tmp/whole" > /dev/null 2> "$tmp/err") || st=$?
[ "$st" -eq 2 ] && [ ! -e "$tmp/whole" ] && [ -z "$(ls -A "$tmp" | grep '^whole\.tmp\.')" ] \
    && grep -q "whole\.tmp\.[A-Za-z0-9]*/.*: write error: File too large" "$tmp/err" \
    && grep -q -- "-o $tmp/whole: not written" "$tmp/err" \
    && ok || bad "-o DIR with a file that fails: status $st, $(cat "$tmp/err"); left: $(ls -A "$tmp" | grep whole)"
# appeared PID NAME [N]: waits while process PID runs until $tmp holds
# an entry whose name starts with NAME (with at least N entries in it,
# if N is given); sets found to how many it holds (1 without N), 0 if
# the run ended first.  (In this shell, not a $(...): only the run's
# parent reaps it, and kill -0 finds a run that ended but is not reaped.)
appeared() {
    found=0
    while kill -0 "$1" 2> /dev/null; do
        for e in $(ls -A "$tmp"); do
            case $e in
            "$2"*)
                [ -z "${3:-}" ] && { found=1; return; }
                k=$(ls -A "$tmp/$e" | wc -l)
                [ "$k" -ge "$3" ] && { found=$k; return; } ;;
            esac
        done
        sleep 0.01
    done
}
# ... stopped by a signal while it writes (SIGINT, Ctrl-C's; a shell's
# background job starts with SIGINT ignored, which env sets back to its
# default): the staging directory and the files written so far removed,
# the target named, and the run ended by the signal (status 128 + 2);
# without the removal the staging directory stays
rm -rf "$tmp/stopped"
env --default-signal=INT "$lin" --speed 0:28:0.005 -o "$tmp/stopped" > /dev/null 2> "$tmp/err" & pid=$!
appeared $pid stopped.tmp. 20; n=$found
kill -INT $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$n" -ge 20 ] && [ "$st" -eq 130 ] && [ ! -e "$tmp/stopped" ] \
    && [ -z "$(ls -A "$tmp" | grep '^stopped\.tmp\.')" ] \
    && grep -q -- "-o $tmp/stopped: not written (stopped by SIGINT; the files written so far are removed" "$tmp/err" \
    && ok || bad "-o DIR stopped by SIGINT after $n files: status $st, $(cat "$tmp/err"); left: $(ls -A "$tmp" | grep stopped)"
# ... a DIR that another makes while the run writes (not empty): the
# written directory cannot be put in place; the run says so, removes its
# staging directory and exits 2, and the other's DIR is left as it is
rm -rf "$tmp/raced"
"$lin" --speed 0:28:0.005 -o "$tmp/raced" > /dev/null 2> "$tmp/err" & pid=$!
appeared $pid raced.tmp. 20; n=$found
mkdir "$tmp/raced" && printf 'theirs\n' > "$tmp/raced/theirs.txt"
st=0; wait $pid || st=$?
[ "$n" -ge 20 ] && [ "$st" -eq 2 ] && [ "$(ls -A "$tmp/raced")" = theirs.txt ] \
    && [ -z "$(ls -A "$tmp" | grep '^raced\.tmp\.')" ] \
    && grep -q -- "-o $tmp/raced: cannot put the written directory in place: Directory not empty (it was made by another while this run wrote it)" "$tmp/err" \
    && grep -q -- "-o $tmp/raced: not written (it could not be put in place; the files written so far are removed" "$tmp/err" \
    && ok || bad "-o DIR made by another meanwhile ($n files): status $st, $(cat "$tmp/err"); in it: $(ls -A "$tmp/raced" | head -3); left: $(ls -A "$tmp" | grep raced)"
# ... jp-sweep's new DIR the same, stopped by SIGTERM while it sweeps:
# neither DIR (an empty one was left before) nor its staging directory
rm -rf "$tmp/swept"
"$sweep" --param duct.position.z=-0.4:0.4:0.0005 -o "$tmp/swept" > /dev/null 2> "$tmp/err" & pid=$!
appeared $pid swept.tmp.; seen=$found
kill -TERM $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$seen" = 1 ] && [ "$st" -eq 143 ] && [ -z "$(ls -A "$tmp" | grep '^swept')" ] \
    && grep -q -- "-o $tmp/swept: not written (stopped by SIGTERM" "$tmp/err" \
    && ok || bad "jp-sweep -o DIR stopped by SIGTERM (seen $seen): status $st, $(cat "$tmp/err"); left: $(ls -A "$tmp" | grep swept)"
# ... and a file replaced by a run that is stopped: the file as it was,
# no temporary left (jp-sim's history, written as the flight goes;
# SIGTERM, as kill, timeout and schedulers send it); under nohup, SIGHUP
# stays ignored and the run goes on
printf 'old\n' > "$tmp/hist.csv"
nohup "$simapp" --duration 1000000 --output-step 100 -o "$tmp/hist.csv" > /dev/null 2> "$tmp/err" & pid=$!
appeared $pid hist.csv.tmp.; seen=$found
kill -HUP $pid 2> /dev/null; sleep 0.3
hup=0; kill -0 $pid 2> /dev/null && hup=1
kill -TERM $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$seen" = 1 ] && [ "$hup" = 1 ] && [ "$st" -eq 143 ] && [ "$(cat "$tmp/hist.csv")" = old ] \
    && [ -z "$(ls -A "$tmp" | grep '^hist\.csv\.')" ] \
    && grep -q -- "-o $tmp/hist.csv: not written (stopped by SIGTERM)" "$tmp/err" \
    && ok || bad "jp-sim -o FILE stopped by SIGTERM (seen $seen, alive after SIGHUP under nohup $hup): status $st, $(cat "$tmp/err"); left: $(ls -A "$tmp" | grep hist)"
# ... a new file, its run stopped by SIGHUP (a closed terminal): no file
rm -f "$tmp/new-hist.csv"
"$simapp" --duration 1000000 --output-step 100 -o "$tmp/new-hist.csv" > /dev/null 2> "$tmp/err" & pid=$!
appeared $pid new-hist.csv.tmp.; seen=$found
kill -HUP $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$seen" = 1 ] && [ "$st" -eq 129 ] && [ -z "$(ls -A "$tmp" | grep '^new-hist')" ] \
    && grep -q -- "-o $tmp/new-hist.csv: not written (stopped by SIGHUP)" "$tmp/err" \
    && ok || bad "jp-sim -o NEW stopped by SIGHUP (seen $seen): status $st, $(cat "$tmp/err"); left: $(ls -A "$tmp" | grep new-hist)"
# caught PID SIG: waits while process PID runs until it catches signal
# number SIG (its handler installed: /proc's SigCgt mask); found 1, or 0
# if the run ended first.  Only once PID is the app (its name jp-...):
# before its exec, PID is this shell's forked copy, which catches SIGINT
# too (dash does), and a SIGINT sent then ended that copy with status 130
# before the app ran (the one flaky check of earlier stops, about 1 in 20
# under load: "jp-fit -o FILE stopped by SIGINT: status 130", no message)
caught() {
    found=0
    while kill -0 "$1" 2> /dev/null; do
        case $(cat "/proc/$1/comm" 2> /dev/null) in
        jp-*) ;;
        *) sleep 0.01; continue ;;
        esac
        mask=$(awk '$1 == "SigCgt:" { print $2 }' "/proc/$1/status" 2> /dev/null)
        [ -n "$mask" ] && [ $(( (0x$mask >> ($2 - 1)) & 1 )) -eq 1 ] && { found=1; return; }
        sleep 0.01
    done
}
# ... every app names each output a stop leaves unwritten, also before any
# of it is begun (the points still computed: no temporary yet), and a DIR
# that was there, whose files are replaced one by one (the old build said
# nothing for these): jp-trim -o NEW and -o FILE (kept as it was), jp-lin
# -o DIR that is there (its files so far in it), jp-sweep the same, jp-eval
# and jp-fit -o FILE
for what in new old; do
    rm -f "$tmp/stop.csv"; [ $what = old ] && printf 'old\n' > "$tmp/stop.csv"
    env --default-signal=INT "$trim" --pitch 0:80:0.0005 -o "$tmp/stop.csv" 2> "$tmp/err" & pid=$!
    caught $pid 2; c=$found
    # (stopped while it computes: no temporary yet, which the old build's
    # handler waited for)
    [ -z "$(ls -A "$tmp" | grep '^stop\.csv\.')" ] || c="$c, with a temporary"
    kill -INT $pid 2> /dev/null; st=0; wait $pid || st=$?
    { [ $what = new ] && [ ! -e "$tmp/stop.csv" ] || [ "$(cat "$tmp/stop.csv" 2> /dev/null)" = old ]; } \
        && [ "$c" = 1 ] && [ "$st" -eq 130 ] && [ -z "$(ls -A "$tmp" | grep '^stop\.csv\.')" ] \
        && grep -qx "jp-trim: -o $tmp/stop.csv: not written (stopped by SIGINT)" "$tmp/err" \
        && ok || bad "jp-trim -o $what FILE stopped by SIGINT (caught $c): status $st, $(cat "$tmp/err")"
done
rm -rf "$tmp/thered" && mkdir "$tmp/thered"
env --default-signal=INT "$lin" --speed 0:28:0.005 -o "$tmp/thered" > /dev/null 2> "$tmp/err" & pid=$!
appeared $pid thered 20; n=$found
kill -INT $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$n" -ge 20 ] && [ "$st" -eq 130 ] && [ -z "$(ls -A "$tmp/thered" | grep '\.tmp\.')" ] \
    && grep -q -- "^jp-lin: -o $tmp/thered: not written (stopped by SIGINT; the files written so far are in it, the others as they were)$" "$tmp/err" \
    && ok || bad "jp-lin -o DIR that is there stopped by SIGINT ($n files): status $st, $(cat "$tmp/err")"
rm -rf "$tmp/theres" && mkdir "$tmp/theres"
"$sweep" --param duct.position.z=-0.4:0.4:0.0005 -o "$tmp/theres" > /dev/null 2> "$tmp/err" & pid=$!
caught $pid 15; c=$found
# (its files are streamed: their temporaries are there while it computes,
# and gone after the stop)
kill -TERM $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$c" = 1 ] && [ "$st" -eq 143 ] && [ -z "$(ls -A "$tmp/theres")" ] \
    && grep -q -- "^jp-sweep: -o $tmp/theres: not written (stopped by SIGTERM; the files written so far are in it" "$tmp/err" \
    && ok || bad "jp-sweep -o DIR that is there stopped by SIGTERM (caught $c): status $st, $(cat "$tmp/err")"
yes 0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0 | head -n 1000000 > "$tmp/pts.csv"
rm -f "$tmp/ev.csv"
env --default-signal=INT "$evalapp" -o "$tmp/ev.csv" < "$tmp/pts.csv" 2> "$tmp/err" & pid=$!
caught $pid 2; c=$found
[ -z "$(ls -A "$tmp" | grep '^ev\.csv')" ] || c="$c, with a temporary"
kill -INT $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$c" = 1 ] && [ "$st" -eq 130 ] && [ -z "$(ls -A "$tmp" | grep '^ev\.csv')" ] \
    && grep -qx "jp-eval: -o $tmp/ev.csv: not written (stopped by SIGINT)" "$tmp/err" \
    && ok || bad "jp-eval -o FILE stopped by SIGINT (caught $c): status $st, $(cat "$tmp/err")"
"$simapp" --step pitch:-10:1 --duration 20 --output-step 0.01 -o "$tmp/fl.csv" > /dev/null 2>&1
rm -f "$tmp/fitted.ini"
env --default-signal=INT "$fitapp" --free duct.position.z --free vane.pitch.area --free duct.cp_height_max \
    --controller attitude --flight-data "$tmp/fl.csv" -o "$tmp/fitted.ini" > /dev/null 2> "$tmp/err" & pid=$!
caught $pid 2; c=$found
kill -INT $pid 2> /dev/null; st=0; wait $pid || st=$?
[ "$c" = 1 ] && [ "$st" -eq 130 ] && [ -z "$(ls -A "$tmp" | grep '^fitted')" ] \
    && grep -qx "jp-fit: -o $tmp/fitted.ini: not written (stopped by SIGINT)" "$tmp/err" \
    && ok || bad "jp-fit -o FILE stopped by SIGINT (caught $c): status $st, $(cat "$tmp/err")"
# progress on a terminal's stderr (script gives the run one): jp-lin's
# points done and failed, every 16 and the last, its count of failed
# points the same as the points it then reports; jp-sim's simulated time
# at each whole per cent, and its wall time says it includes the line.
# Without a terminal no progress text.
if command -v script > /dev/null; then
    script -qec "$lin --speed 30:50:0.1 > /dev/null" /dev/null | tr '\r' '\n' > "$tmp/pty" || true
    nfail=$(grep -c "no linearisation" "$tmp/pty")
    grep -qx "jp-lin: 16/201 points, 0 failed" "$tmp/pty" && [ "$nfail" -gt 0 ] \
        && grep -qx "jp-lin: 201/201 points, $nfail failed" "$tmp/pty" \
        && ok || bad "jp-lin progress on a terminal ($nfail failed): $(grep 'points,' "$tmp/pty" | tail -n 2)"
    "$lin" --speed 30:50:0.1 > /dev/null 2> "$tmp/err" || true
    ! grep -q "points," "$tmp/err" && ok || bad "jp-lin progress without a terminal"
    script -qec "$simapp --duration 5" /dev/null | tr '\r' '\n' > "$tmp/pty" || true
    grep -qx "jp-sim: t = 0.00 of 5 s (0%)" "$tmp/pty" && grep -qx "jp-sim: t = 2.50 of 5 s (50%)" "$tmp/pty" \
        && grep -qx "jp-sim: t = 5.00 of 5 s (100%)" "$tmp/pty" \
        && grep -q "ms wall (the run, with its progress line; " "$tmp/pty" \
        && ok || bad "jp-sim progress on a terminal: $(tail -n 3 "$tmp/pty")"
    "$simapp" --duration 5 > "$tmp/out" 2> "$tmp/err"
    [ ! -s "$tmp/err" ] && grep -q "ms wall (the run; " "$tmp/out" && ok || bad "jp-sim progress without a terminal: $(cat "$tmp/err")"
    # a DIR that cannot be made fails before the points are computed (no
    # progress shown first; it failed after them before)
    script -qec "$lin --speed 0:28:0.01 -o $tmp/missing/dir > /dev/null" /dev/null | tr '\r' '\n' > "$tmp/pty" || true
    grep -q "^jp-lin: -o $tmp/missing/dir: cannot create the directory: No such file or directory" "$tmp/pty" \
        && ! grep -q "points," "$tmp/pty" && ok || bad "jp-lin -o a DIR that cannot be made: $(head -c 300 "$tmp/pty")"
    # jp-trim (over 100 points) and jp-sweep, the same way (one thread: with
    # more, a count a later one overtook is not printed)
    script -qec "$trim --pitch 0:30:0.1 > /dev/null" /dev/null | tr '\r' '\n' > "$tmp/pty" || true
    grep -qx "jp-trim: 51/301 points, 0 failed" "$tmp/pty" && grep -qx "jp-trim: 301/301 points, 0 failed" "$tmp/pty" \
        && ok || bad "jp-trim progress on a terminal: $(tail -n 2 "$tmp/pty")"
    script -qec "$sweep --threads 1 --param duct.position.z=-0.4:0.4:0.01 > /dev/null" /dev/null | tr '\r' '\n' > "$tmp/pty" || true
    grep -qx "jp-sweep: 16/81 design points" "$tmp/pty" && grep -qx "jp-sweep: 81/81 design points" "$tmp/pty" \
        && ok || bad "jp-sweep progress on a terminal: $(tail -n 2 "$tmp/pty")"
    # with two threads a count can be overtaken: still one line for each
    # multiple of 16 passed (16 ... 80) and the last
    script -qec "$sweep --threads 2 --param duct.position.z=-0.4:0.4:0.01 > /dev/null" /dev/null | tr '\r' '\n' > "$tmp/pty" || true
    [ "$(grep -c "design points" "$tmp/pty")" -eq 6 ] && grep -qx "jp-sweep: 81/81 design points" "$tmp/pty" \
        && ok || bad "jp-sweep progress with two threads: $(grep "design points" "$tmp/pty" | tr '\n' ' ')"
else
    bad "script (util-linux's, Debian's bsdutils) is missing: no terminal to test progress on"
fi
# a file of the directory that cannot be written: named, nothing half-written left
rm -rf "$tmp/lindir2"
mkdir -p "$tmp/lindir2/modes.csv"
st=0; "$lin" --speed 0 -o "$tmp/lindir2" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "modes.csv" "$tmp/err" && [ -z "$(ls "$tmp/lindir2" | grep '\.tmp\.')" ] \
    && ok || bad "unwritable file in DIR: $st $(cat "$tmp/err") $(ls "$tmp/lindir2")"
# a path longer than the system takes (4096 bytes): an error that says
# so, no file written (it was cut to 4095 bytes, and the error was about
# the temporary file); and a sweep's DIR whose files' paths would not fit
# in its buffer: an error naming the file (where summary.csv and the rest
# were written under a cut name before), and no DIR left (a new DIR is
# written whole; an empty one was left before)
long="$tmp/$(printf '%04200d' 0)"
st=0; "$trim" --pitch 0 -o "$long" 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "cannot resolve the path" "$tmp/err" && [ -z "$(ls "$tmp" | grep '^0000')" ] \
    && ok || bad "-o longer than PATH_MAX: $st $(cut -c1-80 "$tmp/err")"
deep="$tmp"
for k in 1 2 3 4 5 6; do deep="$deep/$(printf '%0230d' 0)"; done
mkdir -p "$deep"
st=0; "$sweep" --param duct.position.z=0,0.1 -o "$deep/out" > /dev/null 2> "$tmp/err" || st=$?
[ "$st" -eq 2 ] && grep -q "summary.csv: the path is too long" "$tmp/err" \
    && grep -q -- "-o $deep/out: not written" "$tmp/err" \
    && [ -z "$(ls -A "$deep")" ] && ok || bad "sweep -o DIR too long: $st $(tail -c 100 "$tmp/err") $(ls -A "$deep")"
# a file size limit (ulimit -f): the write fails and is reported, status
# 2, no temporary left (SIGXFSZ killed the app with status 153 and left it)
for app in trim sim; do
    rm -f "$tmp"/xfsz.csv*
    st=0
    if [ $app = trim ]; then
        (ulimit -f 1; "$trim" --pitch 0:30:0.1 --format csv -o "$tmp/xfsz.csv") 2> "$tmp/err" || st=$?
    else
        (ulimit -f 1; "$simapp" --duration 2 -o "$tmp/xfsz.csv") > /dev/null 2> "$tmp/err" || st=$?
    fi
    [ "$st" -eq 2 ] && grep -q "xfsz.csv: cannot write: File too large" "$tmp/err" && [ -z "$(ls "$tmp" | grep xfsz)" ] \
        && ok || bad "jp-$app under ulimit -f 1: status $st, $(cat "$tmp/err"; ls "$tmp" | grep xfsz)"
done
finish
