/* The explicit layout's keys ([duct.NAME], [engine.NAME], [vane.NAME]):
 * one table shared by the file reader (aircraft.c), named access
 * ("duct.front_left.position.z", params.c) and validation. */
#include <ctype.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jetpack/params.h"
#include "params_table.h"

#define DEG (M_PI / 180.0)
#define DOFF(f) offsetof(struct jp_duct_def, f)
#define EOFF(f) offsetof(struct jp_engine_def, f)
#define VOFF(f) offsetof(struct jp_vane_def, f)

const struct jp_ldesc jp_ltable[] = {
    {JP_LO_DUCT, "position", JP_K_VEC, DOFF(position), "m", "quarter chord x, y, z from the CG", "duct.position", 1},
    {JP_LO_DUCT, "axis", JP_K_VEC, DOFF(axis), "-", "unit vector the air leaves along (default 0, 0, 1)", NULL, 0},
    {JP_LO_DUCT, "tilt", JP_K_TILT, DOFF(axis), "deg", "thrust tilt forward, right (instead of axis)", NULL, 0},
    {JP_LO_DUCT, "spin", JP_K_NUM, DOFF(spin), "-", "rotor sense about the axis, 1 or -1", NULL, 1},
    {JP_LO_DUCT, "rotor_diameter", JP_K_NUM, DOFF(rotor_diameter), "m", "rotor diameter", "duct.rotor_diameter", 1},
    {JP_LO_DUCT, "expansion_ratio", JP_K_NUM, DOFF(expansion_ratio), "-", "exit/rotor area ratio", "duct.expansion_ratio", 1},
    {JP_LO_DUCT, "efficiency", JP_K_NUM, DOFF(efficiency), "-", "share of its shaft power into the air", "engine.duct_efficiency", 1},
    {JP_LO_DUCT, "cp_height_max", JP_K_NUM, DOFF(cp_height_max), "m", "cap of the CP height", "duct.cp_height_max", 1},
    {JP_LO_DUCT, "rotor_inertia", JP_K_NUM, DOFF(rotor_inertia), "kg m^2", "rotor inertia about its axis", "gyro.inertia", 1},
    {JP_LO_DUCT, "rotor_speed", JP_K_NUM, DOFF(rotor_speed), "rad/s", "rotor speed (0 if unused)", NULL, 1},
    {JP_LO_DUCT, "reaction_torque", JP_K_BOOL, DOFF(reaction_torque), "", "drive torque reacts on the body", NULL, 1},
    {JP_LO_DUCT, "engine", JP_K_REF, DOFF(engine), "", "[engine.NAME] that drives it", NULL, 1},
    {JP_LO_ENGINE, "power_max", JP_K_NUM, EOFF(power_max), "W", "maximum shaft power", "engine.power_max", 1},
    {JP_LO_ENGINE, "time_constant", JP_K_NUM, EOFF(time_constant), "s", "engine lag", "engine.time_constant", 1},
    {JP_LO_VANE, "duct", JP_K_REF, VOFF(duct), "", "[duct.NAME] in whose slipstream it sits", NULL, 1},
    {JP_LO_VANE, "area", JP_K_NUM, VOFF(area), "m^2", "vane area", "vane.roll.area", 1},
    {JP_LO_VANE, "offset", JP_K_VEC, VOFF(offset), "m", "offset from its duct's quarter chord", "vane.roll.offset", 1},
    {JP_LO_VANE, "factor", JP_K_NUM, VOFF(factor), "-", "dynamic-pressure factor", "vane.roll.factor", 1},
    {JP_LO_VANE, "lift", JP_K_VEC, VOFF(lift), "-", "unit vector of its lift at positive CL", NULL, 1},
    {JP_LO_VANE, "deflection", JP_K_LIST_DEG, VOFF(deflection), "deg", "table deflections (or [vanes]')", "vanes.deflection", 2},
    {JP_LO_VANE, "cl", JP_K_LIST, VOFF(cl), "-", "lift coefficients (or [vanes]')", "vanes.cl", 2},
    {JP_LO_VANE, "cd", JP_K_LIST, VOFF(cd), "-", "drag coefficients (or [vanes]')", "vanes.cd", 2},
    {JP_LO_VANE, "max_deflection", JP_K_DEG, VOFF(max_deflection), "deg", "deflection limit (or [vanes]')", "vanes.max_deflection", 2},
};
const int jp_ltable_n = (int)(sizeof jp_ltable / sizeof jp_ltable[0]);
const char *const jp_lowner_name[3] = {"duct", "engine", "vane"};

