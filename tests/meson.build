test_args = ['-DJP_TEST_AIRCRAFT_DIR="' + aircraft_src_dir + '"']

foreach t : ['duct', 'model', 'params', 'trim', 'linear']
  exe = executable('test_' + t, 'test_' + t + '.c',
    c_args: test_args, dependencies: [jetpack_dep, inih_dep, dependency('threads')])
  test(t, exe, suite: 'model')
endforeach

sh = find_program('sh')
test('bad-aircraft', sh,
  args: [files('bad_aircraft.sh'), jp_eval, meson.current_source_dir() / 'aircraft'],
  suite: 'aircraft')
test('eval-stdin', sh,
  args: [files('eval_stdin.sh'), jp_eval, aircraft_src_dir / 'p11.ini'],
  suite: 'apps')
test('trim-app', sh, args: [files('trim_app.sh'), jp_trim], suite: 'apps')
