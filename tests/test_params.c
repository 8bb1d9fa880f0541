/* Named parameter access, derived quantities, and the vane table. */
#include <string.h>

#include <gsl/gsl_interp.h>

#include "check.h"

static void named(void)
{
    struct jp_model *m = check_model("p11");
    double v;
    CHECK(jp_param_get(m, "duct.position.z", &v) == JP_OK && v == 0.25, "duct.position.z %g", v);
    CHECK(jp_param_get(m, "vanes.max_deflection", &v) == JP_OK && fabs(v - 30.0) < 1e-12,
          "max_deflection in degrees: %g", v);
    CHECK(jp_param_get(m, "vanes.cl.3", &v) == JP_OK && v == 0.72, "vanes.cl.3 %g", v);
    CHECK(jp_param_get(m, "vanes.deflection.2", &v) == JP_OK && fabs(v - 10.0) < 1e-12,
          "vanes.deflection.2 %g", v);
    CHECK(jp_param_get(m, "gear.point.2.x", &v) == JP_OK && v == -0.5, "gear.point.2.x %g", v);
    CHECK(jp_param_get(m, "duct.local_velocity", &v) == JP_OK && v == 0.0, "local_velocity");
    CHECK(jp_param_get(m, "vane.pitch.area", &v) == JP_OK && v == 0.06, "vane.pitch.area");
    CHECK(jp_param_get(m, "vanes.cl.7", &v) == JP_ENOTFOUND, "list index out of range");
    CHECK(jp_param_get(m, "duct.position", &v) == JP_ENOTFOUND, "vector needs a component");
    CHECK(jp_param_get(m, "duct.positon.z", &v) == JP_ENOTFOUND, "misspelt");

    char err[512];
    CHECK(jp_param_set(m, "duct.positon.z", 0.1, err, sizeof err) == JP_ENOTFOUND, "unknown");
    CHECK(strstr(err, "duct.position.z") != NULL, "suggests the closest name: %s", err);

    /* a non-physical value leaves the model unchanged */
    CHECK(jp_param_set(m, "mass.mass", -1.0, err, sizeof err) == JP_EPARAM, "negative mass");
    CHECK(strstr(err, "mass.mass") != NULL, "names the key: %s", err);
    CHECK(jp_param_get(m, "mass.mass", &v) == JP_OK && v == 220.0, "unchanged: %g", v);
    CHECK(jp_param_set(m, "mass.izz", 200.0, err, sizeof err) == JP_EPARAM, "triangle");
    CHECK(strstr(err, "triangle") != NULL, "%s", err);

    /* the number of names matches the table */
    const char *names[512];
    char buf[16384];
    const int n = jp_params_names(jp_model_params(m), names, 512, buf, sizeof buf);
    CHECK(n > 60 && n < 512, "%d names", n);
    int found = 0;
    for (int i = 0; i < n; i++) {
        double w;
        CHECK(jp_param_get(m, names[i], &w) == JP_OK, "listed name %s readable", names[i]);
        found += !strcmp(names[i], "vane.yaw.offset.z");
    }
    CHECK(found == 1, "vane.yaw.offset.z listed");
    jp_model_free(m);
}

/* Derived quantities follow a parameter change: rotor area (through the
 * hover power), inverse inertia (through a roll acceleration), vane
 * positions (through a duct move). */