int jp_ldesc_find(int owner, const char *key)
{
    for (int i = 0; i < jp_ltable_n; i++)
        if (jp_ltable[i].owner == owner && !strcmp(jp_ltable[i].key, key))
            return i;
    return -1;
}

int jp_layout_count(const struct jp_layout *L, int owner)
{
    return owner == JP_LO_DUCT ? L->n_ducts : owner == JP_LO_ENGINE ? L->n_engines : L->n_vanes;
}

const char *jp_layout_name(const struct jp_layout *L, int owner, int i)
{
    return owner == JP_LO_DUCT ? L->duct[i].name
         : owner == JP_LO_ENGINE ? L->engine[i].name : L->vane[i].name;
}

int jp_layout_find(const struct jp_layout *L, int owner, const char *name)
{
    const int n = jp_layout_count(L, owner);
    for (int i = 0; i < n; i++)
        if (!strcmp(jp_layout_name(L, owner, i), name))
            return i;
    return -1;
}

void *jp_layout_item(struct jp_layout *L, int owner, int i)
{
    return owner == JP_LO_DUCT ? (void *)&L->duct[i]
         : owner == JP_LO_ENGINE ? (void *)&L->engine[i] : (void *)&L->vane[i];
}

int jp_ldesc_range(const struct jp_ldesc *d, double *lo, double *hi)
{
    if (!d->range)
        return JP_ENOTFOUND;
    char sec[32];
    const char *dot = strrchr(d->range, '.');
    snprintf(sec, sizeof sec, "%.*s", (int)(dot - d->range), d->range);
    const int row = jp_pdesc_find(sec, dot + 1);
    if (row < 0)
        return JP_ENOTFOUND;
    *lo = jp_ptable[row].lo;
    *hi = jp_ptable[row].hi;
    return JP_OK;
}

/* Named access ------------------------------------------------------- */

/* "OWNER.INSTANCE.KEY[.x|y|z|.N]": the row, instance (-1 when L is NULL:
 * the syntax only), component or element. */
struct lref {
    const struct jp_ldesc *d;
    int inst, index, comp;
};

static int comp_of(const char *s)
{
    return s[0] && !s[1] && s[0] >= 'x' && s[0] <= 'z' ? s[0] - 'x' : -1;
}

static int lresolve(const struct jp_layout *L, const char *name, struct lref *r)
{
    int owner = -1;
    size_t lo = 0;
    for (int o = 0; o < 3 && owner < 0; o++) {
        lo = strlen(jp_lowner_name[o]);
        if (!strncmp(name, jp_lowner_name[o], lo) && name[lo] == '.')
            owner = o;
    }
    if (owner < 0)
        return -1;
    const char *inst = name + lo + 1, *dot = strchr(inst, '.');
    if (!dot || dot == inst || dot - inst >= JP_NAME_LEN)
        return -1;
    char iname[JP_NAME_LEN];
    snprintf(iname, sizeof iname, "%.*s", (int)(dot - inst), inst);
    r->inst = -1;
    if (L && (r->inst = jp_layout_find(L, owner, iname)) < 0)
        return -1;
    const char *key = dot + 1, *end = strchr(key, '.');
    char kname[32];
    const size_t lk = end ? (size_t)(end - key) : strlen(key);
    if (lk >= sizeof kname)
        return -1;
    snprintf(kname, sizeof kname, "%.*s", (int)lk, key);
    const int row = jp_ldesc_find(owner, kname);
    if (row < 0)
        return -1;
    r->d = &jp_ltable[row];
    r->index = r->comp = -1;
    switch (r->d->kind) {
    case JP_K_NUM:
    case JP_K_DEG:
    case JP_K_BOOL:
        return end ? -1 : 0;
    case JP_K_VEC:
        return end && (r->comp = comp_of(end + 1)) >= 0 ? 0 : -1;
    case JP_K_LIST:
    case JP_K_LIST_DEG: {
        if (!end || !isdigit((unsigned char)end[1]))
            return -1;
        char *e;
        const long v = strtol(end + 1, &e, 10);
        if (*e || v > 1000)
            return -1;
        r->index = (int)v;
        if (L && r->index >= L->vane[r->inst].n_table)
            return -1;
        return 0;
    }
    default:
        return -1; /* names and tilt angles are file keys only */
    }
}

