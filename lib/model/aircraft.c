/* Aircraft files: INI read with inih, every key checked against the
 * parameter table (params.c), then the whole set validated.  Each problem
 * becomes one line "FILE:LINE: [section] key: expected ..., got ...". */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ini.h>

#include "jetpack/aircraft.h"
#include "jetpack/params.h"
#include "loader.h"
#include "params_table.h"

#ifndef JP_AIRCRAFT_SRC_DIR
#define JP_AIRCRAFT_SRC_DIR ""
#endif
#ifndef JP_AIRCRAFT_INSTALL_DIR
#define JP_AIRCRAFT_INSTALL_DIR ""
#endif
#ifndef JP_AIRCRAFT_REL_DIR
#define JP_AIRCRAFT_REL_DIR ""
#endif
#ifndef JP_BUILD_ROOT
#define JP_BUILD_ROOT ""
#endif

#define DEG (M_PI / 180.0)

void jp_loader_report(struct jp_loader *L, const char *src, int line, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    L->nerr++;
    if (!L->err || L->errused + 1 >= L->errlen)
        return;
    int w;
    if (line > 0)
        w = snprintf(L->err + L->errused, L->errlen - L->errused, "%s%s:%d: %s",
                     L->errused ? "\n" : "", src, line, msg);
    else
        w = snprintf(L->err + L->errused, L->errlen - L->errused, "%s%s: %s",
                     L->errused ? "\n" : "", src, msg);
    if (w > 0)
        L->errused += (size_t)w < L->errlen - L->errused ? (size_t)w : L->errlen - L->errused - 1;
}

static int known_section(const char *s)
{
    for (int i = 0; i < jp_psections_n; i++)
        if (strcmp(jp_psections[i], s) == 0)
            return 1;
    return 0;
}

void jp_loader_list_add(char *out, size_t n, const char *fmt, ...)
{
    const size_t used = strlen(out);
    if (used + 1 >= n)
        return; /* full: the list is cut there */
    if (used)
        snprintf(out + used, n - used, ", ");
    const size_t u2 = strlen(out);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out + u2, n - u2, fmt, ap);
    va_end(ap);
}

static void list_sections(char *out, size_t n)
{
    out[0] = '\0';
    for (int i = 0; i < jp_psections_n; i++)
        jp_loader_list_add(out, n, "[%s]", jp_psections[i]);
}

static void list_keys(const char *section, char *out, size_t n)
{
    out[0] = '\0';
    for (int i = 0; i < jp_ptable_n; i++)
        if (!strcmp(jp_ptable[i].section, section))
            jp_loader_list_add(out, n, "%s", jp_ptable[i].key);
}

/* The section header of a line: records it (name and line) and reports
 * text after its ']' (whether the section is known depends on the form:
 * checked once the whole file is read). */
static void section_header(struct jp_loader *L, const char *t)
{
    const char *e = strchr(t, ']');
    if (!e)
        return;
    if (L->n_sec >= JP_LOADER_MAX_SECTIONS) {
        jp_loader_report(L, L->file, L->cur_line, "more than %d sections (expected at most %d)",
                         JP_LOADER_MAX_SECTIONS, JP_LOADER_MAX_SECTIONS);
        return;
    }
    const char *after = e + 1;
    while (*after == ' ' || *after == '\t' || *after == '\r' || *after == '\n')
        after++;
    if (*after && *after != ';' && *after != '#')
        jp_loader_report(L, L->file, L->cur_line,
               "text after the section header's ']': \"%.40s\" (expected nothing or a comment)",
               after);
    size_t l = (size_t)(e - t - 1);
    if (l >= sizeof L->sec_name[0])
        l = sizeof L->sec_name[0] - 1;
    memcpy(L->sec_name[L->n_sec], t + 1, l);
    L->sec_name[L->n_sec][l] = '\0';
    L->sec_line[L->n_sec] = L->cur_line;
    L->n_sec++;
}

/* The reader inih calls for each line (inih as packaged reads at most num
 * - 1 characters a call): reads whole lines, counts them and records
 * section headers, so that every message can name its line.  A comment
 * line of any length is accepted; a longer value line, a NUL byte, is an
 * error at its line (never split into two lines). */
