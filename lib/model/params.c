/* The parameter table: one row per aircraft-file key, shared by the file
 * reader (aircraft.c), named access (jp_params_get/set) and validation.
 * Angles are stored in radians and appear in degrees at the edges; the
 * conversion happens here and nowhere else. */
#include <ctype.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jetpack/params.h"
#include "params_table.h"

#define DEG (M_PI / 180.0)
#define OFF(field) offsetof(struct jp_params, field)

const struct jp_pdesc jp_ptable[] = {
    {"aircraft", "name", JP_K_STR, OFF(name), "", "aircraft name", 0, 0},
    {"mass", "mass", JP_K_NUM, OFF(mass), "kg", "mass", 0.1, 1e5},
    {"mass", "ixx", JP_K_NUM, OFF(ixx), "kg m^2", "moment of inertia about x", 1e-5, 1e7},
    {"mass", "iyy", JP_K_NUM, OFF(iyy), "kg m^2", "moment of inertia about y", 1e-5, 1e7},
    {"mass", "izz", JP_K_NUM, OFF(izz), "kg m^2", "moment of inertia about z", 1e-5, 1e7},
    {"mass", "ixz", JP_K_NUM, OFF(ixz), "kg m^2", "product of inertia int(x z dm)", -1e7, 1e7},
    {"engine", "power_max", JP_K_NUM, OFF(power_max), "W", "maximum shaft power", 1, 1e8},
    {"engine", "time_constant", JP_K_NUM, OFF(time_constant), "s", "engine lag", 1e-3, 100},
    {"engine", "duct_efficiency", JP_K_NUM, OFF(duct_efficiency), "-", "share of power into the air", 0.01, 1},
    {"duct", "rotor_diameter", JP_K_NUM, OFF(rotor_diameter), "m", "rotor diameter", 0.01, 20},
    {"duct", "expansion_ratio", JP_K_NUM, OFF(expansion_ratio), "-", "exit/rotor area ratio", 0.2, 5},
    {"duct", "position", JP_K_VEC, OFF(duct_position), "m", "RH duct quarter chord x, y, z", -50, 50},
    {"duct", "cp_height_max", JP_K_NUM, OFF(cp_height_max), "m", "cap of the CP height", 1e-3, 100},
    {"duct", "local_velocity", JP_K_BOOL, OFF(local_velocity), "", "local duct airspeed", 0, 0},
    {"vanes", "deflection", JP_K_LIST_DEG, OFF(deflection), "deg", "table deflections", 0, 90},
    {"vanes", "cl", JP_K_LIST, OFF(cl), "-", "lift coefficients", -5, 5},
    {"vanes", "cd", JP_K_LIST, OFF(cd), "-", "drag coefficients", 0, 5},
    {"vanes", "max_deflection", JP_K_DEG, OFF(max_deflection), "deg", "vane deflection limit", 0.1, 90},
    {"vane.roll", "area", JP_K_NUM, OFF(vane[JP_VANE_ROLL].area), "m^2", "roll vane area", 0, 100},
    {"vane.roll", "offset", JP_K_VEC, OFF(vane[JP_VANE_ROLL].offset), "m", "roll vane offset", -50, 50},
    {"vane.roll", "factor", JP_K_NUM, OFF(vane[JP_VANE_ROLL].factor), "-", "roll vane factor", 0, 10},
    {"vane.pitch", "area", JP_K_NUM, OFF(vane[JP_VANE_PITCH].area), "m^2", "pitch vane area", 0, 100},
    {"vane.pitch", "offset", JP_K_VEC, OFF(vane[JP_VANE_PITCH].offset), "m", "pitch vane offset", -50, 50},
    {"vane.pitch", "factor", JP_K_NUM, OFF(vane[JP_VANE_PITCH].factor), "-", "pitch vane factor", 0, 10},
    {"vane.yaw", "area", JP_K_NUM, OFF(vane[JP_VANE_YAW].area), "m^2", "yaw vane area", 0, 100},
    {"vane.yaw", "offset", JP_K_VEC, OFF(vane[JP_VANE_YAW].offset), "m", "yaw vane offset", -50, 50},
    {"vane.yaw", "factor", JP_K_NUM, OFF(vane[JP_VANE_YAW].factor), "-", "yaw vane factor", 0, 10},
    {"body", "cda", JP_K_VEC, OFF(body_cda), "m^2", "drag areas x, y, z", 0, 1000},
    {"body", "position", JP_K_VEC, OFF(body_position), "m", "drag centre", -50, 50},
    {"gyro", "inertia", JP_K_NUM, OFF(gyro_inertia), "kg m^2", "rotating inertia", 0, 1e5},
    {"gyro", "speed", JP_K_NUM, OFF(gyro_speed), "rad/s", "rotating speed", -1e5, 1e5},
    {"gear", "stiffness", JP_K_NUM, OFF(gear_stiffness), "N/m", "gear stiffness", 0, 1e10},
    {"gear", "damping", JP_K_NUM, OFF(gear_damping), "N s/m", "gear damping", 0, 1e9},
    {"gear", "friction", JP_K_NUM, OFF(gear_friction), "N s/m", "sliding damper", 0, 1e9},
    {"gear", "point", JP_K_POINTS, OFF(gear_point), "m", "contact point x, y, z", -50, 50},
    {"controller", "rate_gain_roll", JP_K_NUM, OFF(ctl_rate[0]), "s", "roll-rate gain", 0, 1e3},
    {"controller", "rate_gain_pitch", JP_K_NUM, OFF(ctl_rate[1]), "s", "pitch-rate gain", 0, 1e3},
    {"controller", "rate_gain_yaw", JP_K_NUM, OFF(ctl_rate[2]), "s", "yaw-rate gain", 0, 1e3},
    {"controller", "climb_gain", JP_K_NUM, OFF(ctl_climb), "s/m", "climb-rate gain", 0, 1e3},
    {"controller", "attitude_gain_roll", JP_K_NUM, OFF(ctl_attitude[0]), "1/s", "roll attitude gain", 0, 1e3},
    {"controller", "attitude_gain_pitch", JP_K_NUM, OFF(ctl_attitude[1]), "1/s", "pitch attitude gain", 0, 1e3},
    {"controller", "inner_gain_roll", JP_K_NUM, OFF(ctl_inner[0]), "s", "inner roll-rate gain", 0, 1e3},
    {"controller", "inner_gain_pitch", JP_K_NUM, OFF(ctl_inner[1]), "s", "inner pitch-rate gain", 0, 1e3},
    {"controller", "rate_limit", JP_K_DEG, OFF(ctl_rate_limit), "deg/s", "rate-target limit", 0.1, 1e4},
    {"controller", "actuator_time_constant", JP_K_NUM, OFF(ctl_actuator_tau), "s", "vane lag", 0, 10},
    {"environment", "density", JP_K_NUM, OFF(density), "kg/m^3", "air density", 1e-3, 10},
    {"environment", "gravity", JP_K_NUM, OFF(gravity), "m/s^2", "gravity", 0, 100},
    {"environment", "wind", JP_K_VEC, OFF(wind), "m/s", "wind, earth axes", -200, 200},
    {"environment", "ground", JP_K_NUM, OFF(ground), "m", "ground height, earth z down", -1e5, 1e5},
};
const int jp_ptable_n = (int)(sizeof jp_ptable / sizeof jp_ptable[0]);

