/* Parameter identification: the free parameters of an aircraft, by their
 * aircraft-file names, that make the model's level-flight trims and flights
 * match measured ones, by weighted least squares (GSL's
 * gsl_multifit_nlinear, trust-region Levenberg-Marquardt, central-difference
 * Jacobian), with the standard errors of the Cramer-Rao bound, the
 * correlations, residual statistics and a warning for combinations the data
 * cannot identify.  Three kinds of data, alone or together: measured trims,
 * a recorded flight (output error: the nonlinear model flown with the
 * recorded commands through its controller, or with the recorded controls
 * open loop, compared sample by sample) and, for equation error, a flight
 * whose every state and control was recorded.  The paper's future work. */
#ifndef JETPACK_IDENTIFY_H
#define JETPACK_IDENTIFY_H

#include "jetpack/export.h"
#include "jetpack/model.h"
#include "jetpack/statefb.h"

#ifdef __cplusplus
extern "C" {
#endif

#define JP_FIT_MAXP 8

/* The measured columns of a trim row: the control commanding pitch (eta
 * for the jetpack; in deg for an angle, else its fraction), the airspeed,
 * the control commanding climb (the throttle) and the pitch-down attitude. */
enum jp_fit_column { JP_FIT_ETA, JP_FIT_AIRSPEED, JP_FIT_THROTTLE, JP_FIT_PITCH_DOWN, JP_FIT_NCOL };

/* "eta_deg", "airspeed_mps", "throttle", "pitch_down_deg": jp-trim's
 * column names for the jetpack. */
JP_API const char *jp_fit_column_name(int col);

/* jp-trim's name of column col for the aircraft of m (the controls by
 * jp_model_control_column: "dpitch" and "throttle" for the quad); writes
 * it to buf (n bytes) and returns it. */
JP_API const char *jp_fit_column_label(const struct jp_model *m, int col, char *buf, size_t n);

struct jp_fit_param {
    char name[96];   /* a parameter name (params.h), in the file's units */
    int bounded;     /* lo, hi apply */
    double lo, hi;
};

/* Which quantity the rows of trim data are given at: the model trims
 * level flight at the row's pitch-down attitude (Figure 12's problem:
 * unknowns airspeed, eta, throttle) or at its airspeed (unknowns pitch,
 * eta, throttle). */
enum jp_fit_operating_point { JP_FIT_BY_PITCH_DOWN = 0, JP_FIT_BY_AIRSPEED = 1 };

/* Measured level-flight trims at given operating points. */
struct jp_trim_data {
    int n;                          /* rows */
    const double *op;               /* n values: the operating point of each row, in deg
                                     * (pitch down) or m/s (airspeed) as `by` says */
    const double *meas[JP_FIT_NCOL];/* n values per measured column, or NULL; the
                                     * operating point's own column must be NULL */
    double sigma[JP_FIT_NCOL];      /* the column's noise (its unit); <= 0: estimated from
                                     * the column's own residuals (jp_fit_all) */
    int by;                         /* enum jp_fit_operating_point (0: pitch down) */
};

/* The measured columns of a recorded flight (jp-sim's history names). */
enum jp_fit_flight_column {
    JP_FF_THETA, JP_FF_Q, JP_FF_U, JP_FF_W, JP_FF_ETA, JP_FF_ALTITUDE, JP_FF_NCOL
};

/* "theta_deg", "q_radps", "u_mps", "w_mps", "eta_deg", "altitude_m";
 * JP_FF_ETA is the control commanding pitch, as in a trim row */
JP_API const char *jp_fit_flight_column_name(int col);

/* jp-sim's name of flight column col for the aircraft of m (the pitch
 * control's column: "dpitch" for the quad). */
JP_API const char *jp_fit_flight_column_label(const struct jp_model *m, int col, char *buf,
                                              size_t n);

/* A recorded flight: samples at t = 0, dt, 2 dt, ... (uniform), the
 * commands the controller was given and measured states. */
struct jp_flight_data {
    int n;                           /* samples */
    double dt;                       /* s */
    int mode;                        /* the controller (control.h): rate or attitude fly
                                      * the commands from the trim at the first pitch
                                      * command; JP_CTL_NONE replays the recorded controls
                                      * open loop from the recorded initial state;
                                      * JP_CTL_STATEFB flies them through statefb */
    const struct jp_statefb *statefb; /* JP_CTL_STATEFB: the controller file's controller
                                      * (statefb.h), made for the base aircraft (it holds
                                      * state and control indices, which every candidate
                                      * shares); its command mode says how roll and pitch
                                      * commands read */
    const double *cmd[4];            /* n values per command axis (roll, pitch, yaw rate,
                                      * climb rate; SI: rad or rad/s, rad/s, m/s), or NULL: 0 */
    const double *ctl[JP_MAX_NU];    /* JP_CTL_NONE: n values per control of the aircraft
                                      * (SI: rad or the fraction) */
    const double *x0;                /* JP_CTL_NONE: the initial state (jp_model_nx: 13 for
                                      * the jetpack, SI) */
    const double *meas[JP_FF_NCOL];  /* n values per measured column, or NULL */
    double sigma[JP_FF_NCOL];        /* noise (the column's unit); <= 0: estimated from the
                                      * column's own residuals */
    int hold;                        /* 0: the commands are linear between samples (a
                                      * sampled smooth command); 1: each holds until the
                                      * next sample (a digital command, a step at a sample) */
};

/* Equation error: the body-acceleration equations of a flight whose every
 * state and control was measured. */
enum jp_fit_ee_column {
    JP_EE_UDOT, JP_EE_VDOT, JP_EE_WDOT, JP_EE_PDOT, JP_EE_QDOT, JP_EE_RDOT, JP_EE_NEQ
};

/* "u_dot_mps2", "v_dot_mps2", "w_dot_mps2", "p_dot_radps2", "q_dot_radps2",
 * "r_dot_radps2" */
JP_API const char *jp_fit_ee_column_name(int col);

/* A flight for the equation-error method: at every sample the whole state
 * and the controls, and optionally the measured state derivatives (e.g.
 * from accelerometers); without them the derivatives are the central
 * differences of the states, at the interior samples.  The residual of
 * equation j at sample k is f(x_k, u_k)_j - xdot_k,j: no simulation, so it
 * is fast, but noise on the states and controls biases it (the
 * errors-in-variables of equation error); it is the fast start for the
 * output-error fit. */
struct jp_state_data {
    int n;                    /* samples (at least 3 without xdot) */
    double dt;                /* s, uniform */
    const double *x;          /* n * nx (jp_model_nx of the aircraft: 13 for the jetpack),
                               * SI (rad, W), sample-major */
    const double *u;          /* n * nu (its controls: 4) */
    const double *xdot;       /* n * nx measured derivatives, or NULL */
    int use[JP_EE_NEQ];       /* the equations fitted (nonzero) */
    double sigma[JP_EE_NEQ];  /* their noise (m/s^2, rad/s^2); <= 0: estimated from the
                               * equation's own residuals */
};

/* All the residual columns of a fit: the trim columns, the flight's, then
 * the equation-error equations. */
#define JP_FIT_NALL (JP_FIT_NCOL + JP_FF_NCOL + JP_EE_NEQ)

enum jp_fit_status {
    JP_FIT_OK = 0,          /* converged */
    JP_FIT_NOT_CONVERGED = 1,
    JP_FIT_EINVAL = 2       /* bad data or parameters: the reason says */
};

/* What the data say of one free parameter at the estimate. */
enum jp_fit_param_status {
    JP_FIT_IDENTIFIED = 0,   /* its standard error holds (as far as the fit's do) */
    JP_FIT_NO_EFFECT,        /* it moves no fitted column: not identifiable from this data;
                              * its estimate is its start, its standard error infinite */
    JP_FIT_COMBINATION,      /* in a combination of parameters the data cannot separate
                              * (result->warning names it): its standard error is large and
                              * its correlations near +-1 */
    JP_FIT_AT_LOWER,         /* held at its lower bound: the optimum lies beyond it; no
                              * standard error (NaN), the others' are with it held there */
    JP_FIT_AT_UPPER          /* likewise at its upper bound */
};

/* "identified", "not_identifiable", "combination", "at_lower_bound",
 * "at_upper_bound" */
JP_API const char *jp_fit_param_status_name(int status);

/* How chi^2 compares with the stated noise. */
enum jp_fit_gof {
    JP_FIT_GOF_UNTESTED = 0, /* a noise was estimated from the residuals: chi^2 is dof by
                              * construction and tests nothing */
    JP_FIT_GOF_CONSISTENT,   /* 0.001 <= p <= 0.999 */
    JP_FIT_GOF_TOO_LARGE,    /* p < 0.001: the residuals are larger than the stated noise
                              * allows: the noise is understated or the model is wrong; the
                              * standard errors do not hold */
    JP_FIT_GOF_TOO_SMALL     /* p > 0.999: smaller than it allows: the noise is overstated or
                              * the samples are not independent; the standard errors are too
                              * large */
};

/* "untested", "consistent", "residuals_too_large", "residuals_too_small" */
JP_API const char *jp_fit_gof_name(int gof);

/* The noise of a column estimated from the residuals needs at least this
 * many degrees of freedom of its own (its rows less their share of the
 * parameters): fewer is refused (give the noise). */
#define JP_FIT_MIN_NOISE_DOF 3
#define JP_FIT_MAXWARN 8

struct jp_fit_result {
    int status;
    char reason[256];
    int np;
    double estimate[JP_FIT_MAXP];
    double std_error[JP_FIT_MAXP];           /* 1 sigma, the Cramer-Rao bound at the estimate
                                              * with the noises given or estimated; INFINITY
                                              * for a parameter with no effect, NaN for one on
                                              * a bound */
    double correlation[JP_FIT_MAXP][JP_FIT_MAXP]; /* NaN where a standard error is not finite */
    int param_status[JP_FIT_MAXP];           /* enum jp_fit_param_status */
    /* residual statistics per column: JP_FIT_NCOL trim columns, the
     * flight's JP_FF_NCOL, then the JP_EE_NEQ equations */
    double rms[JP_FIT_NALL], bias[JP_FIT_NALL], theil[JP_FIT_NALL];
    int n_used[JP_FIT_NALL];
    double sigma[JP_FIT_NALL];                /* the noise each column was weighted by */
    int sigma_estimated[JP_FIT_NALL];         /* 1: estimated from its own residuals */
    double sigma_dof[JP_FIT_NALL];            /* the degrees of freedom of that estimate (its
                                              * rows less their leverage) */
    double chi2;                              /* weighted sum of squares at the estimate */
    int dof;                                  /* residuals less the parameters that have an
                                               * effect and are not held on a bound */
    double p_value;                           /* P(chi^2_dof >= chi2) where every noise was
                                               * given; NaN where one was estimated */
    int gof;                                  /* enum jp_fit_gof */
    int unidentifiable;                       /* 1 if the information matrix is near singular
                                               * (or a parameter has no effect) */
    char warning[512];                        /* which combination, in words */
    int nwarnings;                            /* every warning of the fit, in words: */
    char warnings[JP_FIT_MAXWARN][512];       /* identifiability, bounds, goodness of fit,
                                               * noise estimated from few residuals, coarse
                                               * recorded controls */
    int rejected;                             /* trial steps rejected: parameters out of
                                               * their valid range, no trim, a diverging run */
    int iterations, fevals;
};

/* Fits the free parameters p[0..np-1] of the aircraft base (starting from
 * base's values) to the data.  Returns result->status. */
JP_API int jp_fit_trim(const struct jp_params *base, const struct jp_fit_param *p, int np,
                       const struct jp_trim_data *d, struct jp_fit_result *result);

/* Fits to trims, a flight, or both (either may be NULL): one weighted
 * least-squares problem, each set weighted by its noise. */
JP_API int jp_fit(const struct jp_params *base, const struct jp_fit_param *p, int np,
                  const struct jp_trim_data *trims, const struct jp_flight_data *flight,
                  struct jp_fit_result *result);

/* Fits to any of the three kinds of data (NULL: not used): one weighted
 * least-squares problem.
 *
 * A bounded parameter is fitted through a logistic transformation, so that
 * an optimum inside the bounds is found as if unbounded; one whose
 * optimum lies beyond a bound is held on it (JP_FIT_AT_LOWER/UPPER) and
 * the others refitted.  A trial step whose parameters are not valid, do
 * not trim or do not fly is rejected (the trust region shrinks) and
 * counted in result->rejected; only the start must evaluate.
 *
 * Each column whose noise is not given (sigma <= 0) gets its own, from its
 * residuals: sigma_c^2 = RSS_c / (n_c - h_c), h_c the column's share of
 * the hat matrix's trace (its leverage), iterated with the fit to a fixed
 * point; fewer than JP_FIT_MIN_NOISE_DOF degrees of freedom in a column is
 * refused.  Where every noise is given, chi^2 is tested against its
 * distribution (result->gof, p_value).
 *
 * The standard errors come from the SVD of the weighted Jacobian with
 * unit-norm columns: a parameter whose column is negligible has no effect
 * (JP_FIT_NO_EFFECT, infinite standard error); singular values below
 * 1e-3 of the largest name a combination the data cannot separate.
 * Every such finding is a warning in result->warnings. */
JP_API int jp_fit_all(const struct jp_params *base, const struct jp_fit_param *p, int np,
                      const struct jp_trim_data *trims, const struct jp_flight_data *flight,
                      const struct jp_state_data *states, struct jp_fit_result *result);

/* The model's flight: simulated with the recorded commands from the trim
 * at the first pitch command (attitude) or hover, or open loop with the
 * recorded controls from the recorded initial state (JP_CTL_NONE), sampled at the data's
 * times into pred[col][k] for the flight's measured columns; 0, or -1 with
 * a reason (invalid parameters, no trim, a diverging run). */
JP_API int jp_fit_simulate(const struct jp_params *base, const struct jp_fit_param *p, int np,
                           const double *par, const struct jp_flight_data *f, double **pred,
                           char *why, size_t nwhy);

/* The model's predictions of the measured columns at the data's operating points
 * for parameters par (in p's order), into pred[col][row]; 0, or -1 with a
 * reason if the parameters are invalid or a row does not trim. */
JP_API int jp_fit_predict(const struct jp_params *base, const struct jp_fit_param *p, int np,
                          const double *par, const struct jp_trim_data *d, double **pred,
                          char *why, size_t nwhy);

#ifdef __cplusplus
}
#endif

#endif
