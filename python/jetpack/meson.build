# build/python/jetpack: the package as it is installed (PYTHONPATH=build/python)
fs = import('fs')
py_sources = ['__init__.py', '_results.py']
foreach f : py_sources
  fs.copyfile(f)
endforeach
py.install_sources(py_sources, subdir: 'jetpack')

# where the package looks an aircraft name up: the source tree's
# studies/aircraft from the build tree, the installed data directory
# (found relative to the installed package, then as configured) once installed
configure_file(input: '_paths.py.in', output: '_paths.py',
  configuration: {'MODE': 'build', 'AIRCRAFT_DIR': aircraft_src_dir, 'PKG_DIR': ''})
configure_file(input: '_paths.py.in', output: '_paths_install',
  configuration: {'MODE': 'install', 'AIRCRAFT_DIR': aircraft_install_dir,
                  'PKG_DIR': get_option('prefix') / py_pkg_install_dir})
install_data(meson.current_build_dir() / '_paths_install', install_dir: py_pkg_install_dir,
  rename: '_paths.py')

jetpack_ext = py.extension_module('_jetpack', '_jetpack.c', simcmd_src,
  include_directories: [inc, include_directories(numpy_inc), common_inc],
  c_args: ['-DNPY_NO_DEPRECATED_API=NPY_1_7_API_VERSION', '-Wno-pedantic'],
  link_with: [jetpack_objs, cli_lib],
  dependencies: [py.dependency(), gsl_dep, inih_dep, nlopt_dep, lapacke_dep, m_dep,
                 dependency('threads')],
  install: true,
  subdir: 'jetpack')
