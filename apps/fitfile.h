/* jp-fit's -o FILE: the fitted aircraft file.  It is the input aircraft
 * file (c->aircraft_path) with every key that a --set or a --free names
 * rewritten from the parameters (base with the estimates R->estimate set:
 * the overrides and the estimates, in the digits that read back exactly,
 * numfmt's), each estimate under a comment line with its standard error,
 * status and the data it came from (trim_path and/or flight_path, a
 * control byte of them shown as '?'); every other line as it was.  The
 * text is read back and compared with those parameters one by one before
 * it is written (outfile.h: whole or not at all): a key the file does not
 * hold, or any other difference, dies (status 2) with "-o: ... not
 * written", never writing a file that describes another aircraft.
 *
 * Its home is here, not the library: it writes through the apps' number
 * formatter and their atomic output files, and its comments are jp-fit's. */
#ifndef JETPACK_APPS_FITFILE_H
#define JETPACK_APPS_FITFILE_H

#include "cli.h"

void fit_write_aircraft(const struct cli *c, const struct jp_params *base,
                        const struct jp_fit_param *p, int np, const struct jp_fit_result *R,
                        const char *trim_path, const char *flight_path);

#endif
