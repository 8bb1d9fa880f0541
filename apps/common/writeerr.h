/* The errno of each file's first failed write, recorded by the thread
 * that made it (tables.c's line buffers, the standard output), for the
 * message when the file is closed (outfile.c, cli.c).  Internal to the
 * apps' shared modules. */
#ifndef JETPACK_APPS_WRITEERR_H
#define JETPACK_APPS_WRITEERR_H

#include <stdio.h>

/* records e (0: EIO) for fp unless fp has one already */
void cli_note_write_error(FILE *fp, int e);
/* fp's recorded error (0: none), its slot freed: before fp is closed */
int cli_forget_write_error(FILE *fp);
/* the errno to report for a file that failed (see writeerr.c) */
int cli_write_errno(int call_failed, int e_call, int recorded, int e_before);

#endif