static char *reader(char *str, int num, void *stream)
{
    struct jp_loader *L = stream;
    const ssize_t len = getline(&L->line_buf, &L->line_cap, L->fp);
    if (len < 0)
        return NULL;
    L->cur_line++;
    const char *s = L->line_buf;
    size_t body = (size_t)len;
    while (body > 0 && (s[body - 1] == '\n' || s[body - 1] == '\r'))
        body--;
    if (memchr(s, '\0', (size_t)len)) {
        jp_loader_report(L, L->file, L->cur_line, "the line contains a NUL byte (expected text)");
        L->rejected++;
        snprintf(str, (size_t)num, "\n");
        return str;
    }
    const char *t = s;
    while (*t == ' ' || *t == '\t')
        t++;
    /* a UTF-8 byte-order mark on the first line is inih's to skip */
    const char *u = t;
    if (L->cur_line == 1 && (unsigned char)u[0] == 0xEF && (unsigned char)u[1] == 0xBB
        && (unsigned char)u[2] == 0xBF)
        u += 3;
    if (*u == ';' || *u == '#') {
        snprintf(str, (size_t)num, ";\n"); /* a comment: its length does not matter */
        return str;
    }
    if (body + 2 > (size_t)num) {
        jp_loader_report(L, L->file, L->cur_line, "line is %zu characters long; at most %d", body,
               num - 2);
        L->rejected++;
        snprintf(str, (size_t)num, "\n");
        return str;
    }
    memcpy(str, s, body);
    str[body] = '\n';
    str[body + 1] = '\0';
    if (*u == '[')
        section_header(L, u);
    return str;
}

/* A decimal number only ([+-]digits[.digits][e[+-]digits]: the file
 * documents decimal SI values; no hex, inf or nan); a subnormal is a
 * number, an overflow is not.  0 on success, -1 for what is not a
 * decimal, -2 for a decimal that overflows. */
int jp_loader_decimal(const char *tok, double *v)
{
    const char *q = tok;
    if (*q == '+' || *q == '-')
        q++;
    int digits = 0;
    while (isdigit((unsigned char)*q)) {
        q++;
        digits++;
    }
    if (*q == '.')
        for (q++; isdigit((unsigned char)*q); q++)
            digits++;
    if (!digits)
        return -1;
    if (*q == 'e' || *q == 'E') {
        q++;
        if (*q == '+' || *q == '-')
            q++;
        if (!isdigit((unsigned char)*q))
            return -1;
        while (isdigit((unsigned char)*q))
            q++;
    }
    if (*q)
        return -1;
    errno = 0;
    *v = strtod(tok, NULL);
    return isfinite(*v) && !(errno == ERANGE && fabs(*v) > 1.0) ? 0 : -2;
}

/* Parses comma-separated numbers; returns the count or -1 (bad token in
 * *bad) or -2 (more than cap). */
int jp_loader_numbers(const char *value, double *out, int cap, char *bad, size_t badlen)
{
    int n = 0;
    const char *s = value;
    for (;;) {
        while (isspace((unsigned char)*s))
            s++;
        const char *start = s;
        while (*s && *s != ',')
            s++;
        const char *end = s;
        while (end > start && isspace((unsigned char)end[-1]))
            end--;
        /* a number's digits: any a decimal can have that a double tells
         * apart (a long one, 0.000...01, is read, not refused as "not a
         * number" as at 128 characters) */
        char tok[1024];
        size_t l = (size_t)(end - start);
        const int too_long = l >= sizeof tok;
        if (too_long)
            l = sizeof tok - 1;
        memcpy(tok, start, l);
        tok[l] = '\0';
        double v;
        if (l == 0 || too_long || jp_loader_decimal(tok, &v) != 0) {
            snprintf(bad, badlen, "%.100s%s", tok,
                     too_long ? "... (longer than 1,023 characters)" : l > 100 ? "..." : "");
            return -1;
        }
        if (n >= cap)
            return -2;
        out[n++] = v;
        if (*s != ',')
            break;
        s++;
    }
    return n;
}

/* a row's unit in a message: "true or false" for a boolean, "text" for text */
static const char *kind_unit(const struct jp_pdesc *d)
{
    return d->kind == JP_K_BOOL ? "true or false" : d->unit[0] ? d->unit : "text";
}

