/* jp-sim --plot; see simplot.h. */
#include "simplot.h"

#include <string.h>

#include "plot.h"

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
    FILE *pp = P.fp;
    fputs("set datafile separator ','\nset grid\nset key outside right\nset lmargin 12\nset rmargin 24\n", pp);
    char title[4400];
    snprintf(title, sizeof title, "jp-sim: %s, %s", aircraft, hist);
    char name[2][4200];
    for (int f = 0; f < 2; f++) {
        plot_name(name[f], sizeof name[f], hist, f ? "svg" : "png");
        fprintf(pp, "set terminal %s size 1000,%d font 'Sans,10'\nset termoption noenhanced\n"
                    "set output ", f ? "svg" : "pngcairo", 120 + 260 * nu);
        plot_output(&P, name[f]);
        fputs("\nset multiplot layout ", pp);
        fprintf(pp, "%d,1 title ", nu);
        plot_string(pp, title);
        fputc('\n', pp);
        for (int g = 0; g < nu; g++) {
            fprintf(pp, "set xlabel %s\nset ylabel ", g + 1 == nu ? "'Time [s]'" : "''");
            char yl[64];
            snprintf(yl, sizeof yl, "[%s]", units[g]);
            plot_string(pp, yl);
            fputs("\nplot ", pp);
            int first = 1;
            for (int k = 0; k < ns; k++) {
                if (strcmp(column_unit(list[k]), units[g]))
                    continue;
                fputs(first ? "" : ", ", pp);
                plot_path(pp, hist);
                fputs(" using 't_s':", pp);
                plot_string(pp, list[k]);
                fprintf(pp, " with lines lw 2 dt %d title ", 1 + k % 4);
                plot_string(pp, list[k]);
                first = 0;
            }
            fputc('\n', pp);
        }
        fputs("unset multiplot\nunset output\n", pp);
    }
    return plot_run(&P) == 0 ? 0 : -1;
}
