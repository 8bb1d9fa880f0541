/* The state-feedback controller's law; see statefb.h.  The file reader
 * is statefb_load.c. */
#include <math.h>
#include <string.h>

#include "jetpack/statefb.h"

#include "statefb_int.h"

/* the interval of V: k and the fraction f along [V_k, V_k+1] (held at the
 * ends); 1 if V is outside [V_1, V_n] of a schedule of two or more points */
static int locate(const struct jp_statefb *fb, double V, int *k, double *f)
{
    const int n = fb->np;
    *f = 0.0;
    if (n == 1 || !(V > fb->V[0])) {
        *k = 0;
        return n > 1 && V < fb->V[0];
    }
    if (V >= fb->V[n - 1]) {
        *k = n - 1;
        return V > fb->V[n - 1];
    }
    int lo = 0, hi = n - 1; /* V[lo] < V < V[hi]... V[lo] <= V */
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        if (fb->V[mid] <= V)
            lo = mid;
        else
            hi = mid;
    }
    *k = lo;
    *f = (V - fb->V[lo]) / (fb->V[lo + 1] - fb->V[lo]);
    return 0;
}

static double lerp(const double *a, size_t stride, int k, double f)
{
    return f == 0.0 ? a[(size_t)k * stride] : (1.0 - f) * a[(size_t)k * stride] + f * a[(size_t)(k + 1) * stride];
}

static int is_angle(int s) { return s == JP_PHI || s == JP_THETA || s == JP_PSI; }

/* a difference of angles into (-pi, pi] */
static double wrap(double d)
{
    d = remainder(d, 2.0 * M_PI);
    return d <= -M_PI ? d + 2.0 * M_PI : d;
}

static double command_value(const struct jp_command *c, int which)
{
    return which == JP_SFB_CMD_ROLL ? c->roll : (which == JP_SFB_CMD_PITCH ? c->pitch : c->yaw_rate);
}

/* the error of state j, x - ref */
static double error_of(const struct jp_statefb *fb, int j, int k, double f, const double *x,
                       const struct jp_command *cmd, double *ref_out)
{
    const int s = fb->state[j];
    const double ref = fb->cmd[j] != JP_SFB_CMD_NONE ? command_value(cmd, fb->cmd[j])
                                                     : lerp(fb->x_trim + j, (size_t)fb->ns, k, f);
    if (ref_out)
        *ref_out = ref;
    const double e = x[s] - ref;
    return is_angle(s) ? wrap(e) : e;
}

double jp_statefb_airspeed(const struct jp_model *m, const double *x, const double *wind)
{
    const double *w = wind ? wind : jp_model_params(m)->wind;
    double C[3][3];
    jp_dcm(x[JP_PHI], x[JP_THETA], x[JP_PSI], C);
    double s = 0.0;
    for (int i = 0; i < 3; i++) {
        const double v = x[JP_U + i] - (C[i][0] * w[0] + C[i][1] * w[1] + C[i][2] * w[2]);
        s += v * v;
    }
    return sqrt(s);
}

int jp_statefb_control_at(const struct jp_statefb *fb, const struct jp_model *m, double V,
                          const double *x, const double *z, const struct jp_command *cmd,
                          double *u)
{
    int k;
    double f;
    const int outside = locate(fb, V, &k, &f);
    const int ns = fb->ns, nz = fb->nz, nu = fb->nu, nc = ns + nz;
    double e[JP_MAX_NX];
    for (int j = 0; j < ns; j++)
        e[j] = error_of(fb, j, k, f, x, cmd, NULL);
    const struct jp_control_def *C = jp_model_layout(m)->control;
    for (int i = 0; i < nu; i++) {
        double v = lerp(fb->u_trim + i, (size_t)nu, k, f);
        const double *K0 = fb->K + ((size_t)k * nu + i) * nc;
        const double *K1 = f != 0.0 ? fb->K + ((size_t)(k + 1) * nu + i) * nc : K0;
        for (int j = 0; j < nc; j++) {
            const double g = f == 0.0 ? K0[j] : (1.0 - f) * K0[j] + f * K1[j];
            v -= g * (j < ns ? e[j] : (z ? z[j - ns] : 0.0));
        }
        u[i] = v < C[i].lo ? C[i].lo : (v > C[i].hi ? C[i].hi : v);
    }
    return outside;
}

int jp_statefb_control(const struct jp_statefb *fb, const struct jp_model *m, const double *x,
                       const double *z, const struct jp_command *cmd, const double *wind,
                       double *u)
{
    return jp_statefb_control_at(fb, m, jp_statefb_airspeed(m, x, wind), x, z, cmd, u);
}

void jp_statefb_integral_terms(const struct jp_statefb *fb, const struct jp_model *m, double V,
                               const double *x, const struct jp_command *cmd, double *dz,
                               double *size)
{
    (void)m;
    int k;
    double f;
    locate(fb, V, &k, &f);
    for (int q = 0; q < fb->nz; q++) {
        const int j = fb->z_state[q];
        if (j < 0) {
            const double c = jp_climb_rate(x);
            dz[q] = cmd->climb_rate - c;
            if (size) { /* the climb rate's terms: sin theta u, sin phi cos theta v, ... w */
                const double st = sin(x[JP_THETA]), ct = cos(x[JP_THETA]);
                size[q] = fabs(cmd->climb_rate) + fabs(st * x[JP_U])
                          + fabs(sin(x[JP_PHI]) * ct * x[JP_V]) + fabs(cos(x[JP_PHI]) * ct * x[JP_W]);
            }
        } else {
            double ref;
            dz[q] = -error_of(fb, j, k, f, x, cmd, &ref);
            if (size)
                size[q] = fabs(ref) + fabs(x[fb->state[j]]);
        }
    }
}

void jp_statefb_integrals(const struct jp_statefb *fb, const struct jp_model *m, double V,
                          const double *x, const struct jp_command *cmd, double *dz)
{
    jp_statefb_integral_terms(fb, m, V, x, cmd, dz, NULL);
}

int jp_statefb_command_mode(const struct jp_statefb *fb)
{
    int rate = 0, att = 0;
    for (int j = 0; j < fb->ns; j++) {
        if (fb->cmd[j] != JP_SFB_CMD_ROLL && fb->cmd[j] != JP_SFB_CMD_PITCH)
            continue;
        if (fb->state[j] == JP_P || fb->state[j] == JP_Q)
            rate++;
        else
            att++;
    }
    return rate && !att ? JP_CTL_RATE : JP_CTL_ATTITUDE;
}

void jp_statefb_command_of_trim(const struct jp_statefb *fb, const double *x,
                                struct jp_command *cmd)
{
    jp_command_of_trim(jp_statefb_command_mode(fb), x, cmd);
    for (int j = 0; j < fb->ns; j++) {
        const double v = x[fb->state[j]];
        switch (fb->cmd[j]) {
        case JP_SFB_CMD_ROLL: cmd->roll = v; break;
        case JP_SFB_CMD_PITCH: cmd->pitch = v; break;
        case JP_SFB_CMD_YAW_RATE: cmd->yaw_rate = v; break;
        default: break;
        }
    }
}

int jp_statefb_outside(const struct jp_statefb *fb, double V)
{
    int k;
    double f;
    return locate(fb, V, &k, &f);
}
