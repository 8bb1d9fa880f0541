/* jp-lin's modal table (the modes of each point, one row a mode: its
 * name, kind, track, root, damping, frequencies, times, error bound and
 * dominant states; doc/outputs.md), for the table on stdout and the
 * per-point modes files alike. */
#ifndef JETPACK_APPS_LINMODES_H
#define JETPACK_APPS_LINMODES_H

#include "jetpack/jetpack.h"
#include "tables.h"

#define NMODE_COLS 16

/* A new table with the modal columns. */
struct table *linmodes_table(void);

/* The rows of point P's modes, at airspeed V (m/s) and pitch-down pd
 * (deg) as the point is shown. */
void linmodes_rows(struct table *t, const struct jp_envelope_point *P, double V, double pd);

#endif
