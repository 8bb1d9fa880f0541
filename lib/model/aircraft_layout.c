/* An explicit layout in an aircraft file: [duct.NAME], [engine.NAME],
 * [vane.NAME], [controls] and [mixer] (doc/aircraft-files.md), read into
 * jp_params.layout once the whole file is read.  Every problem is one
 * line "FILE:LINE: [section] key: expected ..., got ...", like the rest
 * of the file's. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "loader.h"

#define DEG (M_PI / 180.0)

/* The owner of "duct.NAME", "engine.NAME", "vane.NAME" (NAME in *name),
 * or -1. */
static int owner_of(const char *sec, const char **name)
{
    for (int o = 0; o < 3; o++) {
        const size_t l = strlen(jp_lowner_name[o]);
        if (!strncmp(sec, jp_lowner_name[o], l) && sec[l] == '.' && sec[l + 1]) {
            *name = sec + l + 1;
            return o;
        }
    }
    return -1;
}

/* A section of the common part (neither form's layout). */
static int common_section(const char *s)
{
    for (int i = 0; i < jp_psections_n; i++)
        if (!strcmp(jp_psections[i], s))
            return !jp_twin_only(s);
    return 0;
}

static int max_of(int owner)
{
    return owner == JP_LO_DUCT ? JP_MAX_DUCTS : owner == JP_LO_ENGINE ? JP_MAX_ENGINES
                                                                      : JP_MAX_VANES;
}

static int *count_of(struct jp_layout *Y, int owner)
{
    return owner == JP_LO_DUCT ? &Y->n_ducts : owner == JP_LO_ENGINE ? &Y->n_engines
                                                                     : &Y->n_vanes;
}

/* "a, b, c" of the instances of an owner, for messages */
static void list_names(const struct jp_layout *Y, int owner, char *out, size_t n)
{
    out[0] = '\0';
    for (int i = 0; i < jp_layout_count(Y, owner); i++)
        jp_loader_list_add(out, n, "%s", jp_layout_name(Y, owner, i));
    if (!out[0])
        snprintf(out, n, "none in the file");
}

static void list_lkeys(int owner, char *out, size_t n)
{
    out[0] = '\0';
    for (int i = 0; i < jp_ltable_n; i++)
        if (jp_ltable[i].owner == owner)
            jp_loader_list_add(out, n, "%s", jp_ltable[i].key);
}

static int valid_ref(const char *s)
{
    if (!s[0] || strlen(s) >= JP_NAME_LEN)
        return 0;
    for (const char *c = s; *c; c++)
        if (!(isalnum((unsigned char)*c) || *c == '_' || *c == '-'))
            return 0;
    return 1;
}

/* A duct's engine or a vane's duct, by name: its index, or -1 with the
 * error reported at (src, line). */
static int resolve_ref(struct jp_loader *L, int owner, int i, const char *src, int line)
{
    const struct jp_layout *Y = &L->p.layout;
    const int target = owner == JP_LO_DUCT ? JP_LO_ENGINE : JP_LO_DUCT;
    const int k = jp_layout_find(Y, target, L->ref[owner][i]);
    if (k < 0) {
        char names[512];
        list_names(Y, target, names, sizeof names);
        jp_loader_report(L, src, line,
                         "[%s.%s] %s: expected the name of %s [%s.NAME] section (%s), got \"%s\"",
                         jp_lowner_name[owner], jp_layout_name(Y, owner, i),
                         owner == JP_LO_DUCT ? "engine" : "duct",
                         owner == JP_LO_DUCT ? "an" : "a", jp_lowner_name[target], names,
                         L->ref[owner][i]);
        return -1;
    }
    if (owner == JP_LO_DUCT)
        L->p.layout.duct[i].engine = k;
    else
        L->p.layout.vane[i].duct = k;
    return k;
}

/* One key of [OWNER.NAME]; after the file (finished) a reference is
 * resolved at once. */
