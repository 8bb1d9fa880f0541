/* libFuzzer harness: jp-eval's stdin line of 17 numbers (13 states, 4
 * controls), then f at that point on p11. */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "../../apps/common/args.h"
#include "../../apps/common/cli.h"
#include "fuzzcheck.h"

static struct jp_model *model;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!model) {
        struct jp_params p;
        if (jp_aircraft_load(JP_FUZZ_P11, NULL, 0, &p, NULL, 0) != JP_OK)
            abort();
        model = jp_model_new(&p, NULL, 0);
    }
    char *buf = fuzz_cstring(data, size);
    if (!buf)
        return 0;
    double v[17];
    int bad = 0;
    if (cli_parse_fields(buf, v, 17, &bad) == 17)
        fuzz_check_f(model, v, v + JP_NX);
    free(buf);
    return 0;
}
