/* jp-lin --hq -o DIR's Bode files, NAME_bode.csv, .json, .png and .svg
 * (linfiles.h). */
#include "linfiles.h"

#include <stdlib.h>

#include "plot.h"
#include "cli.h"
#include "tables.h"
#include "outfile.h"

void linfiles_bode_style(const struct cli *c)
{
    char style[8400];
    plot_style_find(c, "--hq", "lin-bode.gp", style, sizeof style);
}

int linfiles_write_bode(const struct linfiles *a, const struct jp_envelope_point *P, int nw,
                        double w0, double w1)
{
    static const char *const cols[] = {
        "frequency_radps", "pitch_mag_dB", "pitch_phase_deg", "roll_mag_dB", "roll_phase_deg",
        "yaw_mag_dB", "yaw_phase_deg", "climb_rate_mag_dB", "climb_rate_phase_deg"};
    static const int text[9] = {0};
    double *w = malloc(sizeof(double) * (size_t)nw * 9);
    if (!w)
        cli_die(a->c, "out of memory");
    double *r = w + nw; /* 8 columns of nw */
    jp_freq_grid(w0, w1, nw, w);
    for (int q = 0; q < JP_HQ_NAXES; q++)
        if (jp_hq_response(&P->lin, q, w, nw, r + 2 * q * nw, r + (2 * q + 1) * nw))
            cli_die(a->c, "the frequency response failed");
    struct table *t = table_new(9, cols, text);
    for (int k = 0; k < nw; k++) {
        double v[9] = {w[k]};
        for (int q = 0; q < 8; q++)
            v[q + 1] = r[q * nw + k];
        table_row(t, v, NULL);
    }
    char label[64], csv[1400], path[1400];
    linfiles_label(a, P, label, sizeof label);
    struct out o;
    linfiles_path(a, csv, sizeof csv, label, "_bode.csv");
    table_print(t, FMT_CSV, out_open_path(&o, a->c, csv));
    if (out_commit(&o, a->c))
        exit(2);
    linfiles_path(a, path, sizeof path, label, "_bode.json");
    table_print(t, FMT_JSON, out_open_path(&o, a->c, path));
    if (out_commit(&o, a->c))
        exit(2);
    table_free(t);
    free(w);
    struct plot Pl;
    plot_begin(&Pl, a->c, "--hq");
    Pl.optional = 1; /* drawn when gnuplot is installed: no option asks for them */
    char img[2][1400], title[1600];
    for (int f = 0; f < 2; f++) {
        linfiles_path(a, img[f], sizeof img[f], label, f ? "_bode.svg" : "_bode.png");
        fprintf(Pl.fp, "out_%s = ", f ? "svg" : "png");
        plot_output(&Pl, img[f]);
        fputc('\n', Pl.fp);
    }
    fputs("bode_csv = ", Pl.fp);
    plot_path(Pl.fp, csv);
    fputc('\n', Pl.fp);
    snprintf(title, sizeof title, "jp-lin --hq: closed loop (%s controller), %s",
             a->controller, label);
    plot_var(&Pl, "title", title);
    plot_style(&Pl, "lin-bode.gp");
    return plot_run(&Pl) < 0 ? -1 : 0;
}
