cli_lib = static_library('jpcli', 'cli.c', 'trimcli.c', 'numfmt.c',
  include_directories: inc,
  dependencies: [jetpack_dep])
cli_dep = declare_dependency(link_with: cli_lib, include_directories: inc,
  dependencies: [jetpack_dep])

jp_eval = executable('jp-eval', 'jp-eval.c', dependencies: cli_dep, install: true,
  install_rpath: app_rpath)
jp_trim = executable('jp-trim', 'jp-trim.c', dependencies: cli_dep, install: true,
  install_rpath: app_rpath)
jp_lin = executable('jp-lin', 'jp-lin.c', 'linfiles.c', dependencies: cli_dep, install: true,
  install_rpath: app_rpath)
jp_sweep = executable('jp-sweep', 'jp-sweep.c', dependencies: cli_dep, install: true,
  install_rpath: app_rpath)
jp_sim = executable('jp-sim', 'jp-sim.c', 'simcmd.c', dependencies: cli_dep, install: true,
  install_rpath: app_rpath)
jp_fit = executable('jp-fit', 'jp-fit.c', dependencies: cli_dep, install: true,
  install_rpath: app_rpath)
