/* libFuzzer harness: the A:B:STEP and v1,v2,... specs of the apps.  An
 * accepted spec gives finite values, no two neighbours equal for a range,
 * and a list a digit in every field. */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "../../apps/common/args.h"
#include "../../apps/common/cli.h"
#include "fuzzcheck.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = fuzz_cstring(data, size);
    if (!buf)
        return 0;
    char err[256];
    double *v = NULL;
    int n = cli_parse_range(buf, &v, err, sizeof err);
    for (int k = 0; k < n; k++)
        if (!isfinite(v[k]) || (k > 0 && v[k] == v[k - 1]))
            abort();
    free(v);
    n = cli_parse_list(buf, &v, err, sizeof err);
    for (int k = 0; k < n; k++)
        if (!isfinite(v[k]))
            abort();
    free(v);
    /* an accepted list (no ':') has a digit in every comma-separated field:
     * a blank field is no value (one was taken, its number never written) */
    if (n > 0 && !strchr(buf, ':')) {
        int digit = 0;
        for (const char *p = buf;; p++) {
            if (*p == ',' || *p == '\0') {
                if (!digit)
                    abort();
                digit = 0;
                if (*p == '\0')
                    break;
            } else if (*p >= '0' && *p <= '9') {
                digit = 1;
            }
        }
    }
    free(buf);
    return 0;
}