static void derived(void)
{
    struct jp_model *m = check_model("p11");
    char err[256];
    double x[JP_NX], u[JP_NU], xd[JP_NX];
    CHECK(jp_param_set(m, "duct.rotor_diameter", 0.6, err, sizeof err) == JP_OK, "%s", err);
    jp_hover_point(m, 10.0, x, u);
    jp_f(m, x, u, xd, NULL);
    CHECK_ABS(xd[JP_W], 0.0, 1e-9, "hover with the new rotor");
    struct jp_breakdown b;
    jp_f(m, x, u, xd, &b);
    const double Ar = M_PI * 0.36 / 4.0;
    const double Pd = 0.5 * 0.65 * x[JP_PE];
    CHECK_REL(b.duct[0].flow.Td, cbrt(4.0 * 1.225 * Ar * Pd * Pd), 1e-12, "thrust with new Ar");

    /* Ixx from 60 to 90 scales the roll acceleration of a roll vane */
    jp_hover_point(m, 10.0, x, u);
    u[JP_XI] = 0.1;
    jp_f(m, x, u, xd, NULL);
    const double p1 = xd[JP_P];
    CHECK(jp_param_set(m, "mass.ixx", 90.0, err, sizeof err) == JP_OK, "%s", err);
    jp_f(m, x, u, xd, NULL);
    CHECK_REL(xd[JP_P], p1 * 60.0 / 90.0, 1e-12, "inverse inertia recomputed");

    /* moving the duct moves its vanes: the pitch vane arm grows */
    jp_hover_point(m, 10.0, x, u);
    u[JP_ETA] = 0.1;
    jp_f(m, x, u, xd, &b);
    const double Fx = b.vane[JP_VANE_INDEX(0, JP_VANE_PITCH)].F[0], M1 = b.vane[JP_VANE_INDEX(0, JP_VANE_PITCH)].M[1];
    CHECK_REL(M1, 0.85 * Fx, 1e-12, "pitch vane arm 0.85 m");
    CHECK(jp_param_set(m, "duct.position.z", 0.45, err, sizeof err) == JP_OK, "%s", err);
    jp_f(m, x, u, xd, &b);
    CHECK_REL(b.vane[JP_VANE_INDEX(0, JP_VANE_PITCH)].M[1], 1.05 * b.vane[JP_VANE_INDEX(0, JP_VANE_PITCH)].F[0], 1e-12,
              "pitch vane arm 1.05 m after the duct moved");

    /* Ixz: the inertia tensor and its inverse */
    CHECK(jp_param_set(m, "mass.ixz", 5.0, err, sizeof err) == JP_OK, "%s", err);
    jp_hover_point(m, 10.0, x, u);
    u[JP_XI] = 0.1;
    jp_f(m, x, u, xd, &b);
    const double L = b.total.M[0], N = b.total.M[2], Ixx = 90, Izz = 40, Ixz = 5;
    const double det = Ixx * Izz - Ixz * Ixz;
    CHECK_REL(xd[JP_P], (Izz * L + Ixz * N) / det, 1e-12, "p_dot with Ixz");
    CHECK_REL(xd[JP_R], (Ixz * L + Ixx * N) / det, 1e-12, "r_dot with Ixz");
    jp_model_free(m);
}

/* jp_vane_coefficients against GSL's Steffen interpolant of the mirrored
 * table, on a fine grid and at every knot and one ulp either side of it */
static void steffen_against_gsl(const struct jp_model *m)
{
    const struct jp_params *p = jp_model_params(m);
    double cl, cd;
    {
        const int n = p->n_table, nm = 2 * n - 1;
        double tx[2 * JP_MAX_TABLE], tl[2 * JP_MAX_TABLE], td[2 * JP_MAX_TABLE];
        for (int i = 0; i < n; i++) {
            tx[n - 1 - i] = -p->deflection[i];
            tl[n - 1 - i] = -p->cl[i];
            td[n - 1 - i] = p->cd[i];
            tx[n - 1 + i] = p->deflection[i];
            tl[n - 1 + i] = p->cl[i];
            td[n - 1 + i] = p->cd[i];
        }
        tx[n - 1] = tl[n - 1] = 0.0;
        gsl_interp *il = gsl_interp_alloc(gsl_interp_steffen, (size_t)nm);
        gsl_interp *id = gsl_interp_alloc(gsl_interp_steffen, (size_t)nm);
        gsl_interp_init(il, tx, tl, (size_t)nm);
        gsl_interp_init(id, tx, td, (size_t)nm);
        for (double d = -0.52; d <= 0.52; d += 0.0007) {
            jp_vane_coefficients(m, d, &cl, &cd);
            CHECK_ABS(cl, gsl_interp_eval(il, tx, tl, d, NULL), 1e-15, "CL against GSL's Steffen");
            CHECK_ABS(cd, gsl_interp_eval(id, tx, td, d, NULL), 1e-15, "CD against GSL's Steffen");
        }
        /* at every knot and one ulp either side of it, where the interval
         * (guessed from the spacing and checked, vanes.c) changes */
        for (int i = 1; i + 1 < nm; i++)
            for (int side = -1; side <= 1; side++) {
                const double d = side == 0 ? tx[i] : nextafter(tx[i], side * INFINITY);
                jp_vane_coefficients(m, d, &cl, &cd);
                CHECK_ABS(cl, gsl_interp_eval(il, tx, tl, d, NULL), 1e-15, "CL at a knot and one ulp beside it");
                CHECK_ABS(cd, gsl_interp_eval(id, tx, td, d, NULL), 1e-15, "CD at a knot and one ulp beside it");
            }
        gsl_interp_free(il);
        gsl_interp_free(id);
    }
}

