test_args = ['-DJP_TEST_AIRCRAFT_DIR="' + aircraft_src_dir + '"',
             '-DJP_TEST_DOC_DIR="' + meson.project_source_root() / 'doc' + '"',
             '-DJP_TEST_REFERENCE_DIR="' + meson.current_source_dir() / 'reference' + '"',
             '-DJP_TEST_DATA_DIR="' + meson.current_source_dir() / 'aircraft' + '"']

threads_dep = dependency('threads')
foreach t : [['duct', 'model'], ['model', 'model'], ['params', 'model'],
             ['trim', 'analysis'], ['linear', 'analysis'], ['lin_errors', 'analysis'],
             ['sim', 'analysis'], ['reference', 'model'], ['identify', 'analysis'],
             ['hq', 'analysis'], ['layout', 'model'], ['statefb', 'analysis'], ['hq_criteria', 'analysis'], ['lqr', 'analysis'],
             ['jacobian', 'analysis']]
  exe = executable('test_' + t[0], 'test_' + t[0] + '.c',
    c_args: test_args, dependencies: [jetpack_dep, inih_dep, threads_dep])
  test(t[0], exe, suite: t[1], timeout: 300)
endforeach

# the apps' number formatter against printf and strtod
test('numfmt', executable('test_numfmt', 'test_numfmt.c', numfmt_src,
  include_directories: common_inc, dependencies: m_dep), suite: 'apps', timeout: 120)
# and as on a machine without 128-bit integers (printf for every number)
test('numfmt-printf', executable('test_numfmt_printf', 'test_numfmt.c',
  numfmt_src, c_args: ['-U__SIZEOF_INT128__', '-DSHARE=10'],
  include_directories: common_inc, dependencies: m_dep), suite: 'apps', timeout: 120)

sh = find_program('sh')
# OpenBLAS's thread pool stopped at the apps' start (env -u: the pool only
# exists without OPENBLAS_NUM_THREADS), linked as jp-lin is, with LAPACKE
# kept although the test calls none of it (--no-as-needed): the apps that
# load LAPACK are the ones with the pool
test('writers', executable('test_writers', 'test_writers.c', dependencies: cli_dep), suite: 'apps')
# the shared modules' promises (apps/common/*.h), each error path included:
# args (numbers, ranges, lists and their messages), outfile with leftovers
# and writeerr (atomic files, staging directories, signals, a full disk),
# plot (the names gnuplot reads, the styles' search), trimcli; datafile
# (the line rules and the CSV by libcsv, in memory) and fitmods (jp-fit's
# data, fitted file and figures: apps/fit*.h, jp-fit's own modules)
plot_test_args = ['-DJP_TEST_PLOTS_SRC_DIR="' + meson.project_source_root() / 'apps' / 'plots' + '"',
  '-DJP_TEST_PLOTS_INSTALL_DIR="' + datadir / 'plots' + '"',
  '-DJP_TEST_PLOTS_REL_DIR="' + bin_up + get_option('datadir') / 'jetpack' / 'plots' + '"']
foreach t : [['args', 'apps'], ['outfile', 'apps'], ['plot', 'apps'], ['trimcli', 'apps'],
             ['datafile', 'apps'], ['fitmods', 'apps']]
  test(t[0], executable('test_' + t[0], 'test_' + t[0] + '.c', t[0] == 'fitmods' ? fit_src : [],
    c_args: test_args + plot_test_args, include_directories: include_directories('../apps'),
    dependencies: [cli_dep, gsl_dep]), suite: t[1])
endforeach
test('threads', find_program('env'), args: ['-u', 'OPENBLAS_NUM_THREADS',
  executable('test_threads', 'test_threads.c', dependencies: lapack_cli_dep,
    link_args: ['-Wl,--no-as-needed'])], suite: 'apps')
test('bad-aircraft', sh,
  args: [files('bad_aircraft.sh'), jp_eval, meson.current_source_dir() / 'aircraft'],
  suite: 'aircraft')
test('eval-stdin', sh,
  args: [files('eval_stdin.sh'), jp_eval, aircraft_src_dir / 'p11.ini'],
  suite: 'apps')
test('trim-app', sh, args: [files('trim_app.sh'), jp_trim], suite: 'apps')
test('lin-app', sh, args: [files('lin_app.sh'), jp_lin], suite: 'apps')
test('sweep-app', sh, args: [files('sweep_app.sh'), jp_sweep, jp_trim, jp_lin], suite: 'apps', timeout: 120)
test('hq-criteria-app', sh, args: [files('hq_criteria_app.sh'), jp_lin, jp_sweep], suite: 'apps', timeout: 120)
test('layout-app', sh, args: [files('layout_app.sh'), meson.project_build_root() / 'apps',
  meson.current_source_dir() / 'aircraft', meson.project_source_root() / 'studies' / 'fig13' / 'command.csv'],
  depends: [jp_trim, jp_lin, jp_sweep, jp_sim, jp_eval, jp_fit], suite: 'apps')
