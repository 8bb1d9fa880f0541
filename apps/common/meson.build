# The apps' shared machinery, one file per job (doc/architecture.md):
# cli (the common options and the model), args (numbers, ranges, lists),
# tables and numfmt (the writers and their number formatter), stream (the
# asynchronous row writer), outfile, leftovers and writeerr (output files
# made whole or not at all), plot (the one gnuplot driver), datafile (the
# one reader of data files, their CSV through libcsv), trimcli (the trim
# options and rows), hqcli (--hq-criteria: the Level and source
# columns), simcmd (jp-sim's command files,
# also read by the Python package), ctlopt (the controller options: a
# paper's controller or a controller file).
common_inc = include_directories('.')
cli_lib = static_library('jpcli', 'cli.c', 'args.c', 'tables.c', 'stream.c', 'outfile.c', 'leftovers.c', 'writeerr.c',
  'trimcli.c', 'numfmt.c', 'plot.c', 'datafile.c', 'ctlopt.c', 'hqcli.c',
  include_directories: [inc, common_inc],
  c_args: ['-DJP_PLOTS_SRC_DIR="' + meson.project_source_root() / 'apps' / 'plots' + '"',
           '-DJP_PLOTS_INSTALL_DIR="' + datadir / 'plots' + '"',
           '-DJP_PLOTS_REL_DIR="' + bin_up + get_option('datadir') / 'jetpack' / 'plots' + '"',
           '-DJP_BUILD_ROOT="' + meson.project_build_root() + '"'],
  dependencies: [gsl_dep.partial_dependency(compile_args: true, includes: true),
                 dependency('threads'), csv_dep])
simcmd_src = files('simcmd.c')
numfmt_src = files('numfmt.c')
