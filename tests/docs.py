"""The docs are kept true: every option an app accepts is in its --help and
its man page, and every option --help names is accepted; every --option
the README and doc pages mention exists; the keys of doc/aircraft-files.md
are the loader's (those of p11.ini, which must give every key); every
output table of doc/outputs.md is what its command writes, column for
column; every link of the README and the doc pages resolves.
Usage: python3 docs.py BUILD_DIR SOURCE_DIR; prints 'N passed, M failed'."""
import atexit, json, os, re, shutil, subprocess, sys, tempfile

build, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
tmp = tempfile.mkdtemp()
atexit.register(shutil.rmtree, tmp, True)
npass = nfail = 0

def check(cond, what):
    global npass, nfail
    if cond:
        npass += 1
    else:
        nfail += 1
        print("FAIL:", what, file=sys.stderr)

apps = ["jp-eval", "jp-trim", "jp-lin", "jp-sweep", "jp-sim", "jp-fit", "jp-design"]
trim_apps = {"jp-trim", "jp-lin", "jp-sweep", "jp-sim", "jp-design"}
hq_apps = {"jp-lin", "jp-sweep"}  # apps/common/hqcli.c's --hq-criteria
opt_re = re.compile(r'strcmp\((?:a|s), "(--?[a-z][a-z-]*)"\)')

def accepted(app):
    files = ["apps/%s.c" % app, "apps/common/cli.c"] + (["apps/common/trimcli.c"] if app in trim_apps else []) \
        + (["apps/common/hqcli.c"] if app in hq_apps else [])
    opts = set()
    for f in files:
        opts |= set(opt_re.findall(open(os.path.join(src, f)).read()))
    return opts - refused.get(app, set())

# the shared options an app refuses with its own message (jp-design
# schedules on airspeed: its help leaves --pitch out, and it says so)
refused = {"jp-design": {"--pitch"}}

every = set()
for app in apps:
    exe = os.path.join(build, "apps", app)
    acc = accepted(app)
    every |= acc
    helptext = subprocess.run([exe, "--help"], capture_output=True, text=True).stdout
    man = os.path.join(build, "doc", app + ".1")
    check(os.path.exists(man), "%s: no man page %s" % (app, man))
    mantext = ""
    if os.path.exists(man):
        r = subprocess.run(["man", "-l", man], capture_output=True, text=True,
                           env=dict(os.environ, MANWIDTH="100", MAN_KEEP_FORMATTING="0"))
        check(r.returncode == 0, "%s: man -l fails: %s" % (app, r.stderr))
        mantext = re.sub(r".\x08", "", r.stdout).replace("\u2010", "-").replace("\u2212", "-")
    for o in sorted(acc):
        check(re.search(r"(^|[\s,(\[])%s\b" % re.escape(o), helptext, re.M) is not None,
              "%s accepts %s but its --help does not name it" % (app, o))
        check(re.search(r"(^|[\s,(\[])%s\b" % re.escape(o), mantext, re.M) is not None,
              "%s accepts %s but its man page does not name it" % (app, o))
    for o in set(re.findall(r"(?:^|\s)(--[a-z][a-z-]*)", helptext)):
        check(o in acc, "%s --help names %s, which it does not accept" % (app, o))
    # the man page's EXAMPLES are --help's, each one unbroken line with ASCII
    # minus signs (copyable: no hyphen, no filled paragraph), and SEE ALSO
    # names the other apps
    hm = re.search(r"^Examples?:\n((?:  .*\n?)+)", helptext, re.M)
    check(hm is not None, "%s --help has no Examples section" % app)
    if hm and os.path.exists(man):
        r = subprocess.run(["man", "-l", man], capture_output=True, text=True,
                           env=dict(os.environ, MANWIDTH="80", MAN_KEEP_FORMATTING="0", LC_ALL="C.UTF-8"))
        raw = re.sub(r".\x08", "", r.stdout)
        sect = re.search(r"^EXAMPLES\n(.*?)^SEE ALSO\n(.*?)(?=^\S)", raw, re.M | re.S)
        check(sect is not None, "%s: the man page has no EXAMPLES followed by SEE ALSO" % app)
        if sect:
            want = [l[2:].rstrip() for l in hm.group(1).rstrip("\n").split("\n")]
            got = [l.strip() for l in sect.group(1).strip("\n").split("\n")]
            check([w.strip() for w in want] == got,
                  "%s: the man page's EXAMPLES %s differ from --help's %s" % (app, got, want))
            for a in apps:
                check(a == app or a + "(1)" in sect.group(2), "%s: the man page's SEE ALSO lacks %s(1)" % (app, a))
    # what -o is, in the app's own words
    o_is = {"jp-lin": r"-o, --output DIR +the directory of per-point files",
            "jp-sweep": r"-o, --output DIR +the directory of summary and trim files",
            "jp-sim": r"-o, --output FILE +the time history",
            "jp-fit": r"-o, --output FILE +the fitted aircraft file",
            "jp-design": r"-o, --output FILE +the controller file"}.get(app, r"-o, --output FILE +write the output to FILE instead of stdout")
    check(re.search(o_is, helptext) is not None and len(re.findall(r"^  -o, --output", helptext, re.M)) == 1,
          "%s --help does not say what its -o is (%s)" % (app, o_is))

