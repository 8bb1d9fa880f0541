project('jetpack', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>= 1.0.0',
  # b_lto: the apps link the library's objects (apps/meson.build), and
  # link-time optimisation works across those files: fig13's main thread
  # 5 % fewer instructions and about 2 ms of its 27, bench_f's f 4 % fewer,
  # the same results bit for bit (doc/performance.md)
  default_options: ['c_std=c11', 'warning_level=3', 'buildtype=release', 'b_lto=true'])

cc = meson.get_compiler('c')
m_dep = cc.find_library('m', required: false)
gsl_dep = dependency('gsl')
nlopt_dep = dependency('nlopt')
lapacke_dep = dependency('lapacke')
# SLICOT (Debian libslicot-dev), the Riccati solver of lib/analysis/lqr.c:
# a Fortran library with no pkg-config file; it brings its own BLAS and LAPACK
slicot_dep = cc.find_library('slicot')
inih_dep = dependency('inih')
# libcsv (Debian's libcsv-dev; no pkg-config file): the CSV of jp-fit's data
# files (apps/common/datafile.c), linked statically as GSL and inih are
csv_dep = cc.find_library('csv', has_headers: ['csv.h'], static: true)

datadir = get_option('prefix') / get_option('datadir') / 'jetpack'
aircraft_src_dir = meson.current_source_dir() / 'studies' / 'aircraft'
aircraft_install_dir = datadir / 'aircraft'

add_project_arguments('-D_DEFAULT_SOURCE', language: 'c')  # POSIX 2008 and M_PI with -std=c11
add_project_arguments('-DJP_VERSION="' + meson.project_version() + '"', language: 'c')
# the installed apps carry the library's code (apps/meson.build) and find
# the aircraft files relative to themselves (a relocatable install: any
# prefix, DESTDIR, no LD_LIBRARY_PATH)
bin_up = ''
foreach part : get_option('bindir').split('/')
  bin_up += '../'
endforeach
aircraft_rel_dir = bin_up + get_option('datadir') / 'jetpack' / 'aircraft'

inc = include_directories('include')
subdir('include/jetpack')
subdir('lib')
if get_option('apps')
  subdir('apps')
  subdir('doc')
endif
subdir('studies')
subdir('python')
if get_option('tests')
  subdir('tests')
endif
subdir('bench')