test('statefb-app', sh, args: [files('statefb_app.sh'), jp_lin, jp_sim, jp_fit], suite: 'apps', timeout: 120)
test('sim-app', sh, args: [files('sim_app.sh'), jp_sim, meson.project_source_root() / 'studies' / 'fig13' / 'command.csv'], suite: 'apps')
test('claims', sh, args: [files('claims.sh'), meson.project_build_root(), meson.project_source_root()],
  suite: 'apps', timeout: 300)
test('io-app', sh, args: [files('io_app.sh'), jp_trim, jp_lin, jp_sweep, jp_sim, jp_eval, jp_fit], suite: 'apps',
  timeout: 120)
# an instrumented extension in an uninstrumented interpreter: the
# sanitizers' runtimes first (their leak check off: the interpreter's
# own allocations live to its exit)
py_test_env = {}
if py_ok and get_option('b_sanitize') != 'none'
  pre = []
  foreach rt : get_option('b_sanitize').split(',')
    r = {'address': 'libasan.so', 'undefined': 'libubsan.so', 'thread': 'libtsan.so'}.get(rt, '')
    if r != ''
      pre += run_command(cc, '-print-file-name=' + r, check: true).stdout().strip()
    endif
  endforeach
  py_test_env = {'JETPACK_PY_PRELOAD': ':'.join(pre)}
endif
test('install', sh, env: py_test_env, args: [files('install.sh'), meson.project_build_root(), meson.project_version(),
  py_ok ? py.full_path() : ''],
  suite: 'apps', is_parallel: false)
if get_option('fuzz')
  subdir('fuzz')
endif
test('octave', sh, args: [files('octave.sh'), jp_lin, jp_trim, jp_sweep, jp_sim], suite: 'apps',
  timeout: 120)
# jp-design: K against Octave's lqr, A and B against jp-lin's, the margins,
# the controller file, the errors (tests/design_app.sh)
test('design-app', sh, args: [files('design_app.sh'), jp_design, jp_lin], suite: 'apps', timeout: 300)
# the design loop closed: jp-design's schedules for the four layouts,
# jp-lin --closed-loop FILE's roots against Octave's eig(A - B*K) from the
# design's JSON, every point stable, the Figure-13 command flown by the
# p11 and quad schedules (tests/design_loop.sh)
test('design-loop', sh, args: [files('design_loop.sh'), jp_design, jp_lin, jp_sim], suite: 'apps', timeout: 120)
test('figures', sh, args: [files('figures.sh'), meson.project_build_root(), meson.project_source_root()],
  suite: 'apps', timeout: 300)
python3 = find_program('python3')
test('docs', python3, args: [files('docs.py'), meson.project_build_root(), meson.project_source_root()],
  suite: 'apps', timeout: 120)
# every ```sh block of the README and doc pages, and every --help example, run
# in a temporary copy of the source tree (tests/commands.py says which blocks)
test('commands', python3, args: [files('commands.py'), meson.project_build_root(), meson.project_source_root()],
  suite: 'apps', timeout: 300)
test('cluster', sh, args: [files('cluster.sh'), jp_sweep, meson.project_source_root()], suite: 'apps',
  timeout: 120)
test('pandas', sh, args: [files('pandas.sh'), jp_trim, jp_sweep, jp_lin, jp_sim], suite: 'apps')
test('plot-app', sh, args: [files('plot_app.sh'), jp_sim, jp_fit, jp_sweep, jp_lin,
  meson.current_source_dir() / 'data' / 'measured-trims.csv'], suite: 'apps', timeout: 120)
test('fit-app', sh, args: [files('fit_app.sh'), jp_fit, jp_trim, meson.current_source_dir() / 'data' / 'measured-trims.csv', jp_sim],
  suite: 'apps', timeout: 120)
# the Python package (python/, doc/python.md) under pytest, with the
# interpreter it is built for; skipped (77) with the reason when it is not
# built (no interpreter with numpy and Python's headers)
if py_ok
  test('python', sh, env: py_test_env, args: [files('python.sh'), py.full_path(), meson.project_build_root(),
    meson.project_source_root()],
    depends: [jetpack_ext, jp_eval, jp_trim, jp_lin, jp_sim, jp_sweep, jp_fit],
    suite: 'python', timeout: 900)
else
  test('python', sh, args: ['-c', 'echo "python: the package is not built: $1" >&2; exit 77',
    'python', py_why], suite: 'python')
endif
# every JSON output of every app through a strict JSON parser, with an
# aircraft name of quotes, control bytes and bytes of no UTF-8 character
test('json-app', sh, args: [files('json_app.sh'), meson.project_build_root() / 'apps', aircraft_src_dir,
  meson.project_source_root() / 'studies' / 'fig13' / 'command.csv',
  meson.current_source_dir() / 'data' / 'measured-trims.csv'],
  depends: [jp_trim, jp_lin, jp_sweep, jp_sim, jp_eval, jp_fit], suite: 'apps', timeout: 120)