static void vane_table(void)
{
    struct jp_model *m = check_model("p11");
    const struct jp_params *p = jp_model_params(m);
    double cl, cd, cl2, cd2;
    for (int i = 0; i < p->n_table; i++) {
        jp_vane_coefficients(m, p->deflection[i], &cl, &cd);
        CHECK_REL(cl, p->cl[i], 1e-14, "CL at a table point");
        CHECK_REL(cd, p->cd[i], 1e-14, "CD at a table point");
    }
    double prev = -10.0;
    for (double d = -0.6; d <= 0.6; d += 0.001) {
        jp_vane_coefficients(m, d, &cl, &cd);
        jp_vane_coefficients(m, -d, &cl2, &cd2);
        CHECK_ABS(cl2, -cl, 1e-15, "CL odd");
        CHECK_ABS(cd2, cd, 1e-15, "CD even");
        CHECK(cl >= prev, "CL monotone: %g after %g at %g", cl, prev, d);
        prev = cl;
    }
    /* the interval cubics f evaluates are GSL's Steffen interpolant of the
     * mirrored table (model.c takes them from it): the table's 5 deg steps
     * (the interval guessed from the spacing), and with one point moved
     * (2 deg instead of 5: bisection) */
    steffen_against_gsl(m);
    char err[256];
    CHECK(jp_param_set(m, "vanes.deflection.1", 2.0, err, sizeof err) == JP_OK, "%s", err);
    steffen_against_gsl(m);
    jp_param_set(m, "vanes.deflection.1", 5.0, err, sizeof err);
    jp_vane_coefficients(m, 0.7, &cl, &cd);
    CHECK(cl == 1.15 && cd == 0.42, "held end values %g %g", cl, cd);
    /* C1 at zero: no slope kink of CD */
    const double h = 1e-6;
    double c0, cp, cm, l0;
    jp_vane_coefficients(m, 0.0, &l0, &c0);
    jp_vane_coefficients(m, h, &cl, &cp);
    jp_vane_coefficients(m, -h, &cl, &cm);
    CHECK(fabs((cp - c0) / h) < 1e-4, "CD slope at 0+: %g", (cp - c0) / h);
    CHECK(fabs((c0 - cm) / h) < 1e-4, "CD slope at 0-: %g", (c0 - cm) / h);
    jp_model_free(m);
}

static void documented_names(struct jp_params p, char docs[][64], int n);

/* p11 written as an explicit layout (tests/aircraft/p11-explicit.ini) */
static struct jp_params explicit_p11(void)
{
    struct jp_params p;
    char err[4096];
    if (jp_aircraft_load(JP_TEST_DATA_DIR "/p11-explicit.ini", NULL, 0, &p, err, sizeof err)
        != JP_OK) {
        fprintf(stderr, "p11-explicit.ini: %s\n", err);
        exit(1);
    }
    return p;
}

/* doc/aircraft-files.md lists every numeric key with the loader's range and
 * unit, and the loader has no numeric key the page does not list. */
static void documented_ranges(void)
{
    FILE *fp = fopen(JP_TEST_DOC_DIR "/aircraft-files.md", "r");
    CHECK(fp != NULL, "doc/aircraft-files.md");
    if (!fp)
        return;
    char line[512], docs[128][64];
    int n = 0;
    while (fgets(line, sizeof line, fp)) {
        char key[64], unit[32], lo_s[32], hi_s[32];
        if (sscanf(line, "| `%63[^`]` | %31[^|] | %*[^|] | %31[^ |] | %31[^ |] |", key, unit, lo_s,
                   hi_s) != 4)
            continue;
        char *e = unit + strlen(unit);
        while (e > unit && e[-1] == ' ')
            *--e = '\0';
        char name[80];
        const char *forms[] = {"%s", "%s.x", "%s.0", "%s.0.x"};
        int found = 0;
        double lo = 0, hi = 0;
        for (int f = 0; f < 4 && !found; f++) {
            snprintf(name, sizeof name, forms[f], key);
            found = jp_params_range(name, &lo, &hi) == JP_OK;
        }
        CHECK(found, "doc/aircraft-files.md lists '%s', which the loader has no range for", key);
        if (!found)
            continue;
        CHECK(lo == strtod(lo_s, NULL) && hi == strtod(hi_s, NULL),
              "%s: documented [%s, %s], loader [%g, %g]", key, lo_s, hi_s, lo, hi);
        const char *u = jp_params_unit(name);
        CHECK(u && (!strcmp(u, unit) || (!u[0] && !strcmp(unit, "-"))), "%s: unit '%s' documented, '%s' loaded",
              key, unit, u ? u : "?");
        if (n < 128)
            snprintf(docs[n++], sizeof docs[0], "%s", key);
    }
    fclose(fp);
    CHECK(n > 40, "doc/aircraft-files.md has %d keys", n);
    /* the reverse: every numeric parameter of p11, and of p11 as an
     * explicit layout (instance names read as NAME), is documented */
    for (int form = 0; form < 2; form++)
        documented_names(form ? explicit_p11() : check_params("p11"), docs, n);
}