const char *const jp_psections[] = {"aircraft", "mass", "engine", "duct", "vanes", "vane.roll",
                                    "vane.pitch", "vane.yaw", "body", "gyro", "gear",
                                    "controller", "environment"};
const int jp_psections_n = (int)(sizeof jp_psections / sizeof jp_psections[0]);

double *jp_pfield(struct jp_params *p, const struct jp_pdesc *d)
{
    return (double *)((char *)p + d->offset);
}

int jp_pdesc_find(const char *section, const char *key)
{
    for (int i = 0; i < jp_ptable_n; i++)
        if (strcmp(jp_ptable[i].section, section) == 0 && strcmp(jp_ptable[i].key, key) == 0)
            return i;
    return -1;
}

/* A resolved parameter name: which table row, which element of a list or
 * point (or -1) and which component x/y/z (or -1). */
struct pref {
    const struct jp_pdesc *d;
    int index;
    int comp;
};

static int parse_comp(const char *s)
{
    if (s[0] && !s[1]) {
        if (s[0] == 'x')
            return 0;
        if (s[0] == 'y')
            return 1;
        if (s[0] == 'z')
            return 2;
    }
    return -1;
}

static int parse_index(const char *s, const char **end)
{
    if (*s < '0' || *s > '9')
        return -1;
    char *e;
    const long v = strtol(s, &e, 10);
    *end = e;
    return v > 1000 ? -1 : (int)v;
}

