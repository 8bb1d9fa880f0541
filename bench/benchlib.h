/* What the benchmarks share: a monotonic clock and loading an aircraft by
 * name (as the apps do). */
#ifndef JETPACK_BENCH_BENCHLIB_H
#define JETPACK_BENCH_BENCHLIB_H

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "jetpack/jetpack.h"

static inline double bench_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static inline struct jp_model *bench_model(const char *name)
{
    gsl_set_error_handler_off();
    char path[1024], err[4096];
    struct jp_params p;
    if (jp_aircraft_find(name, path, sizeof path, err, sizeof err)
        || jp_aircraft_load(path, NULL, 0, &p, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(1);
    }
    struct jp_model *m = jp_model_new(&p, err, sizeof err);
    if (!m) {
        fprintf(stderr, "%s\n", err);
        exit(1);
    }
    return m;
}

#endif
