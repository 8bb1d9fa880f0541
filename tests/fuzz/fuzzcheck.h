/* What every fuzz harness checks after a successful parse: the model of
 * the parsed aircraft (or p11) evaluated at a hover-like state returns
 * either an error status or finite derivatives, never OK with a NaN. */
#ifndef JETPACK_FUZZCHECK_H
#define JETPACK_FUZZCHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "jetpack/jetpack.h"

static inline void fuzz_check_f(const struct jp_model *m, const double *x, const double *u)
{
    double xd[JP_MAX_NX];
    if (jp_f(m, x, u, xd, NULL) != JP_OK)
        return;
    for (int i = 0; i < jp_model_nx(m); i++)
        if (!isfinite(xd[i])) {
            fprintf(stderr, "f returned OK with %s_dot = %g\n", jp_model_state_name(m, i), xd[i]);
            abort();
        }
}

static inline void fuzz_check_model(const struct jp_params *p)
{
    struct jp_model *m = jp_model_new(p, NULL, 0);
    if (!m)
        return;
    /* an aircraft of any layout: its own state and control counts */
    double x[JP_MAX_NX], u[JP_MAX_NU] = {0};
    jp_hover_point(m, 10.0, x, u);
    fuzz_check_f(m, x, u);
    x[JP_U] = 10.0;
    x[JP_THETA] = -0.2;
    u[jp_model_nu(m) > 1 ? 1 : 0] += 0.1;
    fuzz_check_f(m, x, u);
    jp_model_free(m);
}

/* The input as a NUL-terminated string (malloc'ed; NULL if out of memory). */
static inline char *fuzz_cstring(const unsigned char *data, size_t size)
{
    char *buf = malloc(size + 1);
    if (buf) {
        for (size_t i = 0; i < size; i++)
            buf[i] = (char)data[i];
        buf[size] = '\0';
    }
    return buf;
}

#endif