int jp_loader_bool(const char *value)
{
    if (!strcmp(value, "true") || !strcmp(value, "yes") || !strcmp(value, "on")
        || !strcmp(value, "1"))
        return 1;
    if (!strcmp(value, "false") || !strcmp(value, "no") || !strcmp(value, "off")
        || !strcmp(value, "0"))
        return 0;
    return -1;
}

int jp_loader_values(struct jp_loader *L, const char *src, int line, const char *label,
                     int kind, const char *unit, const char *value, double *v)
{
    char bad[128];
    int n;
    switch (kind) {
    case JP_K_NUM:
    case JP_K_DEG:
        if (jp_loader_numbers(value, v, 1, bad, sizeof bad) != 1) {
            jp_loader_report(L, src, line, "%s: expected one number (%s), got \"%s\"", label, unit,
                             value);
            return -1;
        }
        return 1;
    case JP_K_BOOL: {
        const int b = jp_loader_bool(value);
        if (b < 0) {
            jp_loader_report(L, src, line, "%s: expected true or false, got \"%s\"", label, value);
            return -1;
        }
        v[0] = b;
        return 1;
    }
    case JP_K_VEC:
    case JP_K_POINTS:
    case JP_K_TILT: {
        const int want = kind == JP_K_TILT ? 2 : 3;
        const char *comps = kind == JP_K_TILT ? "forward, right" : "x, y, z";
        n = jp_loader_numbers(value, v, want, bad, sizeof bad);
        if (n == -1) {
            jp_loader_report(L, src, line, "%s: expected %d comma-separated numbers (%s in %s), "
                             "got \"%s\" in \"%s\"", label, want, comps, unit, bad, value);
            return -1;
        }
        if (n != want) {
            char got[32];
            snprintf(got, sizeof got, n == -2 ? "more than %d" : "%d", n == -2 ? want : n);
            jp_loader_report(L, src, line, "%s: expected %d comma-separated numbers (%s in %s), "
                             "got %s", label, want, comps, unit, got);
            return -1;
        }
        return want;
    }
    case JP_K_LIST:
    case JP_K_LIST_DEG:
        n = jp_loader_numbers(value, v, JP_MAX_TABLE, bad, sizeof bad);
        if (n == -1) {
            jp_loader_report(L, src, line, "%s: expected comma-separated numbers (%s), got \"%s\"",
                             label, unit, bad);
            return -1;
        }
        if (n == -2) {
            jp_loader_report(L, src, line, "%s: expected at most %d values", label, JP_MAX_TABLE);
            return -1;
        }
        return n;
    default:
        return -1;
    }
}

/* Stores one key's value; src and line name it in messages. */
static void set_value(struct jp_loader *L, const char *src, int line, int row, const char *value)
{
    const struct jp_pdesc *d = &jp_ptable[row];
    struct jp_params *p = &L->p;
    double v[JP_MAX_TABLE + 1];
    int n;
    const int from_file = src == L->file;
    char label[128];
    snprintf(label, sizeof label, "[%s] %s", d->section, d->key);
    if (from_file && L->line[row] && d->kind != JP_K_POINTS) {
        jp_loader_report(L, src, line, "[%s] %s: duplicate key (first given on line %d)", d->section,
               d->key, L->line[row]);
        return;
    }
    /* seen, even if its value is bad: one error, not also "missing" */
    if (!L->line[row] || !from_file || d->kind != JP_K_POINTS) {
        L->src[row] = src;
        L->line[row] = line;
    }
    switch (d->kind) {
    case JP_K_STR:
        if (strlen(value) >= sizeof p->name) {
            jp_loader_report(L, src, line, "[%s] %s: expected at most %zu characters", d->section, d->key,
                   sizeof p->name - 1);
            return;
        }
        snprintf(p->name, sizeof p->name, "%s", value);
        break;
    case JP_K_NUM:
    case JP_K_DEG:
        if (jp_loader_values(L, src, line, label, d->kind, d->unit, value, v) < 0)
            return;
        *jp_pfield(p, d) = d->kind == JP_K_DEG ? v[0] * DEG : v[0];
        break;
    case JP_K_BOOL:
        if (jp_loader_values(L, src, line, label, d->kind, d->unit, value, v) < 0)
            return;
        *(int *)((char *)p + d->offset) = v[0] != 0.0;
        break;
    case JP_K_VEC:
    case JP_K_POINTS:
        if (jp_loader_values(L, src, line, label, d->kind, d->unit, value, v) < 0)
            return;
        if (d->kind == JP_K_VEC) {
            memcpy(jp_pfield(p, d), v, 3 * sizeof v[0]);
        } else {
            if (!from_file && !L->points_reset) {
                p->n_gear = 0;
                L->points_reset = 1;
            }
            if (p->n_gear >= JP_MAX_GEAR) {
                jp_loader_report(L, src, line, "%s: expected at most %d contact points", label,
                                 JP_MAX_GEAR);
                return;
            }
            memcpy(p->gear_point[p->n_gear++], v, 3 * sizeof v[0]);
        }
        break;
    case JP_K_LIST:
    case JP_K_LIST_DEG:
        n = jp_loader_values(L, src, line, label, d->kind, d->unit, value, v);
        if (n < 0)
            return;
        for (int i = 0; i < n; i++)
            jp_pfield(p, d)[i] = d->kind == JP_K_LIST_DEG ? v[i] * DEG : v[i];
        L->n_list[row] = n;
        break;
    default:
        break;
    }
}