/* Resolves name against the table; returns 0 on success. */
static int resolve(const char *name, struct pref *r)
{
    for (int i = 0; i < jp_ptable_n; i++) {
        const struct jp_pdesc *d = &jp_ptable[i];
        const size_t ls = strlen(d->section), lk = strlen(d->key);
        if (strncmp(name, d->section, ls) != 0 || name[ls] != '.'
            || strncmp(name + ls + 1, d->key, lk) != 0)
            continue;
        const char *rest = name + ls + 1 + lk;
        r->d = d;
        r->index = -1;
        r->comp = -1;
        switch (d->kind) {
        case JP_K_NUM:
        case JP_K_DEG:
        case JP_K_BOOL:
            if (*rest == '\0')
                return 0;
            break;
        case JP_K_VEC:
            if (*rest == '.' && (r->comp = parse_comp(rest + 1)) >= 0)
                return 0;
            break;
        case JP_K_LIST:
        case JP_K_LIST_DEG: {
            const char *e;
            if (*rest == '.' && (r->index = parse_index(rest + 1, &e)) >= 0 && *e == '\0')
                return 0;
            break;
        }
        case JP_K_POINTS: {
            const char *e;
            if (*rest == '.' && (r->index = parse_index(rest + 1, &e)) >= 0 && *e == '.'
                && (r->comp = parse_comp(e + 1)) >= 0)
                return 0;
            break;
        }
        default:
            break;
        }
    }
    return -1;
}

static double *element(struct jp_params *p, const struct pref *r)
{
    double *f = jp_pfield(p, r->d);
    switch (r->d->kind) {
    case JP_K_VEC:
        return f + r->comp;
    case JP_K_LIST:
    case JP_K_LIST_DEG:
        return f + r->index;
    case JP_K_POINTS:
        return f + 3 * r->index + r->comp;
    default:
        return f;
    }
}

/* Whether a table row is one of p's parameters: an explicit layout has no
 * twin-form keys, except duct.local_velocity. */
static int row_used(const struct jp_params *p, const struct jp_pdesc *d)
{
    return !p->explicit_layout || !jp_pdesc_twin_only(d);
}

static int index_ok(const struct jp_params *p, const struct pref *r)
{
    if (!row_used(p, r->d))
        return 0;
    if (r->d->kind == JP_K_LIST || r->d->kind == JP_K_LIST_DEG)
        return r->index < p->n_table;
    if (r->d->kind == JP_K_POINTS)
        return r->index < p->n_gear;
    return 1;
}

int jp_param_value_check(const char *name, int kind, double value, char *err, size_t errlen)
{
    if (!isfinite(value)) {
        if (err)
            snprintf(err, errlen, "parameter '%s': expected a finite number, got %g", name, value);
        return JP_EPARAM;
    }
    if (kind == JP_K_BOOL && value != 0.0 && value != 1.0) {
        if (err)
            snprintf(err, errlen, "parameter '%s': expected 0 or 1, got %g", name, value);
        return JP_EPARAM;
    }
    return JP_OK;
}

int jp_params_get(const struct jp_params *p, const char *name, double *value)
{
    struct pref r;
    if (p->explicit_layout && jp_layout_param_get(&p->layout, name, value) == JP_OK)
        return JP_OK;
    if (resolve(name, &r) != 0 || !index_ok(p, &r))
        return JP_ENOTFOUND;
    if (r.d->kind == JP_K_BOOL) {
        *value = *(const int *)((const char *)p + r.d->offset) ? 1.0 : 0.0;
        return JP_OK;
    }
    const double v = *element((struct jp_params *)p, &r);
    *value = (r.d->kind == JP_K_DEG || r.d->kind == JP_K_LIST_DEG) ? v / DEG : v;
    return JP_OK;
}

