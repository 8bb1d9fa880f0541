# A man page per app, made from its --help and --version by help2man.  The
# quick start's study installs no help2man (the tests need it: tests/docs.py
# and install.sh read the pages): without it the build has no man pages.
help2man = find_program('help2man', required: false)
if not help2man.found()
  warning('help2man not found: no man pages (./quickstart test installs it)')
endif
env_prog = find_program('env')
man_names = {
  'jp-eval': 'evaluate the jetpack model xdot = f(x, u)',
  'jp-trim': 'trim the jetpack in steady flight',
  'jp-lin': 'linearise the jetpack: modes, derivatives, state-space files',
  'jp-sweep': 'sweep design parameters of the jetpack',
  'jp-sim': 'simulate the jetpack with its controllers',
  'jp-fit': 'identify jetpack parameters from measured trims and flights',
  'jp-design': 'design LQR state feedback across the speed envelope',
}
man_pages = []
# EXAMPLES (one unbroken line each, from --help) and SEE ALSO: man-include.sh
man_include = files('man-include.sh')
foreach app, exe : help2man.found() ? {'jp-eval': jp_eval, 'jp-trim': jp_trim, 'jp-lin': jp_lin,
                    'jp-sweep': jp_sweep, 'jp-sim': jp_sim, 'jp-fit': jp_fit,
                    'jp-design': jp_design} : {}
  man_h2m = custom_target(app + '.h2m',
    output: app + '.h2m',
    command: [find_program('sh'), man_include, exe, '@OUTPUT@'])
  man_pages += custom_target(app + '.1',
    output: app + '.1',
    input: man_h2m,
    command: [env_prog, 'JETPACK_MAN=1', help2man, '--no-info', '--name=' + man_names[app], '--section=1',
              '--include=@INPUT@', '--output=@OUTPUT@', exe],
    build_by_default: true,
    install: true,
    install_dir: get_option('mandir') / 'man1')
endforeach