# options mentioned in the README and the doc pages exist (or belong to a tool)
tools = {"--benchmark", "--print-errorlogs", "--reconfigure", "--buildtype", "--prefix",
         "--no-rebuild", "--quiet", "--timeout-multiplier", "--destdir", "--help", "--tool",
         "--sshlogin", "--toggle-collect", "--dump-instr", "--wipe"}  # meson, valgrind and GNU parallel options
docs = [os.path.join(src, "README.md")] + [os.path.join(src, "doc", f) for f in sorted(os.listdir(os.path.join(src, "doc"))) if f.endswith(".md")] + [os.path.join(src, "studies", "README.md")]
for d in docs:
    text = open(d).read()
    for o in set(re.findall(r"(?<![\w-])(--[a-z][a-z-]+)", text)):
        check(o in every or o in tools, "%s mentions %s, which no app accepts" % (os.path.relpath(d, src), o))
    # links resolve
    for link in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text):
        if re.match(r"[a-z]+:", link):
            continue
        check(os.path.exists(os.path.join(os.path.dirname(d), link)), "%s links to %s, which is missing" % (os.path.relpath(d, src), link))

# every file the pages name in backticks (`tests/docs.py`, `studies/fig13/`)
# is in the tree (doc/outputs.md named tests/docs.sh, which is docs.py)
for d in docs + [os.path.join(src, p) for p in ("studies/cluster/README.md", "studies/layouts/README.md",
                 "studies/identification/README.md", "studies/duct-height/README.md",
                 "studies/vane-area/README.md", "studies/duct-height-vane-area/README.md",
                 "studies/hq/README.md")]:
    for f in set(re.findall(r"`((?:apps|bench|doc|include|lib|studies|tests)/[\w./+-]*[\w/])`", open(d).read())):
        if "NAME" in f:
            continue  # a pattern (apps/jp-NAME.c)
        check(os.path.exists(os.path.join(src, f)), "%s names %s, which is not in the tree" % (os.path.relpath(d, src), f))

# doc/architecture.md's tests by suite are tests/meson.build's: each test's
# file under its suite's item, and every test file of the suite there
mb = open(os.path.join(src, "tests", "meson.build")).read()
suites = {}
for name, suite in re.findall(r"\['(\w+)', '(\w+)'\]", mb):
    suites.setdefault(suite, set()).add("test_%s.c" % name)
for stmt in re.split(r"\n(?=test\()", mb)[1:]:
    stmt = stmt.split("\n\n")[0]
    f = re.search(r"(?:files\('|'test_\w+', ')([\w.]+\.(?:sh|py|c))'", stmt) or re.search(r"'(test_\w+\.c)'", stmt)
    su = re.search(r"suite: '(\w+)'", stmt)
    if f and su:
        suites.setdefault(su.group(1), set()).add(f.group(1))
