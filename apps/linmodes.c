/* jp-lin's modal table: its columns and a point's rows; see linmodes.h. */
#include "linmodes.h"

#include <stdio.h>

#include "cli.h"
#include "numfmt.h"

static const char *const mode_cols[] = {
    "airspeed_mps", "pitch_down_deg", "mode", "kind", "track", "re_1ps", "im_radps", "damping",
    "wn_radps", "wd_radps", "period_s", "tau_s", "t_half_s", "t_double_s", "err_1ps", "dominant"};
static const int mode_text[] = {0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};

struct table *linmodes_table(void)
{
    return table_new(NMODE_COLS, mode_cols, mode_text);
}

void linmodes_rows(struct table *t, const struct jp_envelope_point *P, double V, double pd)
{
    for (int k = 0; k < P->modes.n_modes; k++) {
        const struct jp_mode *md = &P->modes.mode[k];
        /* "u(0.87) w(0.12)", cut where it fills dom (cli_join cuts as
         * snprintf does and returns the uncut length) */
        char dom[96] = "";
        size_t used = 0;
        for (int q = 0; q < md->n_dominant && used < sizeof dom; q++) {
            const double part = md->participation[md->dominant[q]];
            char num[NUMFMT_MAX];
            if (numfmt_f(num, part, 2) < 0)
                snprintf(num, sizeof num, "%.2f", part);
            used += (size_t)cli_join(dom + used, sizeof dom - used, q ? " " : "",
                                     P->modes.label[md->dominant[q]], "(");
            if (used < sizeof dom)
                used += (size_t)cli_join(dom + used, sizeof dom - used, num, ")", "");
        }
        const double v[NMODE_COLS] = {V, pd, 0, 0, md->id, md->re, md->im, md->d.damping,
                                      md->d.wn, md->d.wd, md->d.period, md->d.tau,
                                      md->d.t_half, md->d.t_double, md->err, 0};
        const char *tx[NMODE_COLS] = {NULL, NULL, md->name, jp_mode_kind(md->re, md->im),
                                      NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL,
                                      NULL, NULL, NULL, dom};
        table_row(t, v, tx);
    }
}