int jp_params_set(struct jp_params *p, const char *name, double value, char *err, size_t errlen)
{
    struct pref r;
    if (p->explicit_layout) {
        const int st = jp_layout_param_set(&p->layout, name, value, err, errlen);
        if (st != JP_ENOTFOUND)
            return st;
    }
    if (resolve(name, &r) != 0 || !row_used(p, r.d)) {
        if (err)
            snprintf(err, errlen, "unknown parameter '%s'", name);
        return JP_ENOTFOUND;
    }
    if (!index_ok(p, &r)) {
        if (err)
            snprintf(err, errlen, "parameter '%s': index %d out of range (the list has %d)",
                     name, r.index, r.d->kind == JP_K_POINTS ? p->n_gear : p->n_table);
        return JP_EPARAM;
    }
    if (jp_param_value_check(name, r.d->kind, value, err, errlen) != JP_OK)
        return JP_EPARAM;
    if (r.d->kind == JP_K_BOOL) {
        *(int *)((char *)p + r.d->offset) = value != 0.0;
        return JP_OK;
    }
    *element(p, &r) = (r.d->kind == JP_K_DEG || r.d->kind == JP_K_LIST_DEG) ? value * DEG : value;
    return JP_OK;
}

const char *jp_params_unit(const char *name)
{
    struct pref r;
    if (resolve(name, &r) != 0)
        return jp_layout_param_unit(name);
    return r.d->unit;
}

int jp_params_range(const char *name, double *lo, double *hi)
{
    struct pref r;
    if (resolve(name, &r) != 0)
        return jp_layout_param_range(name, lo, hi);
    if (r.d->lo == 0.0 && r.d->hi == 0.0)
        return JP_ENOTFOUND;
    *lo = r.d->lo;
    *hi = r.d->hi;
    return JP_OK;
}

struct names_out {
    const char **names;
    int cap, n;
    char *buf;
    size_t buflen, used;
    int full;
};

static void names_emit(void *ctx, const char *name)
{
    struct names_out *o = ctx;
    const size_t len = strlen(name) + 1;
    if (o->n < o->cap) {
        /* once buf is full every later name is NULL: never a slot left
         * unwritten, nor a shorter later name where a longer one failed */
        if (!o->full && o->used + len <= o->buflen) {
            memcpy(o->buf + o->used, name, len);
            o->names[o->n] = o->buf + o->used;
            o->used += len;
        } else {
            o->full = 1;
            o->names[o->n] = NULL;
        }
    }
    o->n++;
}

int jp_params_names(const struct jp_params *p, const char **names, int cap, char *buf,
                    size_t buflen)
{
    static const char xyz[] = "xyz";
    struct names_out o = {names, cap, 0, buf, buflen, 0, 0};
    char tmp[128];
    for (int i = 0; i < jp_ptable_n; i++) {
        const struct jp_pdesc *d = &jp_ptable[i];
        if (!row_used(p, d))
            continue;
        switch (d->kind) {
        case JP_K_NUM:
        case JP_K_DEG:
        case JP_K_BOOL:
            snprintf(tmp, sizeof tmp, "%s.%s", d->section, d->key);
            names_emit(&o, tmp);
            break;
        case JP_K_VEC:
            for (int c = 0; c < 3; c++) {
                snprintf(tmp, sizeof tmp, "%s.%s.%c", d->section, d->key, xyz[c]);
                names_emit(&o, tmp);
            }
            break;
        case JP_K_LIST:
        case JP_K_LIST_DEG:
            for (int k = 0; k < p->n_table; k++) {
                snprintf(tmp, sizeof tmp, "%s.%s.%d", d->section, d->key, k);
                names_emit(&o, tmp);
            }
            break;
        case JP_K_POINTS:
            for (int k = 0; k < p->n_gear; k++)
                for (int c = 0; c < 3; c++) {
                    snprintf(tmp, sizeof tmp, "%s.%s.%d.%c", d->section, d->key, k, xyz[c]);
                    names_emit(&o, tmp);
                }
            break;
        default:
            break;
        }
    }
    if (p->explicit_layout)
        jp_layout_param_names(&p->layout, names_emit, &o);
    return o.n;
}

