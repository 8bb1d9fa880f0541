# libFuzzer harnesses (clang only): configure a build of their own with
#   CC=clang meson setup build-fuzz -Dfuzz=true \
#     -Dc_args=-fsanitize=fuzzer-no-link,address,undefined -Db_lundef=false
# and run them with tests/fuzz/run.sh (what .ci/run does).
if not cc.has_argument('-fsanitize=fuzzer-no-link')
  error('-Dfuzz=true needs a compiler with libFuzzer (CC=clang)')
endif
fuzz_args = ['-DJP_FUZZ_P11="' + aircraft_src_dir / 'p11.ini' + '"']
foreach h : ['aircraft', 'set', 'range', 'eval', 'simcmd', 'numfmt', 'datafile', 'hq_criteria']
  extra = h == 'simcmd' ? simcmd_src : []
  executable('fuzz_' + h, 'fuzz_' + h + '.c', extra,
    c_args: fuzz_args,
    link_args: ['-fsanitize=fuzzer,address,undefined'],
    dependencies: [cli_dep])
endforeach
