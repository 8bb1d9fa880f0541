bench_f = executable('bench_f', 'bench_f.c', dependencies: [jetpack_dep])
benchmark('f', bench_f, suite: 'bench', timeout: 300)