/* A key of a twin-form or common section (the parameter table's rows). */
void jp_loader_entry(struct jp_loader *L, const char *src, int line, const char *section,
                     const char *name, const char *value)
{
    const int row = jp_pdesc_find(section, name);
    if (row < 0) {
        char keys[512];
        list_keys(section, keys, sizeof keys);
        jp_loader_report(L, src, line, "[%s] %s: unknown key: expected one of %s", section,
                         name, keys);
        return;
    }
    set_value(L, src, line, row, value);
}

/* inih's callback: every entry is kept, to be read once the form is known. */
static int handler(void *user, const char *section, const char *name, const char *value)
{
    struct jp_loader *L = user;
    if (!section[0]) {
        jp_loader_report(L, L->file, L->cur_line, "%s: key before any [section]", name);
        return 1;
    }
    if (L->n_ent == L->cap_ent) {
        const int cap = L->cap_ent ? 2 * L->cap_ent : 64;
        struct jp_entry *e = realloc(L->ent, sizeof *e * (size_t)cap);
        if (!e)
            return 0;
        L->ent = e;
        L->cap_ent = cap;
    }
    struct jp_entry *e = &L->ent[L->n_ent];
    e->sec = L->n_sec > 0 && !strcmp(L->sec_name[L->n_sec - 1], section) ? L->n_sec - 1 : -1;
    if (e->sec < 0)
        return 1; /* a section past the limit: reported at its header */
    snprintf(e->key, sizeof e->key, "%s", name);
    e->value = strdup(value);
    if (!e->value)
        return 0;
    e->line = L->cur_line;
    L->n_ent++;
    return 1;
}

/* The twin form: every section known, every entry a row of the table. */
static void twin_read(struct jp_loader *L)
{
    for (int s = 0; s < L->n_sec; s++) {
        if (known_section(L->sec_name[s]))
            continue;
        char secs[512];
        list_sections(secs, sizeof secs);
        if (!strncmp(L->sec_name[s], "vane.", 5))
            jp_loader_report(L, L->file, L->sec_line[s],
                             "unknown section [%s]: the twin form's vanes are [vane.roll], "
                             "[vane.pitch] and [vane.yaw] (any other [vane.NAME] belongs to an "
                             "explicit layout, which has [duct.NAME] sections)",
                             L->sec_name[s]);
        else
            jp_loader_report(L, L->file, L->sec_line[s],
                             "unknown section [%s]: expected one of %s, or an explicit layout's "
                             "[duct.NAME], [engine.NAME], [vane.NAME], [controls], [mixer]",
                             L->sec_name[s], secs);
    }
    for (int i = 0; i < L->n_ent; i++) {
        const struct jp_entry *e = &L->ent[i];
        if (known_section(L->sec_name[e->sec]))
            jp_loader_entry(L, L->file, e->line, L->sec_name[e->sec], e->key, e->value);
    }
}

