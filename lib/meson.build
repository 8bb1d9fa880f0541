jetpack_sources = files(
  'model/airspeed.c',      # atmosphere and airspeed with wind (39)
  'model/engine.c',        # engine lag (14)
  'model/duct_thrust.c',   # momentum theory (8)-(13)
  'model/duct_normal.c',   # momentum drag and centre of pressure (15)-(22)
  'model/vanes.c',         # roll, pitch, yaw vanes (26)-(38)
  'model/body_drag.c',     # body drag (40), (41)
  'model/gear.c',          # landing gear (42)-(47)
  'model/gyro.c',          # gyration (48)
  'model/eom.c',           # equations of motion (51), (52): sums the above
  'model/model.c',         # the model object and derived quantities
  'model/params.c',        # parameter table, named access, validation
  'model/layout_params.c', # an explicit layout's keys: names, ranges, validation
  'model/aircraft.c',      # INI aircraft files
  'model/aircraft_layout.c', # INI aircraft files: an explicit layout's sections
  'analysis/trim.c',          # analysis: steady-flight trim: the problem and its result
  'analysis/trim_solve.c',    # analysis: steady-flight trim: Newton and the NLopt search
  'analysis/linear.c',        # analysis: finite-difference linearisation
  'analysis/coupling.c',      # analysis: longitudinal-lateral coupling, reduced models' crossings (LAPACKE)
  'analysis/modes.c',         # analysis: eigenvalues, modes, names (LAPACKE)
  'analysis/derivatives.c',   # analysis: the stability and control derivative table
  'analysis/envelope.c',      # analysis: trims, linearisations, tracked modes along a curve
  'analysis/sweep.c',         # analysis: design sweeps on all cores
  'analysis/bigmem.c',        # large zeroed result arrays on huge pages
  'analysis/control.c',       # the rate and attitude controllers
  'analysis/statefb.c',       # the state-feedback controller with a gain schedule: its law
  'analysis/statefb_load.c',  # the state-feedback controller: controller files (INI)
  'analysis/sim.c',           # analysis: simulation (GSL odeiv2)
  'analysis/identify.c',      # analysis: parameter identification: the model's predictions of trims and flights
  'analysis/identify_fit.c',  # analysis: parameter identification: the fit (GSL multifit)
  'analysis/identify_stats.c', # analysis: parameter identification: what a fit is worth
  'analysis/freq.c',          # analysis: frequency responses (Laub's Hessenberg method, GSL)
  'analysis/hq.c',            # analysis: handling-quality metrics (ADS-33E-PRF bandwidth, heave fit)
  'analysis/hq_criteria.c',   # analysis: handling-quality criteria from a file, Level verdicts
  'analysis/lqr.c',           # analysis: LQR (SLICOT SB02OD's Riccati solution) and loop margins
)

jetpack_deps = [gsl_dep, inih_dep, nlopt_dep, lapacke_dep, slicot_dep, m_dep, dependency('threads')]
# what the objects compile against, without linking any of it: each program
# that links them says which libraries it links, and how
jetpack_compile_deps = []
foreach d : jetpack_deps
  jetpack_compile_deps += d.partial_dependency(compile_args: true, includes: true)
endforeach

# The objects once, as an archive: the shared library is all of it, and the
# apps link it statically, so that a process maps only the libraries its
# own calls reach (apps/meson.build).
jetpack_objs = static_library('jetpack_objs', jetpack_sources,
  include_directories: inc,
  pic: true,
  c_args: ['-DJP_BUILDING_LIB',
           '-DJP_AIRCRAFT_SRC_DIR="' + aircraft_src_dir + '"',
           '-DJP_AIRCRAFT_INSTALL_DIR="' + aircraft_install_dir + '"',
           '-DJP_AIRCRAFT_REL_DIR="' + aircraft_rel_dir + '"',
           '-DJP_BUILD_ROOT="' + meson.project_build_root() + '"'],
  dependencies: jetpack_compile_deps,
  gnu_symbol_visibility: 'hidden')

libjetpack = library('jetpack',
  link_whole: jetpack_objs,
  dependencies: jetpack_deps,
  version: meson.project_version(),
  install: true)

jetpack_dep = declare_dependency(link_with: libjetpack, include_directories: inc,
  dependencies: [gsl_dep, m_dep])

# The library's objects for a static link, without LAPACKE: the linker
# takes from the archive only the objects a program reaches, and only
# modes.c calls LAPACK (from coupling.c, envelope.c, hq.c).  A program
# that reaches them adds lapacke_dep (jp-lin, jp-sweep), and one that
# reaches them without it fails to link, naming the LAPACKE symbol.  GSL
# and inih are linked statically too (their Debian -dev packages carry the
# archives; pkg-config --static): a process then maps neither libgsl nor
# libgslcblas, 0.7-0.8 ms of every start on the benchmark machine.
# NLopt has no archive in Debian and stays shared.  SLICOT (lqr.c, a
# Fortran library without a pkg-config file) likewise only for the
# programs that reach lqr.c (jp-design: slicot_dep beside lapacke_dep).
jetpack_static_dep = declare_dependency(link_with: jetpack_objs, include_directories: inc,
  dependencies: [dependency('gsl', static: true), dependency('inih', static: true), nlopt_dep,
                 m_dep, dependency('threads')])

pkg = import('pkgconfig')
pkg.generate(libjetpack,
  name: 'jetpack',
  filebase: 'jetpack',
  description: 'Twin ducted-fan VTOL jetpack flight-dynamics model',
  requires_private: ['gsl', 'inih', 'nlopt', 'lapacke'])
