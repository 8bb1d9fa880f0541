"""Every shell command the documentation shows is run: each ```sh fenced
block of README.md, doc/*.md, studies/README.md and studies/*/README.md
(indented fences in list items too) runs with `sh -eu` in a temporary
copy of the source tree (the blocks of one page in order, in one copy, as
a reader would type them), with the build's apps first on PATH.  A block
fails on a nonzero exit, and on a file it names that is not there after it
ran (a path with a '/' relative to the copy's root, or a bare file name
anywhere in the copy: `points.csv`, `lin10/V10.m` in a comment).

Each app's --help examples (its "Examples:" section, which the man page
shows too) are such a block as well, run the same way.

What counts as a command block: a ```sh fence.  Shell commands in a fence
of another language (```console, ```bash, ```shell, or none) are refused,
so that no command escapes the test by its fence; the pages have no
indented (4-space) code blocks, and commands written inline in the text
are not run.  A block that cannot run here is marked, not left out: an
HTML comment `<!-- not run: REASON -->` on the line right before its
fence, REASON saying why (a Slurm cluster, other machines, a study that a
named test runs).  A marker without a reason, or not followed by a ```sh
fence, fails; the marked blocks are listed.

Nothing is written into the source tree or outside the temporary
directory.  Usage: python3 commands.py BUILD_DIR SOURCE_DIR; prints
'N passed, M failed'."""
import glob, os, re, shutil, signal, subprocess, sys, tempfile

build, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
npass = nfail = 0

def check(cond, what):
    global npass, nfail
    if cond:
        npass += 1
    else:
        nfail += 1
        print("FAIL:", what, file=sys.stderr)

pages = ["README.md"] + sorted("doc/" + f for f in os.listdir(os.path.join(src, "doc")) if f.endswith(".md")) \
    + ["studies/README.md"] + sorted(os.path.relpath(p, src) for p in glob.glob(os.path.join(src, "studies", "*", "README.md")))

fence_re = re.compile(r"^(\s*)```\s*([\w+-]*)\s*$")
marker_re = re.compile(r"<!--\s*not run\b(.*?)-->")
command_re = re.compile(r"^\s*(\$ |jp-[a-z]+\b|sh |bash |meson |ninja |\./quickstart|sbatch )")

def blocks(page):
    """(line, lang, text, marker reason or None) of each fenced block"""
    lines = open(os.path.join(src, page)).read().split("\n")
    out, i = [], 0
    while i < len(lines):
        m = fence_re.match(lines[i])
        if not m:
            i += 1
            continue
        indent, lang, start = m.group(1), m.group(2), i
        body = []
        i += 1
        while i < len(lines) and not re.match(r"^\s*```\s*$", lines[i]):
            l = lines[i]
            body.append(l[len(indent):] if l.startswith(indent) else l.lstrip())
            i += 1
        i += 1
        prev = lines[start - 1] if start > 0 else ""
        mk = marker_re.search(prev) if prev.strip().startswith("<!--") else None
        out.append((start + 1, lang, "\n".join(body) + "\n", mk.group(1) if mk else None))
    return out, lines

def copy_tree(dst):
    def ignore(d, names):
        # a build directory inside the tree (meson's), and the git data
        return [n for n in names if n == ".git" or os.path.isdir(os.path.join(d, n, "meson-private"))]
    shutil.copytree(src, dst, ignore=ignore, symlinks=True)

# a file name: one with an extension of the tree's files, or a path into
# one of the tree's directories (words such as m/s and 2/3 are no files)
path_re = re.compile(r"(?<![\w./=:-])((?:[\w.+-]+/)*[\w+-][\w.+-]*\.(?:csv|ini|m|json|png|svg|dat|gp|sh|txt|py)"
                     r"|(?:apps|bench|build|doc|include|lib|studies|tests)/[\w.+*/-]*[\w*])(?![\w/])")

def named_files(text):
    """the file names a block mentions, commands and comments alike"""
    names = []
    for line in text.split("\n"):
        for w in path_re.findall(line):
            if w.startswith(("http", "user@")) or "..." in w or w.startswith("-"):
                continue
            names.append(w)
    return names

def present(root, name):
    if "/" in name:
        return bool(glob.glob(os.path.join(root, name)))
    for d, _, files in os.walk(root):
        if name in files or os.path.isdir(os.path.join(d, name)):
            return True
    return False