static void layout_key(struct jp_loader *L, const char *src, int line, int owner, int i,
                       const char *key, const char *value, int finished)
{
    struct jp_layout *Y = &L->p.layout;
    const char *iname = jp_layout_name(Y, owner, i);
    const int row = jp_ldesc_find(owner, key);
    if (row < 0) {
        char keys[512];
        list_lkeys(owner, keys, sizeof keys);
        jp_loader_report(L, src, line, "[%s.%s] %s: unknown key: expected one of %s",
                         jp_lowner_name[owner], iname, key, keys);
        return;
    }
    const struct jp_ldesc *d = &jp_ltable[row];
    const int from_file = src == L->file;
    if (from_file && L->key_line[owner][i][row]) {
        jp_loader_report(L, src, line, "[%s.%s] %s: duplicate key (first given on line %d)",
                         jp_lowner_name[owner], iname, key, L->key_line[owner][i][row]);
        return;
    }
    if (owner == JP_LO_DUCT && (d->kind == JP_K_TILT || !strcmp(key, "axis"))) {
        const int other = jp_ldesc_find(JP_LO_DUCT, d->kind == JP_K_TILT ? "axis" : "tilt");
        if (from_file && L->key_line[owner][i][other]) {
            jp_loader_report(L, src, line,
                             "[duct.%s] %s: expected axis or tilt, not both (%s is given on "
                             "line %d)", iname, key, jp_ltable[other].key,
                             L->key_line[owner][i][other]);
            return;
        }
    }
    L->key_src[owner][i][row] = src;
    L->key_line[owner][i][row] = line ? line : -1; /* -1: given, by an override */
    char *base = jp_layout_item(Y, owner, i);
    double *f = (double *)(base + d->offset);
    double v[JP_MAX_TABLE + 1];
    char label[JP_NAME_LEN + 48];
    snprintf(label, sizeof label, "[%s.%s] %s", jp_lowner_name[owner], iname, key);
    const int n = d->kind == JP_K_REF ? 0
                                      : jp_loader_values(L, src, line, label, d->kind, d->unit, value, v);
    if (n < 0)
        return;
    switch (d->kind) {
    case JP_K_NUM:
    case JP_K_DEG:
        *f = d->kind == JP_K_DEG ? v[0] * DEG : v[0];
        break;
    case JP_K_BOOL:
        *(int *)(base + d->offset) = v[0] != 0.0;
        break;
    case JP_K_VEC:
        memcpy(f, v, 3 * sizeof v[0]);
        break;
    case JP_K_TILT: {
        /* the thrust (-axis) tilted forward by v[0], then to the right by v[1]:
         * forward within a half turn, right within a quarter (they reach
         * every direction; a larger angle is a typing error, not a tilt) */
        if (!(fabs(v[0]) <= 180.0 && fabs(v[1]) <= 90.0)) {
            jp_loader_report(L, src, line, "%s: expected forward within -180 to 180 deg and "
                             "right within -90 to 90 deg, got %g, %g", label, v[0], v[1]);
            return;
        }
        const double fw = v[0] * DEG, rt = v[1] * DEG;
        f[0] = -sin(fw) * cos(rt);
        f[1] = -sin(rt);
        f[2] = cos(fw) * cos(rt);
        break;
    }
    case JP_K_LIST:
    case JP_K_LIST_DEG: {
        struct jp_vane_def *V = &Y->vane[i];
        if (finished && n != V->n_table) {
            jp_loader_report(L, src, line, "[vane.%s] %s: expected %d values, one per table "
                             "point, got %d", iname, key, V->n_table, n);
            return;
        }
        for (int k = 0; k < n; k++)
            f[k] = d->kind == JP_K_LIST_DEG ? v[k] * DEG : v[k];
        L->key_n[owner][i][row] = n;
        break;
    }
    case JP_K_REF:
        if (!valid_ref(value)) {
            jp_loader_report(L, src, line, "[%s.%s] %s: expected the name of %s [%s.NAME] "
                             "section, got \"%s\"", jp_lowner_name[owner], iname, key,
                             owner == JP_LO_DUCT ? "an" : "a",
                             owner == JP_LO_DUCT ? "engine" : "duct", value);
            return;
        }
        snprintf(L->ref[owner][i], JP_NAME_LEN, "%s", value);
        if (finished)
            resolve_ref(L, owner, i, src, line);
        break;
    default:
        break;
    }
}