static int edit_distance(const char *a, const char *b)
{
    int prev[128], cur[128];
    const int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 126 || lb > 126)
        return 1000;
    for (int j = 0; j <= lb; j++)
        prev[j] = j;
    for (int i = 1; i <= la; i++) {
        cur[0] = i;
        for (int j = 1; j <= lb; j++) {
            int v = prev[j - 1] + (a[i - 1] != b[j - 1]);
            if (prev[j] + 1 < v)
                v = prev[j] + 1;
            if (cur[j - 1] + 1 < v)
                v = cur[j - 1] + 1;
            cur[j] = v;
        }
        memcpy(prev, cur, sizeof(int) * (size_t)(lb + 1));
    }
    return prev[lb];
}

void jp_params_suggest(const struct jp_params *p, const char *name, char *out, size_t outlen)
{
    out[0] = '\0';
    const int total = jp_params_names(p, NULL, 0, NULL, 0);
    const char **names = malloc(sizeof *names * (size_t)total);
    char *buf = malloc((size_t)total * 128);
    if (!names || !buf) {
        free(names);
        free(buf);
        return;
    }
    const int n = jp_params_names(p, names, total, buf, (size_t)total * 128);
    int best[3] = {-1, -1, -1}, bd[3] = {1 << 30, 1 << 30, 1 << 30};
    for (int i = 0; i < n; i++) {
        const int dist = edit_distance(name, names[i]);
        for (int k = 0; k < 3; k++) {
            if (dist < bd[k]) {
                for (int j = 2; j > k; j--) {
                    bd[j] = bd[j - 1];
                    best[j] = best[j - 1];
                }
                bd[k] = dist;
                best[k] = i;
                break;
            }
        }
    }
    size_t used = 0;
    for (int k = 0; k < 3 && best[k] >= 0; k++) {
        const int w = snprintf(out + used, outlen - used, "%s%s", k ? ", " : "", names[best[k]]);
        if (w < 0 || (size_t)w >= outlen - used)
            break;
        used += (size_t)w;
    }
    free(names);
    free(buf);
}

/* validation ---------------------------------------------------------- */

#define FAIL(k, ...)                                 \
    do {                                             \
        if (key)                                     \
            *key = (k);                              \
        if (err)                                     \
            snprintf(err, errlen, __VA_ARGS__);      \
        return JP_EPARAM;                            \
    } while (0)

#define POSITIVE(field, k, unit)                                                    \
    if (!(p->field > 0.0) || !isfinite(p->field))                                   \
    FAIL(k, "expected a positive number (%s), got %g", unit, p->field)
#define NONNEG(field, k, unit)                                                      \
    if (!(p->field >= 0.0) || !isfinite(p->field))                                  \
    FAIL(k, "expected a number >= 0 (%s), got %g", unit, p->field)
#define FINITE(field, k)                                                            \
    if (!isfinite(p->field))                                                        \
    FAIL(k, "expected a finite number, got %g", p->field)

/* Whether x (in the file's units) lies in row d's plausible range; if not,
 * the message (which names the component or element, if any). */
int jp_out_of_range(const struct jp_pdesc *d, double x, const char *which, char *err,
                    size_t errlen)
{
    if (x >= d->lo && x <= d->hi)
        return 0;
    const int unitless = !d->unit[0] || !strcmp(d->unit, "-");
    if (err)
        snprintf(err, errlen,
                 "expected a number in [%g, %g]%s%s%s (the plausible range for a "
                 "ducted-fan VTOL aircraft of 1 kg to 10 t), got %g",
                 d->lo, d->hi, unitless ? "" : " ", unitless ? "" : d->unit, which, x);
    return 1;
}

/* The sections only the twin form uses. */
int jp_twin_only(const char *section)
{
    return !strcmp(section, "engine") || !strcmp(section, "duct") || !strcmp(section, "vanes")
        || !strncmp(section, "vane.", 5);
}

int jp_pdesc_twin_only(const struct jp_pdesc *d)
{
    return jp_twin_only(d->section) && strcmp(d->key, "local_velocity");
}

