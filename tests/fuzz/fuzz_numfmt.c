/* libFuzzer harness for the apps' number formatter (apps/common/numfmt.c): the
 * input's bytes, 8 at a time, are doubles; numfmt_g must write printf's
 * "%.*g" bytes for every precision 1..17, numfmt_f (where it accepts the
 * number) "%.*f"'s for 0..17 decimals, and numfmt_exact the shortest of
 * %.15g, %.16g, %.17g that strtod reads back, for each (the sanitizers
 * watch the 128-bit shifts). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../apps/common/numfmt.h"

static void fail(const char *what, double v, const char *got, const char *want)
{
    fprintf(stderr, "%s of %a: numfmt \"%s\", printf \"%s\"\n", what, v, got, want);
    abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    for (size_t off = 0; off + 8 <= size; off += 8) {
        double v;
        memcpy(&v, data + off, sizeof v);
        if (!isfinite(v))
            continue;
        char got[NUMFMT_MAX], want[40];
        for (int p = 1; p <= 17; p++) {
            const int n = numfmt_g(got, v, p);
            snprintf(want, sizeof want, "%.*g", p, v);
            if (strcmp(got, want) != 0 || n != (int)strlen(want))
                fail("%.*g", v, got, want);
        }
        for (int d = 0; d <= 17; d++) {
            char wf[400];
            const int nf = numfmt_f(got, v, d);
            if (nf < 0)
                continue; /* the caller's printf: the text would not fit */
            snprintf(wf, sizeof wf, "%.*f", d, v);
            if (strcmp(got, wf) != 0 || nf != (int)strlen(wf))
                fail("%.*f", v, got, wf);
        }
        const int n = numfmt_exact(got, v);
        if (v == 0.0) {
            strcpy(want, "0");
        } else if (fabs(v) < 1e15 && v == (double)(long long)v) {
            snprintf(want, sizeof want, "%lld", (long long)v);
        } else {
            for (int p = 15; p <= 17; p++) {
                snprintf(want, sizeof want, "%.*g", p, v);
                if (strtod(want, NULL) == v)
                    break;
            }
        }
        if (strcmp(got, want) != 0 || n != (int)strlen(want))
            fail("the shortest form", v, got, want);
    }
    return 0;
}