/* One line of [controls]: "NAME = AXIS, UNIT, LO, HI". */
static void control_entry(struct jp_loader *L, const char *src, int line, const char *name,
                          const char *value, int finished)
{
    struct jp_layout *Y = &L->p.layout;
    int c = -1;
    for (int k = 0; k < Y->n_controls && c < 0; k++)
        if (!strcmp(Y->control[k].name, name))
            c = k;
    if (c >= 0 && src == L->file) {
        jp_loader_report(L, src, line, "[controls] %s: duplicate control (first given on line %d)",
                         name, L->ctl_line[c]);
        return;
    }
    if (c < 0 && finished) {
        jp_loader_report(L, src, line, "controls.%s: no such control in [controls] (an override "
                         "changes a control the file names)", name);
        return;
    }
    if (c < 0 && Y->n_controls >= JP_MAX_CONTROLS) {
        jp_loader_report(L, src, line, "[controls] %s: expected at most %d controls", name,
                         JP_MAX_CONTROLS);
        return;
    }
    if (strlen(name) >= JP_NAME_LEN) {
        jp_loader_report(L, src, line, "[controls] %s: expected a name of at most %d characters",
                         name, JP_NAME_LEN - 1);
        return;
    }
    char buf[256];
    snprintf(buf, sizeof buf, "%s", value);
    char *tok[5] = {0};
    int nt = 0;
    for (char *s = buf, *save = NULL; nt < 5 && (tok[nt] = strtok_r(s, ",", &save)); s = NULL)
        nt++;
    for (int k = 0; k < nt; k++) {
        while (isspace((unsigned char)*tok[k]))
            tok[k]++;
        for (char *e = tok[k] + strlen(tok[k]); e > tok[k] && isspace((unsigned char)e[-1]); e--)
            e[-1] = '\0';
    }
    static const char *const axes[] = {"roll", "pitch", "yaw", "climb", "none"};
    int axis = -1;
    for (int k = 0; nt == 4 && k <= JP_AXIS_NONE; k++)
        if (!strcmp(tok[0], axes[k]))
            axis = k;
    const int angle = nt == 4 && !strcmp(tok[1], "deg");
    double lo, hi;
    const int bad = nt != 4 || axis < 0 || (!angle && strcmp(tok[1], "-"))
        || jp_loader_decimal(tok[2], &lo) || jp_loader_decimal(tok[3], &hi) || !(lo < hi);
    if (bad)
        jp_loader_report(L, src, line, "[controls] %s: expected \"AXIS, UNIT, LO, HI\" (AXIS one "
                         "of roll, pitch, yaw, climb, none; UNIT deg or -; LO < HI), got \"%s\"",
                         name, value);
    if (c < 0)
        c = Y->n_controls++; /* even if bad: the mixer rows may name it (one error, not more) */
    if (bad) {
        snprintf(Y->control[c].name, JP_NAME_LEN, "%s", name);
        L->ctl_line[c] = line ? line : -1;
        return;
    }
    struct jp_control_def *C = &Y->control[c];
    snprintf(C->name, JP_NAME_LEN, "%s", name);
    C->axis = axis;
    C->is_angle = angle;
    C->lo = angle ? lo * DEG : lo;
    C->hi = angle ? hi * DEG : hi;
    C->line = line;
    L->ctl_src[c] = src;
    L->ctl_line[c] = line ? line : -1;
}

/* A row of [mixer]: "ROW = [+-] [K [*]] CONTROL {(+|-) [K [*]] CONTROL}" or
 * "0"; K in the file's units: deg of vane (or throttle) per deg (or unit)
 * of the control. */
