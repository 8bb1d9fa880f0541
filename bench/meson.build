bench_f = executable('bench_f', 'bench_f.c', dependencies: [jetpack_dep])
benchmark('f', bench_f, suite: 'bench', timeout: 300)
bench_trim = executable('bench_trim', 'bench_trim.c', dependencies: [jetpack_dep])
benchmark('trim', bench_trim, suite: 'bench', timeout: 300)
bench_lin = executable('bench_lin', 'bench_lin.c', dependencies: [jetpack_dep])
benchmark('lin', bench_lin, suite: 'bench', timeout: 300)
bench_hq = executable('bench_hq', 'bench_hq.c', dependencies: [jetpack_dep])
benchmark('hq', bench_hq, suite: 'bench', timeout: 300)
bench_design = executable('bench_design', 'bench_design.c', dependencies: [jetpack_dep])
benchmark('design', bench_design, suite: 'bench', timeout: 300)
if get_option('apps')
  benchmark('jp-trim-process', find_program('bash'),
    args: [files('process.sh'), '20', jp_trim, '--pitch', '0:30:1'], suite: 'bench')
  benchmark('jp-lin-process', find_program('bash'),
    args: [files('process.sh'), '10', jp_lin, '--speed', '0:28:2'], suite: 'bench')
  benchmark('jp-design-process', find_program('bash'),
    args: [files('process.sh'), '10', jp_design, '--speed', '0:28:2'], suite: 'bench')
  benchmark('jp-sweep-grid', find_program('bash'),
    args: [files('process.sh'), '3', jp_sweep, '--param', 'duct.position.z=-0.4:0.4:0.02',
           '--param', 'vane.pitch.area=0.03:0.12:0.00225', '--pitch', '0:30:1'],
    suite: 'bench', timeout: 300)
endif
if get_option('apps')
  # jp-sim prints how much faster than real time the 60 s flight ran
  benchmark('jp-sim-fig13', jp_sim,
    args: ['--command', meson.project_source_root() / 'studies' / 'fig13' / 'command.csv',
           '--duration', '60', '--output-step', '0.01'], suite: 'bench')
  # the same writing its 6,001-row history (to /dev/null: the formatting, no disk)
  benchmark('jp-sim-fig13-history', jp_sim,
    args: ['--command', meson.project_source_root() / 'studies' / 'fig13' / 'command.csv',
           '--duration', '60', '--output-step', '0.01', '-o', '/dev/null'], suite: 'bench')
endif
if get_option('apps')
  # issue 14's writer goals as whole processes, into a temporary directory
  benchmark('outputs', find_program('sh'),
    args: [files('outputs.sh'), '5', jp_lin, jp_sim,
           meson.project_source_root() / 'studies' / 'fig13' / 'command.csv'],
    suite: 'bench', timeout: 300)
  benchmark('jp-fit', find_program('sh'),
    args: [files('fit.sh'), jp_trim, jp_sim, jp_fit,
           meson.project_source_root() / 'studies' / 'fig13' / 'command.csv'],
    suite: 'bench', timeout: 300)
endif
# the untimed forms the README's commands use: that they still run
benchmark('f-count', bench_f, args: ['p11', '6400'], suite: 'bench')
if get_option('apps')
  benchmark('compare', find_program('bash'),
    args: [files('compare.sh'), '2', meson.project_build_root()], suite: 'bench', timeout: 120)
endif
# the Python package beside bench_f, bench_trim and bench_lin (README's table)
if py_ok
  benchmark('python', py, args: [files('python_bench.py')],
    env: {'PYTHONPATH': python_build_dir}, suite: 'bench', timeout: 300)
endif
