/* libFuzzer harness: the data files' CSV reader (apps/common/datafile.h)
 * on a buffer.  What it returns holds what the header promises: at most
 * cap fields, a header's names each once, every row as many fields as the
 * header, no field holding a line break or a NUL, and no more bytes in the
 * fields than the line had. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../apps/common/datafile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *fp = fmemopen((void *)data, size, "r");
    if (!fp)
        return 0;
    struct df_csv t;
    char err[512];
    if (df_csv_init(&t, fp, "fuzz.csv", 6, err, sizeof err) != 0) {
        fclose(fp);
        return 0;
    }
    int got, rows = 0;
    while ((got = df_csv_next(&t, err, sizeof err)) > 0) {
        if (t.nf < 1 || t.nf > t.cap || (got == 2) != (rows == 0) || t.nhead < 1)
            abort();
        if (got == 1 && t.nf != t.nhead)
            abort();
        size_t bytes = 0;
        for (int k = 0; k < t.nf; k++) {
            bytes += strlen(t.f[k]);
            if (strchr(t.f[k], '\n'))
                abort();
            for (int j = k + 1; j < t.nf && got == 2; j++)
                if (!strcmp(t.f[k], t.f[j]) || strcmp(t.f[k], t.head[k]))
                    abort();
        }
        if (bytes > t.rd.len || t.rd.len > DF_LINE_MAX)
            abort();
        rows++;
    }
    if (got < 0 && strncmp(err, "fuzz.csv:", 9) != 0)
        abort();
    df_csv_close(&t);
    return 0;
}
