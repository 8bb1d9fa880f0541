"""The docs are kept true: every option an app accepts is in its --help and
its man page, and every option --help names is accepted; every --option
the README and doc pages mention exists; the keys of doc/aircraft-files.md
are the loader's (those of p11.ini, which must give every key); every
output table of doc/outputs.md is what its command writes, column for
column; every link of the README and the doc pages resolves.
Usage: python3 docs.py BUILD_DIR SOURCE_DIR; prints 'N passed, M failed'."""
import json, os, re, subprocess, sys, tempfile

build, src = sys.argv[1], sys.argv[2]
npass = nfail = 0

def check(cond, what):
    global npass, nfail
    if cond:
        npass += 1
    else:
        nfail += 1
        print("FAIL:", what, file=sys.stderr)

apps = ["jp-eval", "jp-trim", "jp-lin", "jp-sweep", "jp-sim", "jp-fit"]
trim_apps = {"jp-trim", "jp-lin", "jp-sweep", "jp-sim"}
opt_re = re.compile(r'strcmp\((?:a|s), "(--?[a-z][a-z-]*)"\)')

def accepted(app):
    files = ["apps/%s.c" % app, "apps/cli.c"] + (["apps/trimcli.c"] if app in trim_apps else [])
    opts = set()
    for f in files:
        opts |= set(opt_re.findall(open(os.path.join(src, f)).read()))
    return opts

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
            "jp-fit": r"-o, --output FILE +the fitted aircraft file"}.get(app, r"-o, --output FILE +write the output to FILE instead of stdout")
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
tmp = tempfile.mkdtemp()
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
print("%d passed, %d failed" % (npass, nfail))
sys.exit(1 if nfail else 0)