/* Whether the file's sections make it an explicit layout. */
static void decide_form(struct jp_loader *L)
{
    for (int s = 0; s < L->n_sec && !L->explicit_form; s++) {
        const char *n = L->sec_name[s];
        if ((!strncmp(n, "duct.", 5) && n[5]) || (!strncmp(n, "engine.", 7) && n[7])
            || !strcmp(n, "controls") || !strcmp(n, "mixer")) {
            L->explicit_form = 1;
            L->explicit_line = L->sec_line[s];
        }
    }
}

/* "section.key=value" from the command line. */
static void apply_set(struct jp_loader *L, const char *src, const char *arg)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg) {
        jp_loader_report(L, src, 0, "\"%s\": expected section.key=value", arg);
        return;
    }
    char name[256];
    size_t l = (size_t)(eq - arg);
    if (l >= sizeof name)
        l = sizeof name - 1;
    memcpy(name, arg, l);
    name[l] = '\0';
    const char *value = eq + 1;
    if (L->explicit_form && jp_layout_set(L, src, name, value))
        return;
    /* a whole key: the same parsing as a file line */
    for (int i = 0; i < jp_ptable_n; i++) {
        const struct jp_pdesc *d = &jp_ptable[i];
        if (L->explicit_form && jp_pdesc_twin_only(d))
            continue; /* [vanes] too: its table was copied to the vanes as the file was read */
        const size_t ls = strlen(d->section);
        if (strncmp(name, d->section, ls) == 0 && name[ls] == '.'
            && strcmp(name + ls + 1, d->key) == 0) {
            set_value(L, src, 0, i, value);
            return;
        }
    }
    /* a component or element by its parameter name */
    double v = 0.0;
    const int bad_number = jp_loader_decimal(value, &v) != 0;
    double probe;
    if (jp_params_get(&L->p, name, &probe) == JP_OK) {
        if (bad_number) {
            jp_loader_report(L, src, 0, "%s: expected a number, got \"%s\"", name, value);
            return;
        }
        char msg[256];
        if (jp_params_set(&L->p, name, v, msg, sizeof msg) != JP_OK)
            jp_loader_report(L, src, 0, "%s", msg);
        return;
    }
    /* a twin-form key given to an explicit layout */
    for (int i = 0; L->explicit_form && i < jp_ptable_n; i++) {
        const struct jp_pdesc *d = &jp_ptable[i];
        const size_t ls = strlen(d->section), lk = strlen(d->key);
        if (jp_pdesc_twin_only(d) && !strncmp(name, d->section, ls) && name[ls] == '.'
            && !strncmp(name + ls + 1, d->key, lk)
            && (name[ls + 1 + lk] == '\0' || name[ls + 1 + lk] == '.')) {
            jp_loader_report(L, src, 0, "%s: a key of the twin form; this aircraft is an explicit "
                             "layout: set its own keys (vane.NAME.cl, duct.NAME.position.z, "
                             "engine.NAME.power_max; jp-eval --list names them)", name);
            return;
        }
    }
    char near[256];
    jp_params_suggest(&L->p, name, near, sizeof near);
    jp_loader_report(L, src, 0, "%s: unknown key; closest valid names: %s", name, near);
}

int jp_aircraft_load(const char *path, const char *const *sets, int nsets,
                     struct jp_params *out, char *err, size_t errlen)
{
    if (err && errlen)
        err[0] = '\0';
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        if (err)
            snprintf(err, errlen, "%s: is a directory (expected an aircraft file)", path);
        return JP_ENOTFOUND;
    }
    FILE *fp = fopen(path, "r");
    if (!fp) {
        if (err)
            snprintf(err, errlen, "%s: cannot open the aircraft file: %s", path, strerror(errno));
        return JP_ENOTFOUND;
    }
    const int st2 = jp_aircraft_load_stream(fp, path, sets, nsets, out, err, errlen);
    fclose(fp);
    return st2;
}

int jp_aircraft_load_stream(FILE *fp, const char *path, const char *const *sets, int nsets,
                            struct jp_params *out, char *err, size_t errlen)
{
    struct jp_loader *L = calloc(1, sizeof *L);
    if (!L) {
        if (err && errlen)
            snprintf(err, errlen, "%s: out of memory reading the file", path ? path : "the aircraft");
        return JP_ENOMEM;
    }
    L->file = path;
    L->err = err;
    L->errlen = errlen;
    if (err && errlen)
        err[0] = '\0';
    L->fp = fp;
    const int rc = ini_parse_stream(reader, L, handler, L);
    if (ferror(L->fp))
        jp_loader_report(L, path, 0, "read error: %s", strerror(errno));
    free(L->line_buf);
    if (rc > 0 && L->nerr == 0)
        jp_loader_report(L, path, rc, "syntax error: expected \"key = value\", \"[section]\" or a comment");
    if (rc < 0) {
        jp_loader_report(L, path, 0, "out of memory reading the file");
    }
    decide_form(L);
    if (L->explicit_form)
        jp_layout_read(L);
    else
        twin_read(L);

