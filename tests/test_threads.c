/* The apps start with one thread: cli_init stops the thread pool that
 * OpenBLAS (the LAPACK of Debian machines with Octave, and of CI) starts
 * when it loads, whose threads would otherwise spin in sched_yield for
 * about 0.1 s of every run (cli.c).  Run without OPENBLAS_NUM_THREADS
 * (tests/meson.build); with another LAPACK, or on one core, there is no
 * pool and the count is 1 either way. */
#include <stdio.h>
#include <string.h>

#include "../apps/common/cli.h"

static int threads(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    if (!f)
        return -1;
    char line[256];
    int n = -1;
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "Threads: %d", &n) == 1)
            break;
    fclose(f);
    return n;
}

int main(void)
{
    const int before = threads();
    if (before < 0) {
        printf("no /proc/self/status: skipped\n");
        return 77;
    }
    struct cli c;
    cli_init(&c, "test_threads");
    const int after = threads();
    printf("threads: %d when the libraries have loaded, %d after cli_init\n", before, after);
    if (after != 1) {
        printf("FAIL: expected 1 thread after cli_init\n");
        return 1;
    }
    return 0;
}