static void mixer_entry(struct jp_loader *L, const char *src, int line, const char *name,
                        const char *value)
{
    struct jp_layout *Y = &L->p.layout;
    int r = jp_layout_find(Y, JP_LO_VANE, name);
    const int is_vane = r >= 0;
    if (r < 0 && (r = jp_layout_find(Y, JP_LO_ENGINE, name)) >= 0)
        r += Y->n_vanes;
    if (r < 0) {
        char vn[256], en[256];
        list_names(Y, JP_LO_VANE, vn, sizeof vn);
        list_names(Y, JP_LO_ENGINE, en, sizeof en);
        jp_loader_report(L, src, line, "[mixer] %s: expected the name of a vane (%s) or an engine "
                         "(%s)", name, vn, en);
        return;
    }
    if (src == L->file && Y->mix_line[r]) {
        jp_loader_report(L, src, line, "[mixer] %s: duplicate row (first given on line %d)", name,
                         Y->mix_line[r]);
        return;
    }
    double k[JP_MAX_CONTROLS] = {0};
    int seen[JP_MAX_CONTROLS] = {0};
    const char *s = value;
    char why[256] = "";
    int first = 1;
    while (isspace((unsigned char)*s))
        s++;
    if (!strcmp(s, "0"))
        s += 1;
    else if (!*s)
        snprintf(why, sizeof why, "an empty row");
    while (*s && !why[0]) {
        double sign = 1.0;
        if (*s == '+' || *s == '-') {
            sign = *s == '-' ? -1.0 : 1.0;
            s++;
        } else if (!first) {
            snprintf(why, sizeof why, "expected + or - before \"%.20s\"", s);
            break;
        }
        first = 0;
        while (isspace((unsigned char)*s))
            s++;
        double coef = 1.0;
        if (isdigit((unsigned char)*s) || *s == '.') {
            const char *b = s;
            while (isdigit((unsigned char)*s) || *s == '.')
                s++;
            if ((*s == 'e' || *s == 'E')
                && (isdigit((unsigned char)s[1])
                    || ((s[1] == '+' || s[1] == '-') && isdigit((unsigned char)s[2])))) {
                s += 2;
                while (isdigit((unsigned char)*s))
                    s++;
            }
            char num[64];
            snprintf(num, sizeof num, "%.*s", (int)(s - b), b);
            if ((size_t)(s - b) >= sizeof num || jp_loader_decimal(num, &coef)) {
                snprintf(why, sizeof why, "\"%.30s\" is not a decimal number", num);
                break;
            }
            while (isspace((unsigned char)*s))
                s++;
            if (*s == '*')
                s++;
            while (isspace((unsigned char)*s))
                s++;
        }
        const char *b = s;
        while (isalnum((unsigned char)*s) || *s == '_')
            s++;
        if (s == b || isdigit((unsigned char)*b)) {
            snprintf(why, sizeof why, "expected a control name at \"%.20s\"", b);
            break;
        }
        char cname[JP_NAME_LEN + 1];
        snprintf(cname, sizeof cname, "%.*s", (int)(s - b) < JP_NAME_LEN ? (int)(s - b) : JP_NAME_LEN, b);
        int c = -1;
        for (int j = 0; j < Y->n_controls && c < 0; j++)
            if (!strcmp(Y->control[j].name, cname))
                c = j;
        if (c < 0) {
            char cn[256] = "";
            for (int j = 0; j < Y->n_controls; j++)
                jp_loader_list_add(cn, sizeof cn, "%s", Y->control[j].name);
            snprintf(why, sizeof why, "unknown control \"%s\": expected one of [controls]' %s",
                     cname, cn[0] ? cn : "(none)");
            break;
        }
        if (seen[c]) {
            snprintf(why, sizeof why, "control %s appears twice", cname);
            break;
        }
        seen[c] = 1;
        k[c] = sign * coef;
        while (isspace((unsigned char)*s))
            s++;
    }
    if (why[0]) {
        Y->mix_line[r] = line ? line : -1; /* given, if wrong: not also "missing" */
        jp_loader_report(L, src, line, "[mixer] %s: %s (expected a sum like \"1.0 * xi - 0.5 * "
                         "zeta\", coefficients in deg or throttle per deg or unit of the control)",
                         name, why);
        return;
    }
    for (int c = 0; c < JP_MAX_CONTROLS; c++) {
        const int ctl_angle = c < Y->n_controls && Y->control[c].is_angle;
        /* the row's unit per the control's, in radians inside */
        Y->mix[r][c] = is_vane == ctl_angle ? k[c] : is_vane ? k[c] * DEG : k[c] / DEG;
    }
    Y->mix_line[r] = line ? line : -1;
    L->mix_src[r] = src;
}

/* [vanes]' table, the default of vanes without their own: complete and
 * consistent (1), or the errors reported (0). */
static int default_table(struct jp_loader *L)
{
    static const char *const keys[4] = {"deflection", "cl", "cd", "max_deflection"};
    int ok = 1;
    for (int k = 0; k < 4; k++) {
        const int row = jp_pdesc_find("vanes", keys[k]);
        if (!L->line[row]) {
            jp_loader_report(L, L->file, L->vanes_line, "[vanes] %s: missing key (expected the "
                             "default vane table's %s, %s)", keys[k], jp_ptable[row].what,
                             jp_ptable[row].unit);
            ok = 0;
        }
    }
    const int rd = jp_pdesc_find("vanes", "deflection");
    for (int k = 1; ok && k < 3; k++) {
        const int r = jp_pdesc_find("vanes", keys[k]);
        if (L->n_list[r] != L->n_list[rd]) {
            jp_loader_report(L, L->file, L->line[r], "[vanes] %s: expected %d values, one per "
                             "deflection, got %d", keys[k], L->n_list[rd], L->n_list[r]);
            ok = 0;
        }
    }
    return ok;
}