/* every numeric parameter of p documented; just beyond its range refused */
static void documented_names(struct jp_params p, char docs[][64], int n)
{
    const char *names[2048];
    static char buf[2048 * 64];
    const int nn = jp_params_names(&p, names, 2048, buf, sizeof buf);
    CHECK(nn <= 2048, "%d names", nn);
    for (int i = 0; i < nn && i < 2048; i++) {
        double lo, hi;
        if (jp_params_range(names[i], &lo, &hi) != JP_OK)
            continue; /* text or boolean */
        char generic[128];
        snprintf(generic, sizeof generic, "%s", names[i]);
        const char *owners[] = {"duct.", "engine.", "vane."};
        for (int o = 0; o < 3 && p.explicit_layout; o++) {
            const size_t lo_ = strlen(owners[o]);
            const char *dot = strchr(names[i] + lo_, '.');
            if (!strncmp(names[i], owners[o], lo_) && dot)
                snprintf(generic, sizeof generic, "%sNAME%s", owners[o], dot);
        }
        int ok = 0;
        for (int k = 0; k < n && !ok; k++) {
            const size_t l = strlen(docs[k]);
            ok = !strncmp(generic, docs[k], l) && (generic[l] == '\0' || generic[l] == '.');
        }
        CHECK(ok, "parameter %s is not in doc/aircraft-files.md", names[i]);
        /* just beyond the range the model refuses it, naming the key */
        struct jp_params q = p;
        const double over = hi > 0 ? hi * 1.5 + 1.0 : 1.0;
        if (jp_params_set(&q, names[i], over, NULL, 0) == JP_OK) {
            const char *key = NULL;
            char err[256];
            CHECK(jp_params_validate(&q, &key, err, sizeof err) == JP_EPARAM && key
                      && !strncmp(names[i], key, strlen(key)),
                  "%s = %g accepted or blamed on %s: %s", names[i], over, key ? key : "-", err);
        }
    }
}

/* jp_params_names with a buffer too small for every name: each names[i]
 * below cap is written, the name itself or NULL from the first that does
 * not fit on (they were skipped and left unwritten, a later shorter name
 * written where a longer one failed), and the count is all of them */
static void names_small_buffer(void)
{
    struct jp_model *m = check_model("p11");
    const struct jp_params *p = jp_model_params(m);
    const char *full[512];
    char big[16384];
    const int n = jp_params_names(p, full, 512, big, sizeof big);
    size_t total = 0;
    for (int i = 0; i < n; i++)
        total += strlen(full[i]) + 1;
    static const char unwritten[] = "unwritten";
    int bad = 0;
    for (size_t len = 0; len <= total && !bad; len++) {
        const char *names[512];
        char buf[16384];
        for (int i = 0; i < 512; i++)
            names[i] = unwritten;
        const int k = jp_params_names(p, names, n, buf, len);
        int nulls = 0;
        size_t fitted = 0;
        for (int i = 0; i < n && !bad; i++) {
            if (names[i] == NULL) {
                nulls = 1;
            } else if (names[i] == unwritten || nulls || strcmp(names[i], full[i]) != 0) {
                CHECK(0, "buffer of %zu bytes: names[%d] is %s (expected %s or NULL, NULL after "
                         "a NULL)", len, i, names[i] == unwritten ? "unwritten" : names[i],
                      full[i]);
                bad = 1;
            } else {
                fitted += strlen(names[i]) + 1;
            }
        }
        CHECK(k == n, "buffer of %zu bytes: count %d, expected %d", len, k, n);
        /* as many as fit: the next name would not have */
        for (int i = 0; i < n && !bad; i++)
            if (names[i] == NULL) {
                CHECK(fitted + strlen(full[i]) + 1 > len, "buffer of %zu bytes: %s fits", len,
                      full[i]);
                break;
            }
    }
    CHECK(!bad, "names with small buffers");
    jp_model_free(m);
}

int main(void)
{
    gsl_set_error_handler_off();
    named();
    names_small_buffer();
    derived();
    vane_table();
    documented_ranges();
    return check_done("test_params");
}
