/* A minimal test harness: each CHECK counts, a failure prints file, line and
 * the values, and check_done() returns the exit status for meson. */
#ifndef JETPACK_TESTS_CHECK_H
#define JETPACK_TESTS_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>

#include "jetpack/jetpack.h"

static int check_failures, check_count;

#define CHECK(cond, ...)                                               \
    do {                                                               \
        check_count++;                                                 \
        if (!(cond)) {                                                 \
            check_failures++;                                          \
            fprintf(stderr, "%s:%d: FAIL: %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                              \
            fputc('\n', stderr);                                       \
        }                                                              \
    } while (0)

/* |a - b| <= tol (absolute) */
#define CHECK_ABS(a, b, tol, what)                                               \
    do {                                                                         \
        const double ca_ = (a), cb_ = (b);                                       \
        CHECK(fabs(ca_ - cb_) <= (tol), "%s: %.17g vs %.17g (diff %.3g, tol %.3g)", \
              what, ca_, cb_, fabs(ca_ - cb_), (double)(tol));                   \
    } while (0)

/* |a - b| <= tol * max(|b|, floor) (relative) */
#define CHECK_REL(a, b, tol, what)                                               \
    do {                                                                         \
        const double ca_ = (a), cb_ = (b);                                       \
        const double sc_ = fabs(cb_) > 1e-300 ? fabs(cb_) : 1.0;                 \
        CHECK(fabs(ca_ - cb_) <= (tol) * sc_, "%s: %.17g vs %.17g (rel %.3g, tol %.3g)", \
              what, ca_, cb_, fabs(ca_ - cb_) / sc_, (double)(tol));             \
    } while (0)

static inline int check_done(const char *name)
{
    printf("%s: %d checks, %d failed\n", name, check_count, check_failures);
    return check_failures ? 1 : 0;
}

/* Loads an aircraft of the source tree (studies/aircraft/NAME.ini). */
static inline struct jp_model *check_model(const char *name)
{
    char path[1024], err[4096];
    snprintf(path, sizeof path, "%s/%s.ini", JP_TEST_AIRCRAFT_DIR, name);
    struct jp_params p;
    if (jp_aircraft_load(path, NULL, 0, &p, err, sizeof err) != JP_OK) {
        fprintf(stderr, "cannot load %s: %s\n", path, err);
        exit(1);
    }
    struct jp_model *m = jp_model_new(&p, err, sizeof err);
    if (!m) {
        fprintf(stderr, "cannot build %s: %s\n", path, err);
        exit(1);
    }
    return m;
}

static inline struct jp_params check_params(const char *name)
{
    struct jp_model *m = check_model(name);
    struct jp_params p = *jp_model_params(m);
    jp_model_free(m);
    return p;
}

/* A deterministic uniform random number in [a, b) (xorshift64*). */
static inline double check_rand(unsigned long long *s, double a, double b)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    const unsigned long long r = *s * 2685821657736338717ULL;
    return a + (b - a) * (double)(r >> 11) / 9007199254740992.0;
}

#endif