/* After the file: references, missing keys, vane tables, mixer rows. */
static void finish(struct jp_loader *L)
{
    struct jp_layout *Y = &L->p.layout;
    for (int v = 0; v < Y->n_vanes; v++) {
        const int e = jp_layout_find(Y, JP_LO_ENGINE, Y->vane[v].name);
        if (e >= 0)
            jp_loader_report(L, L->file, L->inst_line[JP_LO_VANE][v],
                             "[vane.%s]: also the name of an engine (line %d); [mixer] rows name "
                             "vanes and engines, so a name may be only one of them",
                             Y->vane[v].name, L->inst_line[JP_LO_ENGINE][e]);
    }
    const int have_default = L->vanes_line && default_table(L);
    for (int o = 0; o < 3; o++)
        for (int i = 0; i < jp_layout_count(Y, o); i++) {
            const char *iname = jp_layout_name(Y, o, i);
            int own_table = 0;
            for (int row = 0; row < jp_ltable_n; row++)
                if (jp_ltable[row].owner == o && jp_ltable[row].required == 2)
                    own_table += L->key_line[o][i][row] != 0;
            for (int row = 0; row < jp_ltable_n; row++) {
                const struct jp_ldesc *d = &jp_ltable[row];
                if (d->owner != o)
                    continue;
                const int given = L->key_line[o][i][row] != 0;
                if (given && d->kind == JP_K_REF)
                    resolve_ref(L, o, i, L->key_src[o][i][row], L->key_line[o][i][row]);
                if (given || d->required == 0 || (d->required == 2 && !own_table))
                    continue;
                jp_loader_report(L, L->file, L->inst_line[o][i],
                                 "[%s.%s] %s: missing key (expected the %s%s%s)",
                                 jp_lowner_name[o], iname, d->key, d->what,
                                 d->unit[0] ? ", " : "", d->unit);
            }
            if (o != JP_LO_VANE)
                continue;
            struct jp_vane_def *V = &Y->vane[i];
            const int rd = jp_ldesc_find(JP_LO_VANE, "deflection");
            if (own_table == 4) {
                V->n_table = L->key_n[o][i][rd];
                for (int row = 0; row < jp_ltable_n; row++)
                    if (jp_ltable[row].owner == o && jp_ltable[row].kind == JP_K_LIST
                        && L->key_n[o][i][row] != V->n_table)
                        jp_loader_report(L, L->key_src[o][i][row], L->key_line[o][i][row],
                                         "[vane.%s] %s: expected %d values, one per deflection, "
                                         "got %d", iname, jp_ltable[row].key, V->n_table,
                                         L->key_n[o][i][row]);
            } else if (!own_table && have_default) {
                V->n_table = L->n_list[jp_pdesc_find("vanes", "deflection")];
                memcpy(V->deflection, L->p.deflection, sizeof V->deflection);
                memcpy(V->cl, L->p.cl, sizeof V->cl);
                memcpy(V->cd, L->p.cd, sizeof V->cd);
                V->max_deflection = L->p.max_deflection;
            } else if (!own_table && !L->vanes_line) {
                jp_loader_report(L, L->file, L->inst_line[o][i],
                                 "[vane.%s] deflection: missing key, and no [vanes] section "
                                 "(expected the vane's deflection, cl, cd and max_deflection, or "
                                 "a [vanes] table that vanes without their own use)", iname);
            }
        }
    for (int r = 0; r < Y->n_vanes + Y->n_engines; r++) {
        if (Y->mix_line[r])
            continue;
        const int is_vane = r < Y->n_vanes;
        const char *rn = is_vane ? Y->vane[r].name : Y->engine[r - Y->n_vanes].name;
        if (L->mixer_line)
            jp_loader_report(L, L->file, L->mixer_line, "[mixer] %s: missing row (expected the %s "
                             "as a sum of controls, one row per vane and engine)", rn,
                             is_vane ? "vane's deflection" : "engine's throttle");
        else
            jp_loader_report(L, L->file, L->explicit_line, "[mixer] %s: missing row, and no "
                             "[mixer] section (expected one row per vane and engine)", rn);
    }
}