arch = open(os.path.join(src, "doc", "architecture.md")).read()
items = dict(re.findall(r"^- suite `(\w+)`: (.*?)(?=^- suite|^\n)", arch, re.M | re.S))
check(sorted(items) == sorted(suites), "doc/architecture.md lists the suites %s, tests/meson.build has %s" % (sorted(items), sorted(suites)))
for su, fs in suites.items():
    named = set(re.findall(r"`([\w.]+\.(?:sh|py|c))`", items.get(su, "")))
    check(named == fs, "doc/architecture.md suite %s: missing %s, not in it %s" % (su, sorted(fs - named), sorted(named - fs)))

# aircraft keys: the reference against the loader's (p11.ini has every key)
keys, sec = [], None
for line in open(os.path.join(src, "studies", "aircraft", "p11.ini")):
    line = line.split(";")[0].strip()
    m = re.match(r"\[(.*)\]$", line)
    if m:
        sec = m.group(1)
    elif "=" in line:
        k = sec + "." + line.split("=")[0].strip()
        if k not in keys:
            keys.append(k)
ref = open(os.path.join(src, "doc", "aircraft-files.md")).read()
documented = re.findall(r"^\| `([a-z_.]+)` \|", ref, re.M)
check(sorted(set(documented)) == sorted(keys), "doc/aircraft-files.md keys %s differ from the loader's %s" % (sorted(set(documented) ^ set(keys)), ""))

# doc/aircraft-files.md's example errors are what the loader says: a file
# of tests/aircraft as it is, or one of studies/aircraft with the value the
# message says it got put at the line it names (the p11 example said line
# 16 for the key on line 13)
nex = 0
for name, line, msg in re.findall(r"^    ([\w.-]+\.ini):(\d+): (.*)$", ref, re.M):
    nex += 1
    if os.path.exists(os.path.join(src, "tests", "aircraft", name)):
        d = os.path.join(src, "tests", "aircraft")
    else:
        d = tempfile.mkdtemp(dir=tmp)
        lines = open(os.path.join(src, "studies", "aircraft", name)).read().split("\n")
        got = re.search(r", got (\S+)$", msg)
        k = int(line) - 1
        check(got is not None and "=" in lines[k], "doc/aircraft-files.md: the example %s:%s: no value to put there" % (name, line))
        if got and "=" in lines[k]:
            lines[k] = lines[k].split("=")[0] + "= " + got.group(1)
        open(os.path.join(d, name), "w").write("\n".join(lines))
    r = subprocess.run([os.path.join(build, "apps", "jp-eval"), "--hover", "--aircraft", "./" + name],
                       capture_output=True, text=True, cwd=d)
    first = r.stderr.split("\n")[0]
    check(r.returncode == 2 and first == "./%s:%s: %s" % (name, line, msg),
          "doc/aircraft-files.md's example '%s:%s: %s' differs from the run's '%s'" % (name, line, msg, first))
check(nex >= 4, "doc/aircraft-files.md has %d example errors" % nex)

# doc/model.md 9: each parameter's p11 value and range as the file and the loader have them
values = {}
sec, npoint = None, 0
for line in open(os.path.join(src, "studies", "aircraft", "p11.ini")):
    line = line.split(";")[0].strip()
    m = re.match(r"\[(.*)\]$", line)
    if m:
        sec = m.group(1)
    elif "=" in line:
        k, v = [t.strip() for t in line.split("=", 1)]
        k = sec + "." + k
        if k == "gear.point":
            npoint += 1
            k = "gear.point (%d)" % npoint
        values[k] = v
ranges = dict((k, "[%s, %s]" % (lo, hi)) for k, lo, hi in re.findall(r"^\| `([a-z_.]+)` \| [^|]+ \| [^|]+ \| ([^ |]+) \| ([^ |]+) \|", ref, re.M))
model = open(os.path.join(src, "doc", "model.md")).read()
rows = re.findall(r"^\| `([a-z_.]+(?: \(\d+\))?)` \| [^|]* \| ([^|]*) \| [^|]* \| ([^|]*) \|$", model, re.M)
check(len(rows) == len(values), "doc/model.md 9 lists %d parameters, p11.ini has %d" % (len(rows), len(values)))
for k, v, rng in rows:
    check(values.get(k) == v.strip(), "doc/model.md 9: %s = %s, p11.ini has %s" % (k, v.strip(), values.get(k)))
    base = k.split(" (")[0]
    if base in ranges:
        check(rng.strip() == ranges[base], "doc/model.md 9: %s range %s, the loader's %s" % (k, rng.strip(), ranges[base]))

