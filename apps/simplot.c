/* jp-sim --plot; see simplot.h. */
#include "simplot.h"

#include <string.h>

#include "plot.h"
#include "outfile.h"

/* The plot file beside the history: NAME.png from NAME.csv (or NAME). */
static void plot_name(char *out, size_t n, const char *hist, const char *ext)
{
    const char *slash = strrchr(hist, '/');
    const char *dot = strrchr(hist, '.');
    const size_t l = dot && (!slash || dot > slash) ? (size_t)(dot - hist) : strlen(hist);
    snprintf(out, n, "%.*s.%s", (int)l, hist, ext);
}

/* The unit of a history column from its suffix ("theta_deg": "deg"). */
static const char *column_unit(const char *col)
{
    static const char *const map[][2] = {
        {"_degps", "deg/s"}, {"_deg", "deg"}, {"_mps", "m/s"}, {"_radps", "rad/s"},
        {"_N", "N"}, {"_W", "W"}, {"_m", "m"}, {"_s", "s"}, {"throttle", "-"}};
    for (size_t k = 0; k < sizeof map / sizeof map[0]; k++) {
        const size_t lc = strlen(col), ls = strlen(map[k][0]);
        if (lc >= ls && !strcmp(col + lc - ls, map[k][0]))
            return map[k][1];
    }
    return "-";
}

void simplot_check(const struct cli *c, const char *hist)
{
    plot_source(c, "--plot", hist);
    char style[8400]; /* the figure's style there before the run */
    plot_style_find(c, "--plot", "sim-history.gp", style, sizeof style);
    char img[4200];
    for (int f = 0; f < 2; f++) {
        plot_name(img, sizeof img, hist, f ? "svg" : "png");
        if (!strcmp(img, hist))
            cli_die(c, "--plot: -o %s would be replaced by its own plot: name the history "
                       "NAME.csv (the plots are NAME.png and NAME.svg)", hist);
    }
}

void simplot_columns(const struct cli *c, const char *sigs, const char *const *cols, int ncols)
{
    const char *q = sigs;
    for (;;) {
        const char *e = strchr(q, ',');
        const size_t l = e ? (size_t)(e - q) : strlen(q);
        int found = 0;
        for (int k = 0; k < ncols; k++)
            found |= strlen(cols[k]) == l && !strncmp(cols[k], q, l);
        if (!found)
            cli_die(c, "--plot: no column '%.*s' in the history (columns: t_s, u_mps, ..., "
                       "see the CSV header)", (int)l, q);
        if (!e)
            break;
        q = e + 1;
    }
}

/* Draws the columns of sigs (comma-separated, already checked) against
 * time into NAME.png and NAME.svg: one panel per unit, each with its unit
 * on the axis, every path and label passed exactly (plot.h); 0, or -1
 * when the plots are not written (said on stderr). */
int simplot_history(const struct cli *c, const char *aircraft, const char *hist, const char *sigs)
{
    char list[64][128];
    int ns = 0;
    for (const char *q = sigs; ns < 64;) {
        const char *e = strchr(q, ',');
        snprintf(list[ns++], sizeof list[0], "%.*s", (int)(e ? (size_t)(e - q) : strlen(q)), q);
        if (!e)
            break;
        q = e + 1;
    }
    const char *units[64];
    int nu = 0;
    for (int k = 0; k < ns; k++) {
        const char *u = column_unit(list[k]);
        int seen = 0;
        for (int g = 0; g < nu; g++)
            seen |= !strcmp(units[g], u);
        if (!seen)
            units[nu++] = u;
    }
    struct plot P;
    plot_begin(&P, c, "--plot");
    char name[2][4200];
    for (int f = 0; f < 2; f++) {
        plot_name(name[f], sizeof name[f], hist, f ? "svg" : "png");
        fprintf(P.fp, "out_%s = ", f ? "svg" : "png");
        plot_output(&P, name[f]);
        fputc('\n', P.fp);
    }
    fputs("history = ", P.fp);
    plot_path(P.fp, hist);
    fputc('\n', P.fp);
    char title[4400], v[64];
    snprintf(title, sizeof title, "jp-sim: %s, %s", aircraft, hist);
    plot_var(&P, "title", title);
    plot_num(&P, "n_signals", ns);
    for (int k = 0; k < ns; k++) {
        snprintf(v, sizeof v, "signal_%d", k + 1);
        plot_var(&P, v, list[k]);
    }
    plot_num(&P, "n_panels", nu);
    for (int g = 0; g < nu; g++) {
        char yl[64], ks[64 * 4] = "";
        snprintf(v, sizeof v, "panel_unit_%d", g + 1);
        snprintf(yl, sizeof yl, "[%s]", units[g]);
        plot_var(&P, v, yl);
        for (int k = 0; k < ns; k++) /* the panel's columns by number */
            if (!strcmp(column_unit(list[k]), units[g]))
                snprintf(ks + strlen(ks), sizeof ks - strlen(ks), "%s%d", ks[0] ? " " : "", k + 1);
        snprintf(v, sizeof v, "panel_signals_%d", g + 1);
        plot_var(&P, v, ks);
    }
    plot_style(&P, "sim-history.gp");
    return plot_run(&P) == 0 ? 0 : -1;
}