/* Every number of the table within its plausible range; the key named. */
static int check_ranges(const struct jp_params *p, const char **key, char *err, size_t errlen)
{
    static char name[64]; /* the key of the failure; one table, so one name a time is enough */
    for (int r = 0; r < jp_ptable_n; r++) {
        const struct jp_pdesc *d = &jp_ptable[r];
        int n;
        switch (d->kind) {
        case JP_K_NUM:
        case JP_K_DEG: n = 1; break;
        case JP_K_VEC: n = 3; break;
        case JP_K_LIST:
        case JP_K_LIST_DEG: n = p->n_table; break;
        case JP_K_POINTS: n = 3 * p->n_gear; break;
        default: continue;
        }
        if (n < 0 || n > 3 * JP_MAX_GEAR)
            continue; /* counts are checked below */
        if (p->explicit_layout && jp_pdesc_twin_only(d))
            continue; /* an explicit layout does not use them */
        const double sc = d->kind == JP_K_DEG || d->kind == JP_K_LIST_DEG ? 1.0 / DEG : 1.0;
        const double *v = jp_pfield((struct jp_params *)p, d);
        for (int i = 0; i < n; i++) {
            const double x = v[i] * sc;
            if (x >= d->lo && x <= d->hi)
                continue;
            if (key) {
                snprintf(name, sizeof name, "%s.%s", d->section, d->key);
                *key = name;
            }
            char which[48] = "";
            if (d->kind == JP_K_VEC)
                snprintf(which, sizeof which, " (%c component)", "xyz"[i]);
            else if (d->kind == JP_K_LIST || d->kind == JP_K_LIST_DEG)
                snprintf(which, sizeof which, " (value %d)", i + 1);
            else if (d->kind == JP_K_POINTS)
                snprintf(which, sizeof which, " (point %d, %c)", i / 3 + 1, "xyz"[i % 3]);
            jp_out_of_range(d, x, which, err, errlen);
            return JP_EPARAM;
        }
    }
    return JP_OK;
}

