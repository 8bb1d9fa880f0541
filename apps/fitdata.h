/* jp-fit's data: the aircraft's column names of measured trims and
 * recorded flights (as jp-trim and jp-sim write them), and the reading of
 * --trim-data and --flight-data into the arrays the fit takes
 * (identify.h).  The files are CSV read by datafile.h's rules (lines,
 * quotes, the header's names once, the field counts); on top of them each
 * cell of a used column must be a finite number within FIT_DATA_MAX (the
 * operating point within jp-trim's --pitch or --speed range, a time within
 * 1e6 s), a known quantity in another unit (eta_rad, time_ms) is refused
 * naming the unit expected, a trim row given twice is refused, a flight's
 * times start at 0 and rise in uniform steps.  Every problem dies (status
 * 2) naming the file, the line, the column and the value. */
#ifndef JETPACK_APPS_FITDATA_H
#define JETPACK_APPS_FITDATA_H

#include "cli.h"

/* A measured value's magnitude at most: beyond any quantity of the model
 * in the data's units (a power of 1e8 W, a position of 1e6 m), so that a
 * cell of 1e300 is an error at its row, not an overflow in the fit. */
#define FIT_DATA_MAX 1e9

#define FIT_NSTATECOLS (JP_MAX_NX + JP_MAX_NU)

/* The data's column names for the aircraft, as jp-trim and jp-sim write
 * them: the controls commanding pitch and climb by their names (eta_deg
 * and throttle for the jetpack, dpitch and throttle for the quad), every
 * state and control of a history (equation error, open-loop replay). */
struct fit_columns {
    char trim[JP_FIT_NCOL][JP_NAME_LEN + 16];
    char flight[JP_FF_NCOL][JP_NAME_LEN + 16];
    int nx, nu, nstate;
    struct {
        char name[JP_NAME_LEN + 16];
        int control, index, required;
        double to_si;
    } state[FIT_NSTATECOLS];
    char state_list[512]; /* "Pe_W, xi_deg, eta_deg, zeta_deg, throttle" for messages */
    const char *trim_known[32]; /* every column jp-trim writes (names held by trimcli:
                                 * the last fit_columns call's aircraft) */
    int n_trim_known;
};

/* The columns of m's data into dc (trim_known: see above). */
void fit_columns(const struct jp_model *m, struct fit_columns *dc);

/* measured trims: the operating point of each row, and the columns it has */
struct fit_trims {
    int n, cap;
    double *pd, *col[JP_FIT_NCOL];
    int has[JP_FIT_NCOL];
};

/* a recorded flight: its times, commands, measured columns and (with
 * states) its states and controls in SI, for equation error and replay */
struct fit_flight {
    int n, cap;
    double *t, *cmd[4], *col[JP_FF_NCOL];
    int has_cmd[4], has[JP_FF_NCOL];
    double *xs, *us;
};

/* a flight's command columns, as a jp-sim command file names them: for the
 * attitude controller and for the rate controller */
extern const char *const fit_att_cmd[4];
extern const char *const fit_rate_cmd[4];

/* --trim-data path, the rows given at the operating point by
 * (JP_FIT_BY_PITCH_DOWN, JP_FIT_BY_AIRSPEED): at least one row. */
void fit_read_trims(const struct cli *c, const struct fit_columns *dc, const char *path, int by,
                    struct fit_trims *D);

/* --flight-data path (jp-sim's history is one: time_s, the cmd_ columns of
 * mode's controller, theta_deg ... altitude_m; with states, every state
 * and control of dc->state): at least 2 samples. */
void fit_read_flight(const struct cli *c, const struct fit_columns *dc, const char *path, int mode,
                     int states, struct fit_flight *F);

void fit_trims_free(struct fit_trims *D);
void fit_flight_free(struct fit_flight *F);

#endif
