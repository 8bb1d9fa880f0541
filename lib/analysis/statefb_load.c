/* Controller files (doc/controller-files.md): the INI reader of
 * jp_statefb_load, with inih as the aircraft files are read.  Every
 * error names the file and the line to blame.
 *
 * The lines go to inih through a reader of our own: it takes a line of
 * any length up to 1 MiB (inih's own buffer holds 200 characters; a row
 * of K at 17 digits is longer), refuses a NUL byte, skips a UTF-8 BOM,
 * takes CRLF as LF and strips leading blanks (an indented line is a key
 * of its own, not inih's continuation of the one before).  A key line
 * longer than inih's buffer is passed on as "KEY =" and its value taken
 * from the whole line. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <ini.h>

#include "jetpack/sim.h"
#include "jetpack/statefb.h"

#include "../model/loader.h"

#define MAXLINE (1 << 20)

struct sec {
    char name[64];
    int line;
};

struct ent {
    int sec;
    char key[64];
    char *value;
    int line;
};

struct rd {
    const char *path;
    FILE *fp;
    char *err;
    size_t errlen;
    int failed;
    int cur_line;
    char *line; /* the whole line, stripped */
    size_t len;
    int long_line; /* the line number of a key line passed on shortened, else 0 */
    const char *long_value;
    struct sec *sec;
    int nsec, capsec;
    struct ent *ent;
    int nent, capent;
    int oom;
};