# --list-params: the loader's table (every key of p11.ini that has one
# value, that value, and the range of doc/aircraft-files.md), in every app;
# --set is applied, and an explicit layout lists its own names
for app in apps:
    r = subprocess.run([os.path.join(build, "apps", app), "--list-params", "--format", "csv"],
                       capture_output=True, text=True)
    check(r.returncode == 0, "%s --list-params exits %d: %s" % (app, r.returncode, r.stderr))
    rows = [l.split(",") for l in r.stdout.strip().split("\n")]
    check(rows[0] == ["name", "unit", "value", "min", "max"], "%s --list-params header %s" % (app, rows[0]))
    listed = dict((x[0], x[1:]) for x in rows[1:])
    for k, v in values.items():
        if "," in v or " (" in k or not re.match(r"^[-+]?[0-9.]+(e[-+]?[0-9]+)?$", v):
            continue  # vectors, gear points (their components are listed), text, booleans
        check(k in listed and float(listed[k][1]) == float(v), "%s --list-params: %s = %s, p11.ini has %s" % (app, k, listed.get(k), v))
        if k in ranges and k in listed:
            check("[%s, %s]" % (listed[k][2], listed[k][3]) == ranges[k] or
                  [float(t) for t in listed[k][2:]] == [float(t) for t in ranges[k][1:-1].split(", ")],
                  "%s --list-params: %s range %s, doc/aircraft-files.md %s" % (app, k, listed[k][2:], ranges[k]))
r = subprocess.run([os.path.join(build, "apps", "jp-sweep"), "--param", "mass.mass=200", "--set", "mass.mass=250",
                    "--list-params", "--format", "csv"], capture_output=True, text=True)
check("mass.mass,kg,250,0.1,100000" in r.stdout.split("\n"), "jp-sweep --set mass.mass=250 --list-params: %s" % r.stdout[:200])
r = subprocess.run([os.path.join(build, "apps", "jp-fit"), "--list-params", "--aircraft", "quad"], capture_output=True, text=True)
check(re.search(r"^duct\.fr\.position\.z +m ", r.stdout, re.M) is not None, "jp-fit --aircraft quad --list-params lacks duct.fr.position.z")

# output tables: run each command, compare its columns with the table
out = open(os.path.join(src, "doc", "outputs.md")).read()
sections = re.split(r"^### ", out, flags=re.M)[1:]
ntables = 0
for sect in sections:
    head = sect.split("\n", 1)[0]
    m = re.match(r"(?:keys of )?`([^`]+)`(?: in `([^`]+)`)?", head)
    if not m:
        continue
    cmd, where = m.group(1), m.group(2)
    outdir = tempfile.mkdtemp(dir=tmp)
    argv = [a.replace("OUTDIR", outdir) for a in cmd.split()]
    argv[0] = os.path.abspath(os.path.join(build, "apps", argv[0]))
    r = subprocess.run(argv, capture_output=True, text=True, cwd=src)
    documented = re.findall(r"^\| `([^`]+)` \|", sect, re.M)
    if where:
        path = where.replace("OUTDIR", outdir)
        if path.endswith(".json"):
            got = list(json.load(open(path)).keys()) if os.path.exists(path) else []
        else:
            got = open(path).readline().strip().split(",") if os.path.exists(path) else []
    else:
        got = r.stdout.split("\n", 1)[0].split(",")
    check(got == documented, "doc/outputs.md '%s': documented %s, written %s" % (head, documented, got))
    ntables += 1
check(ntables >= 12, "doc/outputs.md documents %d tables" % ntables)
# jp-sweep --plot's data files name their columns as summary.csv and
# trims.csv do (they said value1, value2, airspeed_at_max_mps)
sd = tempfile.mkdtemp(dir=tmp)
r = subprocess.run([os.path.join(build, "apps", "jp-sweep"), "--param", "vane.pitch.area=0.03,0.06",
                    "--param", "duct.position.z=0,0.2", "--pitch", "0:30:10", "-o", sd + "/s", "--plot"],
                   capture_output=True, text=True)