    /* the table's length as read, so that a list element can be set by name */
    L->p.n_table = L->n_list[jp_pdesc_find("vanes", "deflection")];
    /* every override, in order (their names outlive this loop: messages
     * after validation name them) */
    char (*srcbuf)[24] = nsets > 0 ? calloc((size_t)nsets, sizeof *srcbuf) : NULL;
    if (nsets > 0 && !srcbuf) {
        for (int i = 0; i < L->n_ent; i++)
            free(L->ent[i].value);
        free(L->ent);
        free(L);
        if (err && errlen)
            snprintf(err, errlen, "%s: out of memory for the --set overrides",
                     path ? path : "the aircraft");
        return JP_ENOMEM;
    }
    for (int i = 0; i < nsets; i++) {
        snprintf(srcbuf[i], sizeof srcbuf[i], "--set %d", i + 1);
        apply_set(L, srcbuf[i], sets[i]);
    }

    /* missing keys (not after a line that could not be read: it probably
     * held the key, and one error is enough) */
    for (int i = 0; i < jp_ptable_n && !L->rejected; i++) {
        if (L->line[i] || L->src[i])
            continue;
        const struct jp_pdesc *d = &jp_ptable[i];
        if (L->explicit_form && jp_pdesc_twin_only(d))
            continue; /* the layout's own keys were checked by jp_layout_read */
        int sl = 0;
        for (int s = 0; s < L->n_sec; s++)
            if (strcmp(L->sec_name[s], d->section) == 0)
                sl = L->sec_line[s];
        if (sl)
            jp_loader_report(L, path, sl, "[%s] %s: missing key (expected the %s, %s)", d->section, d->key,
                   d->what, kind_unit(d));
        else
            jp_loader_report(L, path, 0, "[%s] %s: missing key, and no [%s] section (expected the %s, %s)",
                   d->section, d->key, d->section, d->what, kind_unit(d));
    }

    if (L->nerr == 0 && !L->explicit_form) {
        /* table lengths */
        const int rd = jp_pdesc_find("vanes", "deflection");
        const int rl = jp_pdesc_find("vanes", "cl");
        const int rc2 = jp_pdesc_find("vanes", "cd");
        L->p.n_table = L->n_list[rd];
        const int rows[2] = {rl, rc2};
        for (int k = 0; k < 2; k++) {
            const int r = rows[k];
            if (L->n_list[r] != L->n_list[rd])
                jp_loader_report(L, L->src[r], L->line[r],
                       "[vanes] %s: expected %d values, one per deflection, got %d",
                       jp_ptable[r].key, L->n_list[rd], L->n_list[r]);
        }
    }
    if (L->nerr == 0) {
        const char *key = NULL;
        char msg[256];
        if (jp_params_validate(&L->p, &key, msg, sizeof msg) != JP_OK) {
            /* key is "section.key"; find the row to name its line */
            int row = -1;
            for (int i = 0; i < jp_ptable_n && row < 0; i++) {
                char full[128];
                snprintf(full, sizeof full, "%s.%s", jp_ptable[i].section, jp_ptable[i].key);
                if (strcmp(full, key) == 0)
                    row = i;
            }
            const char *ksrc;
            int kline;
            char label[128];
            if (row >= 0)
                jp_loader_report(L, L->src[row] ? L->src[row] : path, L->line[row], "[%s] %s: %s",
                       jp_ptable[row].section, jp_ptable[row].key, msg);
            else if (L->explicit_form
                     && jp_layout_key_line(L, key, &ksrc, &kline, label, sizeof label))
                jp_loader_report(L, ksrc, kline, "%s: %s", label, msg);
            else
                jp_loader_report(L, path, 0, "%s: %s", key, msg);
        }
    }
    const int ok = L->nerr == 0;
    if (ok)
        *out = L->p;
    free(srcbuf);
    for (int i = 0; i < L->n_ent; i++)
        free(L->ent[i].value);
    free(L->ent);
    free(L);
    return ok ? JP_OK : JP_EPARAM;
}