void jp_layout_read(struct jp_loader *L)
{
    struct jp_layout *Y = &L->p.layout;
    memset(Y, 0, sizeof *Y);
    int sec_owner[JP_LOADER_MAX_SECTIONS], sec_inst[JP_LOADER_MAX_SECTIONS];
    for (int s = 0; s < L->n_sec; s++) {
        const char *sn = L->sec_name[s], *iname;
        const int line = L->sec_line[s];
        const int o = owner_of(sn, &iname);
        sec_owner[s] = o;
        sec_inst[s] = -1;
        if (o >= 0) {
            const int prev = jp_layout_find(Y, o, iname);
            if (prev >= 0) {
                jp_loader_report(L, L->file, line, "[%s]: duplicate %s name (first on line %d)",
                                 sn, jp_lowner_name[o], L->inst_line[o][prev]);
                sec_inst[s] = -2;
            } else if (strlen(iname) >= JP_NAME_LEN) {
                jp_loader_report(L, L->file, line, "[%s]: expected a name of at most %d "
                                 "characters", sn, JP_NAME_LEN - 1);
                sec_inst[s] = -2;
            } else if (*count_of(Y, o) >= max_of(o)) {
                jp_loader_report(L, L->file, line, "[%s]: expected at most %d [%s.NAME] sections",
                                 sn, max_of(o), jp_lowner_name[o]);
                sec_inst[s] = -2;
            } else {
                const int i = (*count_of(Y, o))++;
                snprintf((char *)jp_layout_item(Y, o, i), JP_NAME_LEN, "%s", iname);
                L->inst_line[o][i] = line;
                if (o == JP_LO_DUCT) {
                    Y->duct[i].axis[2] = 1.0; /* straight down the body z axis */
                    Y->duct[i].line = line;
                } else if (o == JP_LO_ENGINE) {
                    Y->engine[i].line = line;
                } else {
                    Y->vane[i].line = line;
                }
                sec_inst[s] = i;
            }
        } else if (!strcmp(sn, "controls")) {
            L->controls_line = line;
        } else if (!strcmp(sn, "mixer")) {
            L->mixer_line = line;
        } else if (!strcmp(sn, "vanes")) {
            L->vanes_line = line;
        } else if (!strcmp(sn, "engine")) {
            jp_loader_report(L, L->file, line, "[engine]: the twin form's engine; a file with "
                             "[duct.NAME] sections (line %d) gives each engine an [engine.NAME] "
                             "section", L->explicit_line);
        } else if (strcmp(sn, "duct") && !common_section(sn)) {
            jp_loader_report(L, L->file, line, "unknown section [%s]: expected [duct.NAME], "
                             "[engine.NAME], [vane.NAME], [controls], [mixer], [vanes] or one of "
                             "[aircraft], [mass], [body], [gyro], [gear], [controller], "
                             "[environment], [duct]", sn);
        }
    }
    /* the controls first: the mixer rows name them */
    for (int k = 0; k < L->n_ent; k++) {
        const struct jp_entry *e = &L->ent[k];
        if (!strcmp(L->sec_name[e->sec], "controls"))
            control_entry(L, L->file, e->line, e->key, e->value, 0);
    }
    for (int k = 0; k < L->n_ent; k++) {
        const struct jp_entry *e = &L->ent[k];
        const char *sn = L->sec_name[e->sec];
        if (sec_owner[e->sec] >= 0) {
            if (sec_inst[e->sec] >= 0)
                layout_key(L, L->file, e->line, sec_owner[e->sec], sec_inst[e->sec], e->key,
                           e->value, 0);
        } else if (!strcmp(sn, "mixer")) {
            mixer_entry(L, L->file, e->line, e->key, e->value);
        } else if (!strcmp(sn, "duct")) {
            if (!strcmp(e->key, "local_velocity"))
                jp_loader_entry(L, L->file, e->line, sn, e->key, e->value);
            else
                jp_loader_report(L, L->file, e->line, "[duct] %s: in a file with [duct.NAME] "
                                 "sections, [duct] holds only local_velocity (a duct's own keys "
                                 "go in its [duct.NAME] section)", e->key);
        } else if (!strcmp(sn, "vanes") || common_section(sn)) {
            jp_loader_entry(L, L->file, e->line, sn, e->key, e->value);
        }
    }
    finish(L);
    L->p.explicit_layout = 1;
}

