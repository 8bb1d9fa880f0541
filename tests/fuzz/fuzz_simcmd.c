/* libFuzzer harness: jp-sim's command-file reader on a buffer, for both
 * controllers.  Accepted commands are finite and times increase. */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "../../apps/common/simcmd.h"
#include "fuzzcheck.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    for (int mode = JP_CTL_RATE; mode <= JP_CTL_ATTITUDE; mode++) {
        FILE *fp = fmemopen((void *)data, size, "r");
        if (!fp)
            return 0;
        struct series s;
        char err[512];
        const int st = simcmd_parse(fp, "fuzz.csv", mode, &s, err, sizeof err);
        fclose(fp);
        if (st == 0)
            for (int k = 0; k < s.n; k++) {
                if (!isfinite(s.t[k]) || (k > 0 && !(s.t[k] > s.t[k - 1])))
                    abort();
                for (int a = 0; a < AX_N; a++)
                    if (s.has[a] && !isfinite(s.v[a][k]))
                        abort();
            }
        simcmd_free(&s);
    }
    return 0;
}
