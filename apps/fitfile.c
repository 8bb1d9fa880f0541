/* jp-fit's -o: the fitted aircraft file; see fitfile.h. */
#include "fitfile.h"
#include "cli.h"
#include "outfile.h"
#include "tables.h"
#include "numfmt.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


/* whether the parameter name is the key of section sec, key key, or one of
 * its components or elements ("duct.position" for "duct.position.z") */
static int names_key(const char *name, const char *sec, const char *key)
{
    const size_t ls = strlen(sec), lk = strlen(key);
    return !strncmp(name, sec, ls) && name[ls] == '.' && !strncmp(name + ls + 1, key, lk)
           && (name[ls + 1 + lk] == '\0' || name[ls + 1 + lk] == '.');
}

/* The parameter names of a key's values: "sec.key" for one value, else
 * "sec.key.x|y|z" for a vector, "sec.key.N" for a list.  Returns 0 if the
 * n values of the line are not parameters by those names. */
static int value_name(const struct jp_params *q, const char *sec, const char *key, int n, int i,
                      char *out, size_t nout)
{
    double v;
    if (n == 1) {
        snprintf(out, nout, "%s.%s", sec, key);
        if (jp_params_get(q, out, &v) == JP_OK)
            return 1;
    }
    if (n == 3) {
        snprintf(out, nout, "%s.%s.%c", sec, key, 'x' + i);
        if (jp_params_get(q, out, &v) == JP_OK)
            return 1;
    }
    snprintf(out, nout, "%s.%s.%d", sec, key, i);
    return jp_params_get(q, out, &v) == JP_OK;
}

/* The fitted aircraft: the input file with every key that a --set or a
 * --free names rewritten from the fitted parameters q (the overrides and
 * the estimates, numbers that read back exactly), each estimate under a
 * comment with its standard error and status.  The text is read back and
 * compared with q parameter by parameter before it is written: a key the
 * file does not hold (or any other difference) is an error, never a file
 * that describes another aircraft. */
static void write_fitted(const struct cli *c, const struct jp_params *q,
                         const struct jp_fit_param *p, int np, const struct jp_fit_result *R,
                         const char *data_path)
{
    FILE *in = fopen(c->aircraft_path, "r");
    if (!in)
        cli_die(c, "-o: reading %s: %s", c->aircraft_path, strerror(errno));
    char *text = NULL;
    size_t ntext = 0;
    FILE *fp = open_memstream(&text, &ntext);
    if (!fp)
        cli_die(c, "-o: out of memory");
    char *line = NULL, sec[128] = "";
    size_t cap = 0;
    while (getline(&line, &cap, in) > 0) {
        char *t = line;
        while (*t == ' ' || *t == '\t')
            t++;
        if (*t == '[') {
            snprintf(sec, sizeof sec, "%.*s", (int)strcspn(t + 1, "]"), t + 1);
            fputs(line, fp);
            continue;
        }
        char key[128];
        const size_t lk = strcspn(t, " \t=");
        char *eq = strchr(t, '=');
        if (!sec[0] || !eq || *t == ';' || *t == '#' || lk == 0 || lk >= sizeof key) {
            fputs(line, fp);
            continue;
        }
        snprintf(key, sizeof key, "%.*s", (int)lk, t);
        int touched = 0;
        for (int k = 0; k < np; k++)
            touched |= names_key(p[k].name, sec, key);
        for (int k = 0; k < c->nsets; k++) {
            char nm[256];
            snprintf(nm, sizeof nm, "%.*s", (int)strcspn(c->sets[k], "="), c->sets[k]);
            touched |= names_key(nm, sec, key);
        }
        if (!touched) {
            fputs(line, fp);
            continue;
        }
        /* the count of values on the line, and its comment (without the
         * line break) */
        line[strcspn(line, "\r\n")] = '\0';
        const char *comment = strchr(eq, ';');
        int nv = 1;
        for (const char *s = eq + 1; *s && s != comment; s++)
            nv += *s == ',';
        for (int k = 0; k < np; k++)
            if (names_key(p[k].name, sec, key))
                fprintf(fp, "; fitted by jp-fit: %s = %.10g +- %.3g (1 sigma, %s) from %s\n",
                        p[k].name, R->estimate[k], R->std_error[k],
                        jp_fit_param_status_name(R->param_status[k]), data_path);
        fprintf(fp, "%s = ", key);
        for (int i = 0; i < nv; i++) {
            char nm[256];
            double v;
            if (!value_name(q, sec, key, nv, i, nm, sizeof nm) || jp_params_get(q, nm, &v) != JP_OK)
                cli_die(c, "-o: %s: [%s] %s: its %d values are not parameters jp-fit can write",
                        c->aircraft_path, sec, key, nv);
            fputs(i ? ", " : "", fp);
            cli_csv_number(fp, v);
        }
        fprintf(fp, "%s%s\n", comment ? " " : "", comment ? comment : "");
    }
    free(line);
    fclose(in);
    if (fclose(fp) != 0)
        cli_die(c, "-o: out of memory");
    /* read back: the same aircraft, every parameter */
    FILE *back = fmemopen(text, ntext, "r");
    struct jp_params r;
    char err[512];
    if (!back || jp_aircraft_load_stream(back, c->output, NULL, 0, &r, err, sizeof err) != JP_OK)
        cli_die(c, "-o: the fitted aircraft file would not load: %s", back ? err : "out of memory");
    fclose(back);
    const char *names[2048];
    static char nbuf[65536];
    const int nn = jp_params_names(q, names, 2048, nbuf, sizeof nbuf);
    for (int i = 0; i < nn && i < 2048; i++) {
        double a = NAN, b = NAN; /* (a name q lacks, or r: NaN in the message) */
        if (jp_params_get(q, names[i], &a) != JP_OK || jp_params_get(&r, names[i], &b) != JP_OK
            || !(a == b || (isnan(a) && isnan(b))))
            cli_die(c, "-o: the fitted aircraft file would give %s = %.17g instead of %.17g (a "
                       "key the file %s does not hold cannot be written): not written",
                    names[i], b, a, c->aircraft_path);
    }
    struct out o;
    FILE *of = out_open(&o, c);
    fwrite(text, 1, ntext, of);
    free(text);
    if (out_commit(&o, c))
        exit(2);
}

void fit_write_aircraft(const struct cli *c, const struct jp_params *base,
                        const struct jp_fit_param *p, int np, const struct jp_fit_result *R,
                        const char *trim_path, const char *flight_path)
{
    char src[2200];
    snprintf(src, sizeof src, "%s%s%s", trim_path ? trim_path : "",
             trim_path && flight_path ? " and " : "", flight_path ? flight_path : "");
    /* a comment line of the file: no control byte of a name may end it */
    for (char *s = src; *s; s++)
        if ((unsigned char)*s < 0x20 || *s == 0x7f)
            *s = '?';
    struct jp_params fitted = *base;
    for (int k = 0; k < np; k++) {
        char err[256];
        if (jp_params_set(&fitted, p[k].name, R->estimate[k], err, sizeof err) != JP_OK)
            cli_die(c, "-o: %s", err);
    }
    write_fitted(c, &fitted, p, np, R, src);
}