static double *lelement(struct jp_layout *L, const struct lref *r)
{
    double *f = (double *)((char *)jp_layout_item(L, r->d->owner, r->inst) + r->d->offset);
    return r->d->kind == JP_K_VEC ? f + r->comp : r->index >= 0 ? f + r->index : f;
}

int jp_layout_param_get(const struct jp_layout *L, const char *name, double *value)
{
    struct lref r;
    if (lresolve(L, name, &r) != 0)
        return JP_ENOTFOUND;
    if (r.d->kind == JP_K_BOOL) {
        *value = *(const int *)((const char *)jp_layout_item((struct jp_layout *)L, r.d->owner,
                                                             r.inst) + r.d->offset) ? 1.0 : 0.0;
        return JP_OK;
    }
    const double v = *lelement((struct jp_layout *)L, &r);
    *value = r.d->kind == JP_K_DEG || r.d->kind == JP_K_LIST_DEG ? v / DEG : v;
    return JP_OK;
}

int jp_layout_param_set(struct jp_layout *L, const char *name, double value, char *err,
                        size_t errlen)
{
    struct lref r;
    if (lresolve(L, name, &r) != 0)
        return JP_ENOTFOUND;
    if (jp_param_value_check(name, r.d->kind, value, err, errlen) != JP_OK)
        return JP_EPARAM;
    if (r.d->kind == JP_K_BOOL) {
        *(int *)((char *)jp_layout_item(L, r.d->owner, r.inst) + r.d->offset) = value != 0.0;
        return JP_OK;
    }
    *lelement(L, &r) = r.d->kind == JP_K_DEG || r.d->kind == JP_K_LIST_DEG ? value * DEG : value;
    return JP_OK;
}

const char *jp_layout_param_unit(const char *name)
{
    struct lref r;
    return lresolve(NULL, name, &r) == 0 ? r.d->unit : NULL;
}

int jp_layout_param_range(const char *name, double *lo, double *hi)
{
    struct lref r;
    if (lresolve(NULL, name, &r) != 0)
        return JP_ENOTFOUND;
    return jp_ldesc_range(r.d, lo, hi);
}

int jp_layout_param_names(const struct jp_layout *L, jp_name_sink emit, void *ctx)
{
    int n = 0;
    char tmp[128];
    for (int o = 0; o < 3; o++)
        for (int i = 0; i < jp_layout_count(L, o); i++)
            for (int k = 0; k < jp_ltable_n; k++) {
                const struct jp_ldesc *d = &jp_ltable[k];
                if (d->owner != o)
                    continue;
                const char *base = jp_layout_name(L, o, i);
                switch (d->kind) {
                case JP_K_NUM:
                case JP_K_DEG:
                case JP_K_BOOL:
                    snprintf(tmp, sizeof tmp, "%s.%s.%s", jp_lowner_name[o], base, d->key);
                    emit(ctx, tmp);
                    n++;
                    break;
                case JP_K_VEC:
                    for (int c = 0; c < 3; c++) {
                        snprintf(tmp, sizeof tmp, "%s.%s.%s.%c", jp_lowner_name[o], base, d->key,
                                 'x' + c);
                        emit(ctx, tmp);
                        n++;
                    }
                    break;
                case JP_K_LIST:
                case JP_K_LIST_DEG:
                    for (int e = 0; e < L->vane[i].n_table; e++) {
                        snprintf(tmp, sizeof tmp, "%s.%s.%s.%d", jp_lowner_name[o], base, d->key,
                                 e);
                        emit(ctx, tmp);
                        n++;
                    }
                    break;
                default:
                    break;
                }
            }
    return n;
}

/* Validation --------------------------------------------------------- */

/* An explicit layout: counts, names, references, unit vectors, ranges.
 * The failing key ("duct.NAME.axis", ...) goes into a buffer of the
 * calling thread. */