int jp_params_validate(const struct jp_params *p, const char **key, char *err, size_t errlen)
{
    if (check_ranges(p, key, err, errlen) != JP_OK)
        return JP_EPARAM;
    POSITIVE(mass, "mass.mass", "kg");
    POSITIVE(ixx, "mass.ixx", "kg m^2");
    POSITIVE(iyy, "mass.iyy", "kg m^2");
    POSITIVE(izz, "mass.izz", "kg m^2");
    FINITE(ixz, "mass.ixz");
    {
        /* principal inertias: Iyy, and the eigenvalues of the x-z block */
        const double mean = 0.5 * (p->ixx + p->izz);
        const double rad = hypot(0.5 * (p->ixx - p->izz), p->ixz);
        const double I1 = mean + rad, I2 = p->iyy, I3 = mean - rad;
        /* the key to name: the product of inertia when it is what makes the
         * x-z block indefinite; for the triangle inequality the inertia that
         * is too large (of the x-z block: the larger of Ixx, Izz, or Ixz if
         * it is set) */
        if (!(I3 > 0.0))
            FAIL("mass.ixz",
                 "expected a positive definite inertia tensor: Ixx Izz - Ixz^2 = %g <= 0 "
                 "(|Ixz| = %g kg m^2 must be below sqrt(Ixx Izz) = %g)",
                 p->ixx * p->izz - p->ixz * p->ixz, fabs(p->ixz), sqrt(p->ixx * p->izz));
        const char *big = p->ixz != 0.0 ? "mass.ixz" : (p->ixx >= p->izz ? "mass.ixx" : "mass.izz");
        const char *k = I2 > I1 + I3 + 1e-12 * I2 ? "mass.iyy" : big;
        if (I1 > I2 + I3 + 1e-12 * I1 || I2 > I1 + I3 + 1e-12 * I2 || I3 > I1 + I2 + 1e-12 * I1)
            FAIL(k,
                 "principal inertias %g, %g, %g kg m^2 violate the triangle inequality "
                 "(each must be at most the sum of the other two)",
                 I1, I2, I3);
    }
    if (p->explicit_layout) {
        if (jp_layout_validate(&p->layout, key, err, errlen) != JP_OK)
            return JP_EPARAM;
        goto common;
    }
    POSITIVE(power_max, "engine.power_max", "W");
    POSITIVE(time_constant, "engine.time_constant", "s");
    if (!(p->duct_efficiency > 0.0 && p->duct_efficiency <= 1.0))
        FAIL("engine.duct_efficiency", "expected a number in (0, 1], got %g", p->duct_efficiency);
    POSITIVE(rotor_diameter, "duct.rotor_diameter", "m");
    POSITIVE(expansion_ratio, "duct.expansion_ratio", "-");
    for (int i = 0; i < 3; i++)
        FINITE(duct_position[i], "duct.position");
    POSITIVE(cp_height_max, "duct.cp_height_max", "m");
    if (p->n_table < 2 || p->n_table > JP_MAX_TABLE)
        FAIL("vanes.deflection", "expected 2 to %d table points, got %d", JP_MAX_TABLE, p->n_table);
    if (p->deflection[0] != 0.0)
        FAIL("vanes.deflection", "expected the table to start at 0 deg, got %g deg",
             p->deflection[0] / DEG);
    for (int i = 1; i < p->n_table; i++)
        if (!(p->deflection[i] > p->deflection[i - 1]) || !isfinite(p->deflection[i]))
            FAIL("vanes.deflection",
                 "expected strictly increasing deflections, got %g deg after %g deg",
                 p->deflection[i] / DEG, p->deflection[i - 1] / DEG);
    for (int i = 0; i < p->n_table; i++) {
        FINITE(cl[i], "vanes.cl");
        FINITE(cd[i], "vanes.cd");
    }
    if (p->cl[0] != 0.0)
        FAIL("vanes.cl", "expected CL = 0 at 0 deg (CL is odd in deflection), got %g", p->cl[0]);
    POSITIVE(max_deflection, "vanes.max_deflection", "deg");
    if (p->n_table >= 2 && p->max_deflection > p->deflection[p->n_table - 1] * (1.0 + 1e-12))
        FAIL("vanes.max_deflection",
             "expected at most the vane table's last deflection %g deg (beyond it CL and CD "
             "would be held constant), got %g deg",
             p->deflection[p->n_table - 1] / DEG, p->max_deflection / DEG);
    static const char *const vk[JP_NVANE][3] = {
        {"vane.roll.area", "vane.roll.offset", "vane.roll.factor"},
        {"vane.pitch.area", "vane.pitch.offset", "vane.pitch.factor"},
        {"vane.yaw.area", "vane.yaw.offset", "vane.yaw.factor"}};
    for (int k = 0; k < JP_NVANE; k++) {
        NONNEG(vane[k].area, vk[k][0], "m^2");
        for (int i = 0; i < 3; i++)
            FINITE(vane[k].offset[i], vk[k][1]);
        NONNEG(vane[k].factor, vk[k][2], "-");
    }
common:
    for (int i = 0; i < 3; i++) {
        NONNEG(body_cda[i], "body.cda", "m^2");
        FINITE(body_position[i], "body.position");
    }
    NONNEG(gyro_inertia, "gyro.inertia", "kg m^2");
    FINITE(gyro_speed, "gyro.speed");
    NONNEG(gear_stiffness, "gear.stiffness", "N/m");
    NONNEG(gear_damping, "gear.damping", "N s/m");
    NONNEG(gear_friction, "gear.friction", "N s/m");
    if (p->n_gear < 0 || p->n_gear > JP_MAX_GEAR)
        FAIL("gear.point", "expected 0 to %d contact points, got %d", JP_MAX_GEAR, p->n_gear);
    for (int i = 0; i < p->n_gear; i++)
        for (int c = 0; c < 3; c++)
            FINITE(gear_point[i][c], "gear.point");
    static const char *const ck[] = {"controller.rate_gain_roll", "controller.rate_gain_pitch",
                                     "controller.rate_gain_yaw"};
    for (int i = 0; i < 3; i++)
        NONNEG(ctl_rate[i], ck[i], "s");
    NONNEG(ctl_climb, "controller.climb_gain", "s/m");
    NONNEG(ctl_attitude[0], "controller.attitude_gain_roll", "1/s");
    NONNEG(ctl_attitude[1], "controller.attitude_gain_pitch", "1/s");
    NONNEG(ctl_inner[0], "controller.inner_gain_roll", "s");
    NONNEG(ctl_inner[1], "controller.inner_gain_pitch", "s");
    POSITIVE(ctl_rate_limit, "controller.rate_limit", "deg/s");
    NONNEG(ctl_actuator_tau, "controller.actuator_time_constant", "s");
    POSITIVE(density, "environment.density", "kg/m^3");
    NONNEG(gravity, "environment.gravity", "m/s^2");
    for (int i = 0; i < 3; i++)
        FINITE(wind[i], "environment.wind");
    FINITE(ground, "environment.ground");
    if (key)
        *key = NULL;
    return JP_OK;
}