def snapshot():
    """every file of the source tree (not its build directories) with its size and time"""
    files = {}
    for d, dirs, names in os.walk(src):
        dirs[:] = [n for n in dirs if n != ".git" and not os.path.isdir(os.path.join(d, n, "meson-private"))]
        for n in names:
            st = os.lstat(os.path.join(d, n))
            files[os.path.relpath(os.path.join(d, n), src)] = (st.st_size, st.st_mtime_ns)
    return files

before = snapshot()
tmp = tempfile.mkdtemp(prefix="jp-commands.")
env = dict(os.environ, PATH=os.path.join(build, "apps") + os.pathsep + os.environ.get("PATH", ""),
           TMPDIR=tmp, HOME=tmp)
env.pop("JETPACK_AIRCRAFT_PATH", None)
def run_block(root, where, text):
    p = subprocess.Popen(["sh", "-eu", "-c", text], cwd=root, env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        _, err = p.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        _, err = p.communicate()
        err += "\n(stopped after 120 s: mark a long study as run by its test)"
    check(p.returncode == 0, "%s: the block exits %d:\n%s\n%s" % (where, p.returncode, text.rstrip(),
                                                               "\n".join(err.strip().split("\n")[-5:])))
    for name in named_files(text):
        check(present(root, name), "%s: the block names %s, which is not there after it ran" % (where, name))

def new_copy(name):
    root = os.path.join(tmp, re.sub(r"[^\w]", "_", name))
    copy_tree(root)
    # the apps where the quick start leaves them (build/apps), as links
    # to the build's: nothing is written into the build directory
    os.makedirs(os.path.join(root, "build", "apps"))
    for app in os.listdir(os.path.join(build, "apps")):
        if app.startswith("jp-") and os.access(os.path.join(build, "apps", app), os.X_OK):
            os.symlink(os.path.join(build, "apps", app), os.path.join(root, "build", "apps", app))
    return root

marked, nrun = [], 0
try:
    # the apps' --help examples
    for app in ["jp-eval", "jp-trim", "jp-lin", "jp-sweep", "jp-sim", "jp-fit", "jp-design"]:
        h = subprocess.run([os.path.join(build, "apps", app), "--help"], capture_output=True, text=True).stdout
        m = re.search(r"^Examples?:\n((?:  .*\n?)+)", h, re.M)
        check(m is not None, "%s --help has no Examples section" % app)
        if m:
            nrun += 1
            run_block(new_copy("help-" + app), "%s --help's examples" % app,
                      "\n".join(l[2:] for l in m.group(1).split("\n")) + "\n")
    for page in pages:
        bl, lines = blocks(page)
        # every marker names a reason and stands right before a sh fence
        # (a line that is the comment: one quoted in the text, in backticks, is none)
        for n, l in enumerate(lines):
            for mk in (marker_re.finditer(l) if l.strip().startswith("<!--") else []):
                reason = mk.group(1).strip().lstrip(":").strip()
                check(mk.group(1).strip().startswith(":") and len(reason.split()) >= 2,
                      "%s:%d: a 'not run' marker without a reason (write <!-- not run: REASON -->)" % (page, n + 1))
                nxt = lines[n + 1] if n + 1 < len(lines) else ""
                m = fence_re.match(nxt)
                check(m is not None and m.group(2) == "sh",
                      "%s:%d: a 'not run' marker not right before a ```sh fence" % (page, n + 1))
        if not bl:
            continue
        root = new_copy(page)
        for line, lang, text, reason in bl:
            where = "%s:%d" % (page, line)
            if lang != "sh":
                cmds = [l for l in text.split("\n") if command_re.match(l)]
                check(not cmds, "%s: a ```%s block holds shell commands (%s): make it ```sh" % (where, lang, cmds[:1]))
                continue
            if reason is not None:
                marked.append((where, reason.strip().lstrip(":").strip(), text.strip().split("\n")[0]))
                continue
            nrun += 1
            run_block(root, where, text)
    for where, reason, first in marked:
        print("not run: %s (%s): %s" % (where, first, reason))
    check(nrun >= 11, "only %d command blocks ran" % nrun)
    # the source tree is left as it was: no file of a block's written there
    after = snapshot()
    check(after == before, "the blocks changed the source tree: %s" % sorted(set(after) ^ set(before))[:5])
finally:
    shutil.rmtree(tmp, ignore_errors=True)
print("%d command blocks run, %d marked not run" % (nrun, len(marked)))
print("%d passed, %d failed" % (npass, nfail))
sys.exit(1 if nfail else 0)