static _Thread_local char layout_key[JP_NAME_LEN + 48];
#define LFAIL(...)                                                   \
    do {                                                             \
        snprintf(layout_key, sizeof layout_key, __VA_ARGS__);        \
        if (key)                                                     \
            *key = layout_key;                                       \
        return JP_EPARAM;                                            \
    } while (0)
#define LMSG(...) (err ? snprintf(err, errlen, __VA_ARGS__) : 0)

static int unit_vector(const double v[3])
{
    const double n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    return isfinite(n2) && fabs(n2 - 1.0) <= 1e-9;
}

/* a control name: a C identifier, so that [mixer] rows can name it */
static int control_name(const char *s)
{
    if (!(isalpha((unsigned char)s[0]) || s[0] == '_'))
        return 0;
    for (const char *c = s; *c; c++)
        if (!(isalnum((unsigned char)*c) || *c == '_'))
            return 0;
    return 1;
}

static int valid_name(const char *s)
{
    if (!s[0])
        return 0;
    for (const char *c = s; *c; c++)
        if (!(isalnum((unsigned char)*c) || *c == '_' || *c == '-'))
            return 0;
    return 1;
}

/* v (n values, radians for an angle row) within the range of the table
 * row section.key, the same as the twin form's key; 1 (and the message)
 * if not. */
static int layout_range(const char *section, const char *k, const double *v, int n, char *err,
                        size_t errlen)
{
    const struct jp_pdesc *d = &jp_ptable[jp_pdesc_find(section, k)];
    const double sc = d->kind == JP_K_DEG || d->kind == JP_K_LIST_DEG ? 1.0 / DEG : 1.0;
    for (int i = 0; i < n; i++) {
        char which[48] = "";
        if (d->kind == JP_K_VEC)
            snprintf(which, sizeof which, " (%c component)", "xyz"[i]);
        else if (n > 1)
            snprintf(which, sizeof which, " (value %d)", i + 1);
        if (!isfinite(v[i]) || jp_out_of_range(d, v[i] * sc, which, err, errlen)) {
            if (!isfinite(v[i]) && err)
                snprintf(err, errlen, "expected a finite number%s, got %g", which, v[i]);
            return 1;
        }
    }
    return 0;
}

