# The Python package jetpack (doc/python.md): the library's objects in an
# extension module (numpy's C API), built for the interpreter of the
# option python (meson_options.txt).  The python3 first on PATH may be one
# without numpy (a pyenv or virtual environment): auto takes the first of
# /usr/bin/python3 (Debian's, with python3-numpy) and python3 that imports
# numpy.  Without one, or without Python's headers, the package is not
# built and its tests say so (exit 77: skipped).
py_ok = false
py_why = ''
py_choice = get_option('python')
if py_choice == 'none'
  py_why = 'the option python is none'
elif not get_option('apps')
  py_why = 'the package needs the apps\' trim code (-Dapps=true)'
else
  pymod = import('python')
  py_cands = py_choice == 'auto' ? ['/usr/bin/python3', 'python3'] : [py_choice]
  foreach cand : py_cands
    if not py_ok
      p = pymod.find_installation(cand, required: false, modules: ['numpy'])
      if p.found() and p.dependency(required: false).found()
        py = p
        py_ok = true
      endif
    endif
  endforeach
  if not py_ok
    py_why = 'no interpreter of ' + ', '.join(py_cands) + ' imports numpy and has its headers (Debian: apt-get install python3-dev python3-numpy, or -Dpython=PATH)'
  endif
endif

if py_ok
  numpy_inc = run_command(py, '-c', 'import numpy; print(numpy.get_include())',
                          check: true).stdout().strip()
  py_pkg_install_dir = py.get_install_dir() / 'jetpack'
  subdir('jetpack')
  message('Python package jetpack for ' + py.full_path())
else
  message('Python package jetpack not built: ' + py_why)
endif
python_build_dir = meson.current_build_dir()