static void fail(struct rd *R, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void fail(struct rd *R, int line, const char *fmt, ...)
{
    if (R->failed)
        return; /* the first error is the one to fix */
    R->failed = 1;
    if (!R->err || !R->errlen)
        return;
    int k = line > 0 ? snprintf(R->err, R->errlen, "%s:%d: ", R->path, line)
                     : snprintf(R->err, R->errlen, "%s: ", R->path);
    if (k < 0 || (size_t)k >= R->errlen)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(R->err + k, R->errlen - (size_t)k, fmt, ap);
    va_end(ap);
}

static int add_section(struct rd *R, const char *s)
{
    const char *e = strchr(s, ']');
    if (!e)
        return 0; /* inih's syntax error */
    if (R->nsec == R->capsec) {
        const int cap = R->capsec ? 2 * R->capsec : 16;
        struct sec *n = realloc(R->sec, sizeof *n * (size_t)cap);
        if (!n)
            return -1;
        R->sec = n;
        R->capsec = cap;
    }
    struct sec *S = &R->sec[R->nsec++];
    const char *b = s + 1;
    while (*b == ' ' || *b == '\t')
        b++;
    while (e > b && (e[-1] == ' ' || e[-1] == '\t'))
        e--;
    const size_t l = (size_t)(e - b);
    if (l >= sizeof S->name) {
        fail(R, R->cur_line, "section name [%.40s...] too long: expected [controller] or "
                             "[point N]", b);
        R->nsec--;
        return 0;
    }
    memcpy(S->name, b, l);
    S->name[l] = '\0';
    S->line = R->cur_line;
    return 0;
}

/* one line of any length, or NULL at the end or on an error */
static char *reader(char *str, int num, void *stream)
{
    struct rd *R = stream;
    if (R->failed || R->oom)
        return NULL;
    size_t n = 0;
    int c, nul = 0;
    while ((c = getc(R->fp)) != EOF) {
        if (c == '\n')
            break;
        if (c == '\0')
            nul = 1;
        if (n + 1 >= MAXLINE) {
            fail(R, R->cur_line + 1, "line longer than %d characters (expected an INI text "
                                     "file)", MAXLINE - 1);
            return NULL;
        }
        if (n + 1 >= R->len) {
            const size_t cap = R->len ? 2 * R->len : 256;
            char *b = realloc(R->line, cap);
            if (!b) {
                R->oom = 1;
                return NULL;
            }
            R->line = b;
            R->len = cap;
        }
        R->line[n++] = (char)c;
    }
    if (c == EOF && n == 0)
        return NULL;
    R->cur_line++;
    if (nul) {
        fail(R, R->cur_line, "the line contains a NUL byte (expected text)");
        return NULL;
    }
    while (n > 0 && R->line[n - 1] == '\r')
        n--;
    R->line[n] = '\0';
    char *s = R->line;
    if (R->cur_line == 1 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB
        && (unsigned char)s[2] == 0xBF)
        s += 3;
    while (*s == ' ' || *s == '\t')
        s++;
    const size_t body = strlen(s);
    if (*s == ';' || *s == '#' || !*s) {
        snprintf(str, (size_t)num, "\n");
        return str;
    }
    if (*s == '[' && add_section(R, s) < 0) {
        R->oom = 1;
        return NULL;
    }
    if (body + 2 <= (size_t)num) {
        memcpy(str, s, body);
        str[body] = '\n';
        str[body + 1] = '\0';
        return str;
    }
    const char *eq = strchr(s, '=');
    if (*s == '[' || !eq || (size_t)(eq - s) + 3 > (size_t)num) {
        fail(R, R->cur_line, "expected \"key = value\", \"[section]\" or a comment");
        return NULL;
    }
    memcpy(str, s, (size_t)(eq - s) + 1);
    str[eq - s + 1] = '\n';
    str[eq - s + 2] = '\0';
    R->long_line = R->cur_line;
    R->long_value = eq + 1;
    return str;
}

/* a long line's value as inih would give it: an inline comment (";"
 * after a blank) cut, blanks trimmed */
static char *long_value(const char *v)
{
    const char *e = v;
    int prev_blank = 0;
    for (; *e; e++) {
        if (*e == ';' && prev_blank)
            break;
        prev_blank = isspace((unsigned char)*e);
    }
    while (isspace((unsigned char)*v) && v < e)
        v++;
    while (e > v && isspace((unsigned char)e[-1]))
        e--;
    char *r = malloc((size_t)(e - v) + 1);
    if (r) {
        memcpy(r, v, (size_t)(e - v));
        r[e - v] = '\0';
    }
    return r;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    struct rd *R = user;
    if (R->failed)
        return 1;
    if (!section[0] || R->nsec == 0) {
        fail(R, R->cur_line, "%.60s: key before any [section] (expected [controller] first)",
             name);
        return 1;
    }
    if (R->nent == R->capent) {
        const int cap = R->capent ? 2 * R->capent : 64;
        struct ent *n = realloc(R->ent, sizeof *n * (size_t)cap);
        if (!n)
            return 0;
        R->ent = n;
        R->capent = cap;
    }
    struct ent *E = &R->ent[R->nent];
    if (strlen(name) >= sizeof E->key) {
        fail(R, R->cur_line, "key %.40s...: too long", name);
        return 1;
    }
    snprintf(E->key, sizeof E->key, "%s", name);
    E->sec = R->nsec - 1;
    E->line = R->cur_line;
    E->value = R->long_line == R->cur_line ? long_value(R->long_value) : strdup(value);
    if (!E->value)
        return 0;
    R->nent++;
    return 1;
}

/* the entry of key in section s (the first), or NULL */
static const struct ent *find(const struct rd *R, int s, const char *key)
{
    for (int i = 0; i < R->nent; i++)
        if (R->ent[i].sec == s && !strcmp(R->ent[i].key, key))
            return &R->ent[i];
    return NULL;
}

/* comma-separated names into tok (trimmed, in place in buf); their count, or -1 */
static int names(struct rd *R, const struct ent *E, char *buf, size_t nbuf, char **tok, int cap)
{
    snprintf(buf, nbuf, "%s", E->value);
    if (strlen(E->value) >= nbuf) {
        fail(R, E->line, "%s: too long a list", E->key);
        return -1;
    }
    int n = 0;
    char *s = buf;
    for (;;) {
        char *e = strchr(s, ',');
        if (e)
            *e = '\0';
        while (isspace((unsigned char)*s))
            s++;
        char *t = s + strlen(s);
        while (t > s && isspace((unsigned char)t[-1]))
            *--t = '\0';
        if (!*s) {
            fail(R, E->line, "%s: an empty name in the list '%.80s' (expected names separated "
                             "by commas)", E->key, E->value);
            return -1;
        }
        if (n >= cap) {
            fail(R, E->line, "%s: more than %d names", E->key, cap);
            return -1;
        }
        tok[n++] = s;
        if (!e)
            break;
        s = e + 1;
    }
    return n;
}

static int numbers(struct rd *R, const struct ent *E, const char *label, double *v, int want,
                   const char *what)
{
    char bad[160];
    const int n = jp_loader_numbers(E->value, v, want, bad, sizeof bad);
    if (n == -1) {
        fail(R, E->line, "%s: '%s' is not a number (expected %d finite decimal number%s: %s)",
             label, bad, want, want == 1 ? "" : "s", what);
        return -1;
    }
    if (n != want) {
        fail(R, E->line, "%s: %s%d numbers, expected %d (%s)", label, n == -2 ? "more than " : "",
             n == -2 ? want : n, want, what);
        return -1;
    }
    return 0;
}

static const char *const ctl_keys[] = {"type", "aircraft", "states", "inputs", "commands",
                                       "integrals", "schedule"};
#define NCTLKEYS ((int)(sizeof ctl_keys / sizeof ctl_keys[0]))

static int point_number(const char *name)
{
    if (strncmp(name, "point ", 6))
        return -1;
    const char *d = name + 6;
    if (*d < '1' || *d > '9')
        return -1;
    long v = 0;
    for (; *d; d++) {
        if (!isdigit((unsigned char)*d) || v > 100000)
            return -1;
        v = 10 * v + (*d - '0');
    }
    return (int)v;
}

static void list_names(char *out, size_t n, const struct jp_model *m, int states)
{
    out[0] = '\0';
    const int k = states ? jp_model_nx(m) : jp_model_nu(m);
    for (int i = 0; i < k; i++)
        jp_loader_list_add(out, n, "%s",
                           states ? jp_model_state_name(m, i) : jp_model_control_name(m, i));
}

/* the [controller] section's lists into fb; 0 or -1 */
static int read_header(struct rd *R, const struct jp_model *m, int cs, struct jp_statefb *fb,
                       int *input_of_row)
{
    const int nx = jp_model_nx(m), nu = jp_model_nu(m);
    for (int i = 0; i < R->nent; i++) {
        const struct ent *E = &R->ent[i];
        if (E->sec != cs)
            continue;
        int known = 0;
        for (int k = 0; k < NCTLKEYS; k++)
            known |= !strcmp(E->key, ctl_keys[k]);
        if (!known) {
            fail(R, E->line, "[controller] %.60s: unknown key: expected one of type, aircraft, "
                             "states, inputs, commands, integrals, schedule", E->key);
            return -1;
        }
    }
    const int sl = R->sec[cs].line;
    const struct ent *E = find(R, cs, "type");
    if (!E) {
        fail(R, sl, "[controller] type: missing key (expected type = state_feedback)");
        return -1;
    }
    if (strcmp(E->value, "state_feedback")) {
        fail(R, E->line, "[controller] type = %.60s: expected state_feedback (the only type)",
             E->value);
        return -1;
    }
    if ((E = find(R, cs, "schedule")) && strcmp(E->value, "airspeed_mps")) {
        fail(R, E->line, "[controller] schedule = %.60s: expected airspeed_mps (the only "
                         "scheduling variable)", E->value);
        return -1;
    }
    E = find(R, cs, "aircraft");
    fb->aircraft = strdup(E ? E->value : "");
    if (!fb->aircraft) {
        R->oom = 1;
        return -1;
    }
    char buf[4096], *tok[64], all[1024];
    /* states */
    if (!(E = find(R, cs, "states"))) {
        fail(R, sl, "[controller] states: missing key (expected the design model's states, the "
                    "columns of K, e.g. u, v, w, p, q, r, phi, theta, Pe)");
        return -1;
    }
    int n = names(R, E, buf, sizeof buf, tok, JP_MAX_NX);
    if (n < 0)
        return -1;
    fb->ns = n;
    for (int j = 0; j < n; j++) {
        int s = -1;
        for (int i = 0; i < nx; i++)
            if (!strcmp(tok[j], jp_model_state_name(m, i)))
                s = i;
        if (s < 0) {
            list_names(all, sizeof all, m, 1);
            fail(R, E->line, "[controller] states: '%.40s' is not a state of the aircraft %s "
                             "(expected one of %s)", tok[j], jp_model_params(m)->name, all);
            return -1;
        }
        for (int q = 0; q < j; q++)
            if (fb->state[q] == s) {
                fail(R, E->line, "[controller] states: '%s' given twice", tok[j]);
                return -1;
            }
        fb->state[j] = s;
        fb->cmd[j] = JP_SFB_CMD_NONE;
    }
    /* inputs: every control once */
    if (!(E = find(R, cs, "inputs"))) {
        fail(R, sl, "[controller] inputs: missing key (expected the aircraft's controls, the "
                    "rows of K)");
        return -1;
    }
    n = names(R, E, buf, sizeof buf, tok, JP_MAX_NU);
    if (n < 0)
        return -1;
    int seen[JP_MAX_NU] = {0};
    for (int j = 0; j < n; j++) {
        int c = -1;
        for (int i = 0; i < nu; i++)
            if (!strcmp(tok[j], jp_model_control_name(m, i)))
                c = i;
        if (c < 0) {
            list_names(all, sizeof all, m, 0);
            fail(R, E->line, "[controller] inputs: '%.40s' is not a control of the aircraft %s "
                             "(expected its controls: %s)", tok[j], jp_model_params(m)->name, all);
            return -1;
        }
        if (seen[c]) {
            fail(R, E->line, "[controller] inputs: '%s' given twice", tok[j]);
            return -1;
        }
        seen[c] = 1;
        input_of_row[j] = c;
    }
    for (int i = 0; i < nu; i++)
        if (!seen[i]) {
            fail(R, E->line, "[controller] inputs: the aircraft's control '%s' is missing (every "
                             "control of %s needs a row of K)", jp_model_control_name(m, i),
                 jp_model_params(m)->name);
            return -1;
        }
    fb->nu = nu;
    /* commands: state:command pairs */
    if ((E = find(R, cs, "commands"))) {
        n = names(R, E, buf, sizeof buf, tok, JP_MAX_NX);
        if (n < 0)
            return -1;
        int used[3] = {0};
        static const char *const cname[3] = {"roll", "pitch", "yaw_rate"};
        for (int j = 0; j < n; j++) {
            char *colon = strchr(tok[j], ':');
            int k = -1, s = -1;
            if (colon) {
                *colon = '\0';
                char *st = tok[j], *cm = colon + 1;
                char *t = st + strlen(st);
                while (t > st && isspace((unsigned char)t[-1]))
                    *--t = '\0';
                while (isspace((unsigned char)*cm))
                    cm++;
                for (int q = 0; q < 3; q++)
                    if (!strcmp(cm, cname[q]))
                        k = q;
                for (int q = 0; q < fb->ns; q++)
                    if (!strcmp(st, jp_model_state_name(m, fb->state[q])))
                        s = q;
                if (k < 0) {
                    fail(R, E->line, "[controller] commands: '%.40s' is not a command "
                                     "(expected roll, pitch or yaw_rate after the state)", cm);
                    return -1;
                }
                if (s < 0) {
                    fail(R, E->line, "[controller] commands: '%.40s' is not one of the states "
                                     "(a commanded state is one of `states`)", st);
                    return -1;
                }
            }
            if (!colon) {
                fail(R, E->line, "[controller] commands: '%.40s': expected STATE:COMMAND, e.g. "
                                 "phi:roll, theta:pitch, r:yaw_rate", tok[j]);
                return -1;
            }
            if (used[k] || fb->cmd[s] != JP_SFB_CMD_NONE) {
                fail(R, E->line, "[controller] commands: %s given twice",
                     used[k] ? cname[k] : jp_model_state_name(m, fb->state[s]));
                return -1;
            }
            used[k] = 1;
            fb->cmd[s] = k;
        }
    }
    /* integrals */
    if ((E = find(R, cs, "integrals"))) {
        n = names(R, E, buf, sizeof buf, tok, JP_STATEFB_MAXZ);
        if (n < 0)
            return -1;
        for (int j = 0; j < n; j++) {
            int s = -1;
            if (strcmp(tok[j], "climb_rate")) {
                for (int q = 0; q < fb->ns; q++)
                    if (!strcmp(tok[j], jp_model_state_name(m, fb->state[q])))
                        s = q;
                if (s < 0) {
                    fail(R, E->line, "[controller] integrals: '%.40s' is neither climb_rate nor "
                                     "one of the states", tok[j]);
                    return -1;
                }
            }
            for (int q = 0; q < j; q++)
                if (fb->z_state[q] == s) {
                    fail(R, E->line, "[controller] integrals: '%s' given twice", tok[j]);
                    return -1;
                }
            fb->z_state[j] = s;
            snprintf(fb->z_name[j], sizeof fb->z_name[j], "int_%s", tok[j]);
            const char *u = s < 0 ? "m/s" : jp_model_state_unit(m, fb->state[s]);
            const size_t l = strlen(u);
            if (l > 2 && !strcmp(u + l - 2, "/s"))
                snprintf(fb->z_unit[j], sizeof fb->z_unit[j], "%.*s", (int)(l - 2), u);
            else
                snprintf(fb->z_unit[j], sizeof fb->z_unit[j], "%s s", u);
        }
        fb->nz = n;
        const int ncl = jp_sim_nstates(m) + n;
        if (ncl > JP_SIM_MAXN) {
            fail(R, E->line, "[controller] integrals: %d integral states make %d closed-loop "
                             "states for %s, at most %d", n, ncl, jp_model_params(m)->name,
                 JP_SIM_MAXN);
            return -1;
        }
    }
    return 0;
}

/* the [point N] sections into fb (sec_of[k]: point k+1's section) */
static int read_points(struct rd *R, const struct jp_model *m, const int *sec_of,
                       struct jp_statefb *fb, const int *input_of_row)
{
    const int ns = fb->ns, nu = fb->nu, nc = ns + fb->nz;
    double v[JP_MAX_NX + JP_STATEFB_MAXZ];
    char what[128];
    for (int k = 0; k < fb->np; k++) {
        const int s = sec_of[k];
        const char *sn = R->sec[s].name;
        for (int i = 0; i < R->nent; i++) {
            const struct ent *E = &R->ent[i];
            if (E->sec != s)
                continue;
            int known = !strcmp(E->key, "airspeed_mps") || !strcmp(E->key, "x_trim")
                || !strcmp(E->key, "u_trim");
            if (!strncmp(E->key, "K.", 2))
                for (int c = 0; c < nu; c++)
                    known |= !strcmp(E->key + 2, jp_model_control_name(m, c));
            if (!known) {
                fail(R, E->line, "[%s] %.60s: unknown key: expected airspeed_mps, x_trim, u_trim "
                                 "and K.INPUT for each input", sn, E->key);
                return -1;
            }
        }
        const struct ent *E = find(R, s, "airspeed_mps");
        if (!E) {
            fail(R, R->sec[s].line, "[%s] airspeed_mps: missing key (expected the scheduled "
                                    "airspeed, m/s)", sn);
            return -1;
        }
        if (numbers(R, E, "airspeed_mps", &fb->V[k], 1, "the airspeed, m/s") < 0)
            return -1;
        if (!(fb->V[k] >= 0.0)) {
            fail(R, E->line, "[%s] airspeed_mps = %g: expected an airspeed >= 0 m/s", sn, fb->V[k]);
            return -1;
        }
        if (k > 0 && !(fb->V[k] > fb->V[k - 1])) {
            fail(R, E->line, "[%s] airspeed_mps = %.17g: not above [point %d]'s %.17g (expected "
                             "strictly increasing airspeeds from point to point)", sn, fb->V[k],
                 k, fb->V[k - 1]);
            return -1;
        }
        if (!(E = find(R, s, "x_trim"))) {
            fail(R, R->sec[s].line, "[%s] x_trim: missing key (expected the trim's value of each "
                                    "of the %d states)", sn, ns);
            return -1;
        }
        snprintf(what, sizeof what, "the trim value of each of the %d states", ns);
        if (numbers(R, E, "x_trim", fb->x_trim + (size_t)k * ns, ns, what) < 0)
            return -1;
        if (!(E = find(R, s, "u_trim"))) {
            fail(R, R->sec[s].line, "[%s] u_trim: missing key (expected the trim controls, %d in "
                                    "`inputs` order)", sn, nu);
            return -1;
        }
        snprintf(what, sizeof what, "the trim controls, %d in `inputs` order", nu);
        if (numbers(R, E, "u_trim", v, nu, what) < 0)
            return -1;
        for (int j = 0; j < nu; j++)
            fb->u_trim[(size_t)k * nu + input_of_row[j]] = v[j];
        for (int j = 0; j < nu; j++) {
            const int c = input_of_row[j];
            char key[JP_NAME_LEN + 4];
            snprintf(key, sizeof key, "K.%s", jp_model_control_name(m, c));
            if (!(E = find(R, s, key))) {
                fail(R, R->sec[s].line, "[%s] %s: missing key (expected a row of K: %d gains, "
                                        "the states' then the integrals')", sn, key, nc);
                return -1;
            }
            snprintf(what, sizeof what, "%d gains of the states, then %d of the integrals", ns,
                     fb->nz);
            if (numbers(R, E, key, fb->K + ((size_t)k * nu + c) * nc, nc, what) < 0)
                return -1;
        }
    }
    return 0;
}

static int parse(struct rd *R, const struct jp_model *m, struct jp_statefb *fb)
{
    const int rc = ini_parse_stream(reader, R, handler, R);
    if (R->oom || rc == -2) {
        fail(R, 0, "out of memory reading the file");
        return JP_ENOMEM;
    }
    if (!R->failed && ferror(R->fp))
        fail(R, 0, "read error: %s", strerror(errno));
    if (!R->failed && rc > 0)
        fail(R, rc, "syntax error: expected \"key = value\", \"[section]\" or a comment");
    if (R->failed)
        return JP_EPARAM;
    /* duplicate keys and sections, unknown sections */
    for (int i = 0; i < R->nent; i++)
        for (int j = 0; j < i; j++)
            if (R->ent[j].sec == R->ent[i].sec && !strcmp(R->ent[i].key, R->ent[j].key)) {
                fail(R, R->ent[i].line, "[%s] %s: duplicate key (first given on line %d)",
                     R->sec[R->ent[i].sec].name, R->ent[i].key, R->ent[j].line);
                return JP_EPARAM;
            }
    int cs = -1, np = 0;
    for (int s = 0; s < R->nsec; s++) {
        for (int q = 0; q < s; q++)
            if (!strcmp(R->sec[q].name, R->sec[s].name)) {
                fail(R, R->sec[s].line, "[%s]: duplicate section (first on line %d)",
                     R->sec[s].name, R->sec[q].line);
                return JP_EPARAM;
            }
        if (!strcmp(R->sec[s].name, "controller"))
            cs = s;
        else if (point_number(R->sec[s].name) > 0)
            np++;
        else {
            fail(R, R->sec[s].line, "unknown section [%.60s]: expected [controller] and [point 1], "
                                    "[point 2], ...", R->sec[s].name);
            return JP_EPARAM;
        }
    }
    if (cs < 0) {
        fail(R, R->nsec ? R->sec[0].line : 1, "no [controller] section (expected a controller "
                                              "file: [controller] type = state_feedback, ...)");
        return JP_EPARAM;
    }
    int input_of_row[JP_MAX_NU];
    if (read_header(R, m, cs, fb, input_of_row) < 0)
        return R->oom ? JP_ENOMEM : JP_EPARAM;
    if (np == 0) {
        fail(R, R->sec[cs].line, "no [point 1] section (expected a point per scheduled airspeed)");
        return JP_EPARAM;
    }
    if (np > JP_STATEFB_MAXP) {
        fail(R, 0, "%d points, at most %d", np, JP_STATEFB_MAXP);
        return JP_EPARAM;
    }
    int sec_of[JP_STATEFB_MAXP];
    for (int k = 0; k < np; k++)
        sec_of[k] = -1;
    for (int s = 0; s < R->nsec; s++) {
        const int k = point_number(R->sec[s].name);
        if (k < 1)
            continue;
        if (k > np) {
            fail(R, R->sec[s].line, "[%s]: the points are not numbered 1..%d (expected [point 1] "
                                    "to [point %d], one per scheduled airspeed)", R->sec[s].name,
                 np, np);
            return JP_EPARAM;
        }
        sec_of[k - 1] = s;
    }
    fb->np = np;
    const size_t nc = (size_t)(fb->ns + fb->nz);
    fb->V = calloc((size_t)np, sizeof(double));
    fb->x_trim = calloc((size_t)np * (size_t)fb->ns, sizeof(double));
    fb->u_trim = calloc((size_t)np * (size_t)fb->nu, sizeof(double));
    fb->K = calloc((size_t)np * (size_t)fb->nu * nc, sizeof(double));
    if (!fb->V || !fb->x_trim || !fb->u_trim || !fb->K) {
        fail(R, 0, "out of memory for %d points", np);
        return JP_ENOMEM;
    }
    return read_points(R, m, sec_of, fb, input_of_row) < 0 ? JP_EPARAM : JP_OK;
}

void jp_statefb_free(struct jp_statefb *fb)
{
    if (!fb)
        return;
    free(fb->path);
    free(fb->aircraft);
    free(fb->V);
    free(fb->x_trim);
    free(fb->u_trim);
    free(fb->K);
    free(fb);
}

int jp_statefb_load(const struct jp_model *m, const char *path, struct jp_statefb **out,
                    char *err, size_t errlen)
{
    *out = NULL;
    if (err && errlen)
        err[0] = '\0';
    struct rd R;
    memset(&R, 0, sizeof R);
    R.path = path;
    R.err = err;
    R.errlen = errlen;
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        fail(&R, 0, "is a directory (expected a controller file)");
        return JP_ENOTFOUND;
    }
    R.fp = fopen(path, "r");
    if (!R.fp) {
        fail(&R, 0, "cannot open the controller file: %s", strerror(errno));
        return JP_ENOTFOUND;
    }
    struct jp_statefb *fb = calloc(1, sizeof *fb);
    int rc = JP_ENOMEM;
    if (fb && (fb->path = strdup(path))) {
        fb->model_nx = jp_model_nx(m);
        fb->model_nu = jp_model_nu(m);
        rc = parse(&R, m, fb);
    } else {
        fail(&R, 0, "out of memory reading the file");
    }
    fclose(R.fp);
    free(R.line);
    for (int i = 0; i < R.nent; i++)
        free(R.ent[i].value);
    free(R.ent);
    free(R.sec);
    if (rc != JP_OK) {
        jp_statefb_free(fb);
        return rc;
    }
    *out = fb;
    return JP_OK;
}
