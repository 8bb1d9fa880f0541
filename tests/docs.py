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