int jp_layout_set(struct jp_loader *L, const char *src, const char *name, const char *value)
{
    if (!strncmp(name, "controls.", 9)) {
        control_entry(L, src, 0, name + 9, value, 1);
        return 1;
    }
    if (!strncmp(name, "mixer.", 6)) {
        mixer_entry(L, src, 0, name + 6, value);
        return 1;
    }
    const char *rest;
    const int o = owner_of(name, &rest);
    const char *dot = o >= 0 ? strchr(rest, '.') : NULL;
    if (!dot || strchr(dot + 1, '.'))
        return 0;
    char iname[JP_NAME_LEN];
    if (dot - rest >= JP_NAME_LEN)
        return 0;
    snprintf(iname, sizeof iname, "%.*s", (int)(dot - rest), rest);
    const int i = jp_layout_find(&L->p.layout, o, iname);
    if (i < 0 || jp_ldesc_find(o, dot + 1) < 0)
        return 0;
    layout_key(L, src, 0, o, i, dot + 1, value, 1);
    return 1;
}

int jp_layout_key_line(const struct jp_loader *L, const char *key, const char **src, int *line,
                       char *label, size_t labellen)
{
    const struct jp_layout *Y = &L->p.layout;
    *src = L->file;
    *line = 0;
    if (!strcmp(key, "duct") || !strcmp(key, "engine") || !strcmp(key, "vane")
        || !strcmp(key, "controls")) {
        *line = !strcmp(key, "controls") && L->controls_line ? L->controls_line : L->explicit_line;
        snprintf(label, labellen, "[%s%s]", key, strcmp(key, "controls") ? ".NAME" : "");
        return 1;
    }
    const char *dot = strchr(key, '.');
    if (!dot)
        return 0;
    if (!strncmp(key, "controls.", 9) || !strncmp(key, "mixer.", 6)) {
        const int is_ctl = key[0] == 'c';
        const char *n = dot + 1;
        snprintf(label, labellen, "[%s] %s", is_ctl ? "controls" : "mixer", n);
        for (int c = 0; is_ctl && c < Y->n_controls; c++)
            if (!strcmp(Y->control[c].name, n)) {
                *src = L->ctl_src[c] ? L->ctl_src[c] : L->file;
                *line = L->ctl_line[c] > 0 ? L->ctl_line[c] : 0;
            }
        for (int r = 0; !is_ctl && r < Y->n_vanes + Y->n_engines; r++) {
            const char *rn = r < Y->n_vanes ? Y->vane[r].name : Y->engine[r - Y->n_vanes].name;
            if (!strcmp(rn, n)) {
                *src = L->mix_src[r] ? L->mix_src[r] : L->file;
                *line = Y->mix_line[r] > 0 ? Y->mix_line[r] : 0;
            }
        }
        return 1;
    }
    const char *rest;
    const int o = owner_of(key, &rest);
    if (o < 0)
        return 0;
    const char *kdot = strchr(rest, '.');
    char iname[JP_NAME_LEN];
    const size_t ln = kdot ? (size_t)(kdot - rest) : strlen(rest);
    if (ln >= sizeof iname)
        return 0;
    snprintf(iname, sizeof iname, "%.*s", (int)ln, rest);
    const int i = jp_layout_find(Y, o, iname);
    if (i < 0)
        return 0;
    *line = L->inst_line[o][i];
    snprintf(label, labellen, "[%s.%s]", jp_lowner_name[o], iname);
    if (kdot) {
        const int row = jp_ldesc_find(o, kdot + 1);
        /* an axis given as tilt angles: the tilt line */
        int r2 = row;
        if (row >= 0 && !strcmp(kdot + 1, "axis") && !L->key_line[o][i][row])
            r2 = jp_ldesc_find(o, "tilt");
        if (r2 >= 0 && L->key_line[o][i][r2]) {
            *src = L->key_src[o][i][r2];
            *line = L->key_line[o][i][r2] > 0 ? L->key_line[o][i][r2] : 0;
            snprintf(label, labellen, "[%s.%s] %s", jp_lowner_name[o], iname, jp_ltable[r2].key);
        } else {
            snprintf(label, labellen, "[%s.%s] %s", jp_lowner_name[o], iname, kdot + 1);
        }
    }
    return 1;
}