check(r.returncode == 0 or "gnuplot" in r.stderr, "jp-sweep --plot: %s" % r.stderr)
known = set(open(sd + "/s/summary.csv").readline().strip().split(",")) | \
    set(open(sd + "/s/trims.csv").readline().strip().split(","))
for f in ("trim-curves.dat", "summary-curve.dat", "margin-grid.dat"):
    head = open(os.path.join(sd, "s", f)).readline()
    cols = re.split(r"[,;]", head[1:])[0].split()
    ncol = max(len(l.split()) for l in open(os.path.join(sd, "s", f)) if l.strip() and not l.startswith("#"))
    check(len(cols) == ncol and all(c in known for c in cols),
          "jp-sweep's %s names its %d columns %s, not all summary.csv's or trims.csv's" % (f, ncol, cols))

# jp-sweep --speed: the pitch-down columns are the trimmed attitudes
# (jp-trim's at those speeds), the airspeed the grid's value as given
def csv_rows(text):
    lines = text.strip().split("\n")
    h = lines[0].split(",")
    return [dict(zip(h, l.split(","))) for l in lines[1:]]
sw = csv_rows(subprocess.run([os.path.join(build, "apps", "jp-sweep"), "--param", "vane.pitch.area=0.06", "--speed", "0:28:2",
                              "--format", "csv"], capture_output=True, text=True).stdout)[0]
tr = csv_rows(subprocess.run([os.path.join(build, "apps", "jp-trim"), "--speed", "0:28:2", "--format", "csv"],
                             capture_output=True, text=True).stdout)
big = max(tr, key=lambda t: abs(float(t["eta_deg"])))
check(abs(float(sw["eta_max_at_pitch_down_deg"]) - float(big["pitch_down_deg"])) < 1e-6 and
      abs(float(sw["max_trimmable_pitch_down_deg"]) - float(tr[-1]["pitch_down_deg"])) < 1e-6 and
      sw["airspeed_at_max_trimmable_mps"] == "28",
      "jp-sweep --speed: %s against jp-trim's %s, %s" % (sw, big["pitch_down_deg"], tr[-1]["pitch_down_deg"]))

# jp-fit --format json: one object, its keys as doc/outputs.md lists them
r = subprocess.run([os.path.join(build, "apps", "jp-fit"), "--free", "duct.position.z", "--free", "vane.pitch.area",
                    "--trim-data", os.path.join(src, "tests", "data", "measured-trims.csv"), "--format", "json"],
                   capture_output=True, text=True)
fit_sect = out[out.index("## jp-fit"):]
para = re.search(r"`--format json` writes one object(.*?)\n\n", fit_sect, re.S)
check(para is not None, "doc/outputs.md's jp-fit section does not say what --format json writes")
if para and r.returncode == 0:
    obj = json.loads(r.stdout)
    check(isinstance(obj, dict), "jp-fit --format json is no object")
    names = [n for n in re.findall(r"`(\w+)`(?! \(an array of objects: `column`)", para.group(1)) if n != "null"]
    # (the keys of the residuals' objects are named after "residuals")
    names = [n for n in names if n != "column"]
    check(list(obj) == names, "jp-fit --format json keys %s, doc/outputs.md %s" % (list(obj), names))
    table = re.findall(r"^\| `(\w+)` \|", fit_sect.split("### ")[1], re.M)
    check(list(obj["estimates"][0]) == table, "jp-fit JSON estimates keys %s, the table %s" % (list(obj["estimates"][0]), table))
    st = re.search(r"\(the body accelerations.*?\): (.*?)\)\)\.", fit_sect, re.S).group(1)
    while re.search(r"\([^()]*\)", st):
        st = re.sub(r"\([^()]*\)", "", st)  # the names, not what the parentheses say of them
    stats = ["column"] + re.findall(r"`(\w+)`", st)
    check(list(obj["residuals"][0]) == stats, "jp-fit JSON residuals keys %s, doc/outputs.md %s" % (list(obj["residuals"][0]), stats))
print("%d passed, %d failed" % (npass, nfail))
sys.exit(1 if nfail else 0)
