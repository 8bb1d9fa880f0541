# The apps link the library's objects statically (lib/meson.build's
# jetpack_static_dep), and LAPACKE only where they reach the eigen solver
# (jp-lin: modes, coupling; jp-sweep: the handling-quality columns).
# jp-sim, jp-trim, jp-eval and jp-fit then do not load liblapacke, LAPACK
# and OpenBLAS, whose mapping and relocation cost every process 7-8 ms on
# the benchmark machine (doc/performance.md).
subdir('common')
subdir('plots')
cli_dep = declare_dependency(link_with: cli_lib, include_directories: [inc, common_inc],
  dependencies: [jetpack_static_dep])
lapack_cli_dep = [cli_dep, lapacke_dep]

jp_eval = executable('jp-eval', 'jp-eval.c', dependencies: cli_dep, install: true)
jp_trim = executable('jp-trim', 'jp-trim.c', dependencies: cli_dep, install: true)
jp_lin = executable('jp-lin', 'jp-lin.c', 'linfiles.c', 'linbode.c', 'linmodes.c', dependencies: lapack_cli_dep, install: true)
jp_sweep = executable('jp-sweep', 'jp-sweep.c', 'sweepfiles.c', dependencies: lapack_cli_dep, install: true)
jp_sim = executable('jp-sim', 'jp-sim.c', 'simplot.c', simcmd_src, dependencies: cli_dep, install: true)
fit_src = files('fitdata.c', 'fitfile.c', 'fitplot.c') # jp-fit's data, fitted file and figures
jp_fit = executable('jp-fit', 'jp-fit.c', fit_src, dependencies: cli_dep, install: true)
# jp-design reaches lqr.c: LAPACKE and SLICOT
jp_design = executable('jp-design', 'jp-design.c', 'designfiles.c', dependencies: [lapack_cli_dep, slicot_dep],
  install: true)