static int is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* The directories a name is looked up in, ':'-separated, into out:
 * $JETPACK_AIRCRAFT_PATH, then, for a program of the build tree, the
 * source tree's studies/aircraft, else the installed data directory found
 * from the program's own place (a relocated install works) and the one
 * configured at build time. */
void jp_aircraft_search_path(char *out, size_t n)
{
    const char *env = getenv("JETPACK_AIRCRAFT_PATH");
    char exe[4096], rel[4600] = "";
    const ssize_t l = readlink("/proc/self/exe", exe, sizeof exe - 1);
    int in_build = 0;
    if (l > 0) {
        exe[l] = '\0';
        const size_t lb = strlen(JP_BUILD_ROOT);
        in_build = lb > 0 && !strncmp(exe, JP_BUILD_ROOT, lb) && exe[lb] == '/';
        char *slash = strrchr(exe, '/');
        if (slash && JP_AIRCRAFT_REL_DIR[0]) {
            *slash = '\0';
            snprintf(rel, sizeof rel, "%s/%s", exe, JP_AIRCRAFT_REL_DIR);
            char canon[4096];
            if (realpath(rel, canon))
                snprintf(rel, sizeof rel, "%s", canon);
        }
    }
    if (in_build)
        snprintf(out, n, "%s%s%s", env ? env : "", env ? ":" : "", JP_AIRCRAFT_SRC_DIR);
    else
        snprintf(out, n, "%s%s%s:%s", env ? env : "", env ? ":" : "", rel,
                 JP_AIRCRAFT_INSTALL_DIR);
}

int jp_aircraft_find(const char *spec, char *out, size_t outlen, char *err, size_t errlen)
{
    const size_t ls = strlen(spec);
    if (strchr(spec, '/') || (ls > 4 && strcmp(spec + ls - 4, ".ini") == 0)) {
        if (is_file(spec)) {
            snprintf(out, outlen, "%s", spec);
            return JP_OK;
        }
        /* what is there instead: nothing, a directory, a pipe or device
         * (read once, it could not be read again for -o's fitted copy) */
        struct stat st;
        const int there = stat(spec, &st) == 0, e = errno;
        const char *what = !there ? (e == ENOENT ? "no such aircraft file" : strerror(e))
            : S_ISDIR(st.st_mode) ? "is a directory (expected an aircraft file)"
            : S_ISFIFO(st.st_mode) ? "is a FIFO, not a regular file (expected an aircraft file)"
            : S_ISCHR(st.st_mode) ? "is a character device, not a regular file (expected an "
                                    "aircraft file)"
            : S_ISBLK(st.st_mode) ? "is a block device, not a regular file (expected an "
                                    "aircraft file)"
            : S_ISSOCK(st.st_mode) ? "is a socket, not a regular file (expected an aircraft file)"
                                   : "is not a regular file (expected an aircraft file)";
        if (err)
            snprintf(err, errlen, "%s: %s", spec, what);
        return JP_ENOTFOUND;
    }
    char tried[4096] = "";
    size_t used = 0;
    char cand[4200];
    char dirs[8192];
    jp_aircraft_search_path(dirs, sizeof dirs);
    char *save = NULL;
    for (char *dir = strtok_r(dirs, ":", &save); dir; dir = strtok_r(NULL, ":", &save)) {
        if (!dir[0])
            continue;
        snprintf(cand, sizeof cand, "%s/%s.ini", dir, spec);
        if (is_file(cand)) {
            snprintf(out, outlen, "%s", cand);
            return JP_OK;
        }
        const int w = snprintf(tried + used, sizeof tried - used, "%s%s", used ? ", " : "", cand);
        if (w > 0 && (size_t)w < sizeof tried - used)
            used += (size_t)w;
    }
    if (err)
        snprintf(err, errlen, "aircraft '%s' not found (looked for %s); give a path to an .ini "
                 "file or set JETPACK_AIRCRAFT_PATH", spec, tried);
    return JP_ENOTFOUND;
}
