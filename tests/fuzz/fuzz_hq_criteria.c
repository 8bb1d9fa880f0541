/* libFuzzer harness: the handling-quality criteria reader on a buffer.
 * An accepted file has criteria with a source, known metrics and valid
 * boundaries; the Level of any point is 0 to 3, and of the boundaries'
 * own points and points between them too. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "jetpack/jetpack.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    char err[2048];
    struct jp_hq_criteria *cs = jp_hq_criteria_load_string(text, "fuzz.ini", err, sizeof err);
    free(text);
    if (!cs) {
        if (!err[0])
            abort(); /* refused without saying why */
        return 0;
    }
    for (int k = 0; k < cs->n; k++) {
        const struct jp_hq_criterion *c = &cs->c[k];
        if (!c->source[0] || !jp_hq_metric_name(c->x) || (c->form != JP_HQC_THRESHOLD && !jp_hq_metric_name(c->y)))
            abort();
        for (int b = 0; b < 2; b++)
            for (int i = 0; i < c->b[b].n; i++) {
                const double x = c->b[b].x[i], y = c->b[b].y[i];
                const double pts[4][2] = {{x, y}, {x * 1.5 + 1, y}, {x, y * 0.5 - 1},
                                          {0.5 * (x + c->b[!b].x[0]), 0.5 * (y + c->b[!b].y[0])}};
                for (int q = 0; q < 4; q++) {
                    const int l = jp_hq_level_at(c, pts[q][0], pts[q][1]);
                    if (l < 0 || l > 3)
                        abort();
                }
            }
        if (jp_hq_level_at(c, NAN, 0) != 0)
            abort();
    }
    jp_hq_criteria_free(cs);
    return 0;
}
