/* Names joined without printf, for the analyses' per-point labels. */
#ifndef JETPACK_JOIN_H
#define JETPACK_JOIN_H

#include <stddef.h>
#include <string.h>

/* a, b, c and d one after the other into out (n bytes), cut to fit and
 * terminated as snprintf's "%s%s%s%s" cuts them (nothing written when n is
 * 0).  The modes' names and the states' labels are made at every
 * operating point: by snprintf they cost 17,800 instructions a point in
 * bench_lin (callgrind), half of the modes' work beside dgeev. */
static inline void jp_join4(char *out, size_t n, const char *a, const char *b, const char *c,
                            const char *d)
{
    if (n == 0)
        return;
    const char *part[4] = {a, b, c, d};
    size_t used = 0;
    for (int k = 0; k < 4 && used < n - 1; k++) {
        const size_t len = strlen(part[k]), room = n - 1 - used, take = len < room ? len : room;
        memcpy(out + used, part[k], take);
        used += take;
    }
    out[used] = '\0';
}

#endif
