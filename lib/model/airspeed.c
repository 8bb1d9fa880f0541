/* Atmosphere and airspeed: the direction cosine matrix (3) and the airspeed
 * of the CG with wind (39). */
#include <math.h>

#include "internal.h"

void jp_dcm(double phi, double theta, double psi, double C[3][3])
{
    jp_dcm_sc(sin(phi), cos(phi), sin(theta), cos(theta), sin(psi), cos(psi), C);
}

void jp_dcm_sc(double sf, double cf, double st, double ct, double sp, double cp, double C[3][3])
{
    C[0][0] = ct * cp;
    C[0][1] = ct * sp;
    C[0][2] = -st;
    C[1][0] = sf * st * cp - cf * sp;
    C[1][1] = sf * st * sp + cf * cp;
    C[1][2] = sf * ct;
    C[2][0] = cf * st * cp + sf * sp;
    C[2][1] = cf * st * sp - sf * cp;
    C[2][2] = cf * ct;
}

void jp_airspeed(const double wind[3], const double x[JP_NX], const double C[3][3],
                 double V0b[3])
{
    const double *w = wind;
    if (w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0) {
        /* still air: the same bits as below, but for the sign of a zero
         * V0b (x - (+0) is x; -0 - (-0) would be +0) */
        for (int i = 0; i < 3; i++)
            V0b[i] = x[JP_U + i] - 0.0;
        return;
    }
    for (int i = 0; i < 3; i++)
        V0b[i] = x[JP_U + i] - (C[i][0] * w[0] + C[i][1] * w[1] + C[i][2] * w[2]);
}