int jp_layout_validate(const struct jp_layout *L, const char **key, char *err,
                           size_t errlen)
{
    if (L->n_ducts < 1 || L->n_ducts > JP_MAX_DUCTS) {
        LMSG("expected 1 to %d [duct.NAME] sections, got %d", JP_MAX_DUCTS, L->n_ducts);
        LFAIL("duct");
    }
    if (L->n_engines < 1 || L->n_engines > JP_MAX_ENGINES) {
        LMSG("expected 1 to %d [engine.NAME] sections, got %d", JP_MAX_ENGINES, L->n_engines);
        LFAIL("engine");
    }
    if (L->n_vanes < 0 || L->n_vanes > JP_MAX_VANES) {
        LMSG("expected at most %d [vane.NAME] sections, got %d", JP_MAX_VANES, L->n_vanes);
        LFAIL("vane");
    }
    if (L->n_controls < 1 || L->n_controls > JP_MAX_CONTROLS) {
        LMSG("expected 1 to %d controls in [controls], got %d", JP_MAX_CONTROLS, L->n_controls);
        LFAIL("controls");
    }
    /* names: valid and unique within their kind */
    for (int o = 0; o < 3; o++)
        for (int i = 0; i < jp_layout_count(L, o); i++) {
            const char *nm = jp_layout_name(L, o, i);
            if (!valid_name(nm)) {
                LMSG("expected a name of letters, digits, '_' or '-', got \"%s\"", nm);
                LFAIL("%s.%s", jp_lowner_name[o], nm);
            }
            if (jp_layout_find(L, o, nm) != i) {
                LMSG("duplicate %s name (two [%s.%s] sections)", jp_lowner_name[o],
                     jp_lowner_name[o], nm);
                LFAIL("%s.%s", jp_lowner_name[o], nm);
            }
        }
    for (int c = 0; c < L->n_controls; c++)
        for (int k = 0; k < c; k++)
            if (!strcmp(L->control[c].name, L->control[k].name)) {
                LMSG("duplicate control name %s", L->control[c].name);
                LFAIL("controls.%s", L->control[c].name);
            }
    /* a control's range: an angle within a half turn either way, a
     * fraction (a throttle, a differential) within +-10 */
    for (int c = 0; c < L->n_controls; c++) {
        const struct jp_control_def *C = &L->control[c];
        const double k = C->is_angle ? 180.0 / M_PI : 1.0, lim = C->is_angle ? 180.0 : 10.0;
        const double lo = C->lo * k, hi = C->hi * k;
        if (!(lo < hi && lo >= -lim * (1 + 1e-12) && hi <= lim * (1 + 1e-12))) {
            LMSG("expected LO < HI within -%g to %g%s, got %.10g, %.10g", lim, lim,
                 C->is_angle ? " deg" : " (a fraction)", lo, hi);
            LFAIL("controls.%s", C->name);
        }
    }
    int drives[JP_MAX_ENGINES] = {0};
    for (int d = 0; d < L->n_ducts; d++) {
        const struct jp_duct_def *D = &L->duct[d];
        if (D->engine < 0 || D->engine >= L->n_engines) {
            LMSG("expected the name of an [engine.NAME] section: the duct has no engine");
            LFAIL("duct.%s.engine", D->name);
        }
        drives[D->engine]++;
        if (layout_range("duct", "position", D->position, 3, err, errlen))
            LFAIL("duct.%s.position", D->name);
        if (!unit_vector(D->axis)) {
            /* the length to enough digits to show why (1.0000001 was "1") */
            LMSG("expected a unit vector (the direction the air leaves the duct), got [%g, %g, "
                 "%g] of length %.12g", D->axis[0], D->axis[1], D->axis[2],
                 sqrt(D->axis[0] * D->axis[0] + D->axis[1] * D->axis[1] + D->axis[2] * D->axis[2]));
            LFAIL("duct.%s.axis", D->name);
        }
        if (D->spin != 1.0 && D->spin != -1.0) {
            LMSG("expected 1 (right-handed about the axis) or -1, got %g", D->spin);
            LFAIL("duct.%s.spin", D->name);
        }
        if (layout_range("duct", "rotor_diameter", &D->rotor_diameter, 1, err, errlen))
            LFAIL("duct.%s.rotor_diameter", D->name);
        if (layout_range("duct", "expansion_ratio", &D->expansion_ratio, 1, err, errlen))
            LFAIL("duct.%s.expansion_ratio", D->name);
        if (layout_range("engine", "duct_efficiency", &D->efficiency, 1, err, errlen))
            LFAIL("duct.%s.efficiency", D->name);
        if (layout_range("duct", "cp_height_max", &D->cp_height_max, 1, err, errlen))
            LFAIL("duct.%s.cp_height_max", D->name);
        if (layout_range("gyro", "inertia", &D->rotor_inertia, 1, err, errlen))
            LFAIL("duct.%s.rotor_inertia", D->name);
        if (!(D->rotor_speed >= 0.0 && D->rotor_speed <= 1e5)) {
            LMSG("expected a number in [0, 1e5] rad/s, got %g", D->rotor_speed);
            LFAIL("duct.%s.rotor_speed", D->name);
        }
        if ((D->rotor_inertia > 0.0 || D->reaction_torque)
            && !(D->rotor_speed > 0.0 && D->rotor_speed <= 1e5)) {
            LMSG("expected a number in (0, 1e5] rad/s (the rotor's inertia or torque needs its "
                 "speed), got %g", D->rotor_speed);
            LFAIL("duct.%s.rotor_speed", D->name);
        }
    }
    for (int e = 0; e < L->n_engines; e++) {
        const struct jp_engine_def *E = &L->engine[e];
        if (!drives[e]) {
            LMSG("the engine drives no duct (no [duct.NAME] has engine = %s)", E->name);
            LFAIL("engine.%s", E->name);
        }
        if (layout_range("engine", "power_max", &E->power_max, 1, err, errlen))
            LFAIL("engine.%s.power_max", E->name);
        if (layout_range("engine", "time_constant", &E->time_constant, 1, err, errlen))
            LFAIL("engine.%s.time_constant", E->name);
    }
    for (int v = 0; v < L->n_vanes; v++) {
        const struct jp_vane_def *V = &L->vane[v];
        if (V->duct < 0 || V->duct >= L->n_ducts) {
            LMSG("expected the name of a [duct.NAME] section: the vane is attached to no duct");
            LFAIL("vane.%s.duct", V->name);
        }
        if (!unit_vector(V->lift)) {
            LMSG("expected a unit vector (the direction of its lift), got [%g, %g, %g]",
                 V->lift[0], V->lift[1], V->lift[2]);
            LFAIL("vane.%s.lift", V->name);
        }
        if (layout_range("vane.roll", "area", &V->area, 1, err, errlen))
            LFAIL("vane.%s.area", V->name);
        if (layout_range("vane.roll", "factor", &V->factor, 1, err, errlen))
            LFAIL("vane.%s.factor", V->name);
        if (layout_range("vane.roll", "offset", V->offset, 3, err, errlen))
            LFAIL("vane.%s.offset", V->name);
        if (V->n_table < 2 || V->n_table > JP_MAX_TABLE) {
            LMSG("expected 2 to %d table points, got %d", JP_MAX_TABLE, V->n_table);
            LFAIL("vane.%s.deflection", V->name);
        }
        if (V->deflection[0] != 0.0) {
            LMSG("expected the table to start at 0 deg, got %g deg", V->deflection[0] * 180 / M_PI);
            LFAIL("vane.%s.deflection", V->name);
        }
        if (V->cl[0] != 0.0) {
            LMSG("expected CL = 0 at 0 deg (CL is odd in deflection), got %g", V->cl[0]);
            LFAIL("vane.%s.cl", V->name);
        }
        if (layout_range("vanes", "deflection", V->deflection, V->n_table, err, errlen))
            LFAIL("vane.%s.deflection", V->name);
        for (int i = 1; i < V->n_table; i++)
            if (!(V->deflection[i] > V->deflection[i - 1])) {
                LMSG("expected strictly increasing deflections");
                LFAIL("vane.%s.deflection", V->name);
            }
        if (layout_range("vanes", "cl", V->cl, V->n_table, err, errlen))
            LFAIL("vane.%s.cl", V->name);
        if (layout_range("vanes", "cd", V->cd, V->n_table, err, errlen))
            LFAIL("vane.%s.cd", V->name);
        if (!(V->max_deflection > 0.0
              && V->max_deflection <= V->deflection[V->n_table - 1] * (1.0 + 1e-12))) {
            LMSG("expected a positive number at most the table's last deflection");
            LFAIL("vane.%s.max_deflection", V->name);
        }
    }
    for (int c = 0; c < L->n_controls; c++) {
        const struct jp_control_def *C = &L->control[c];
        if (!control_name(C->name)) {
            LMSG("expected a control name of letters, digits and '_', not starting with a "
                 "digit (it appears in [mixer] sums), got \"%s\"", C->name);
            LFAIL("controls.%s", C->name);
        }
        if (C->axis < JP_AXIS_ROLL || C->axis > JP_AXIS_NONE || !(C->lo < C->hi)
            || !isfinite(C->lo) || !isfinite(C->hi)) {
            LMSG("expected an axis and a range lo < hi");
            LFAIL("controls.%s", C->name);
        }
        int nv, ne;
        jp_layout_control_drives(L, c, &nv, &ne);
        if (nv + ne == 0) {
            LMSG("the control drives nothing: no [mixer] row uses %s", C->name);
            LFAIL("controls.%s", C->name);
        }
    }
    for (int r = 0; r < L->n_vanes + L->n_engines; r++)
        for (int c = 0; c < L->n_controls; c++)
            if (!isfinite(L->mix[r][c]) || fabs(L->mix[r][c]) > 1e3) {
                LMSG("expected finite coefficients of at most 1e3, got %g", L->mix[r][c]);
                LFAIL("mixer.%s", r < L->n_vanes ? L->vane[r].name
                                                 : L->engine[r - L->n_vanes].name);
            }
    for (int e = 0; e < L->n_engines; e++) {
        int any = 0;
        for (int c = 0; c < L->n_controls; c++)
            any |= L->mix[L->n_vanes + e][c] != 0.0;
        if (!any) {
            LMSG("no [mixer] row drives the engine's throttle");
            LFAIL("mixer.%s", L->engine[e].name);
        }
    }
    return JP_OK;
}

