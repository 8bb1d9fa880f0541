/* The first write error of each file; see writeerr.h. */
#include "writeerr.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>

/* The errno of each file's first failed write, taken right after the
 * fwrite that failed (lb_put_slow, lb_flush: most of what the apps write
 * goes through them), in the thread that made it: by the time the file is
 * closed errno may say something else (an isatty's ENOTTY; errno is per
 * thread, and jp-sim's history is written by a writer thread), and stdio
 * drops the buffer that failed, so the close itself may succeed.  A slot
 * is freed when its file is closed (cli_forget_write_error). */
#define WERR_MAX 16
static struct {
    FILE *fp;
    int err;
} werr[WERR_MAX];
static pthread_mutex_t werr_mu = PTHREAD_MUTEX_INITIALIZER;

void cli_note_write_error(FILE *fp, int e)
{
    if (!e)
        e = EIO;
    pthread_mutex_lock(&werr_mu);
    int slot = -1;
    for (int i = 0; i < WERR_MAX; i++) {
        if (werr[i].fp == fp) {
            slot = -2; /* the first error stays */
            break;
        }
        if (!werr[i].fp && slot == -1)
            slot = i;
    }
    if (slot >= 0) {
        werr[slot].fp = fp;
        werr[slot].err = e;
    }
    pthread_mutex_unlock(&werr_mu);
}

/* fp's recorded error (0: none), its slot freed: before fp is closed */
int cli_forget_write_error(FILE *fp)
{
    int e = 0;
    pthread_mutex_lock(&werr_mu);
    for (int i = 0; i < WERR_MAX; i++)
        if (werr[i].fp == fp) {
            e = werr[i].err;
            werr[i].fp = NULL;
        }
    pthread_mutex_unlock(&werr_mu);
    return e;
}

/* The errno to report for a file that failed: the close's (or flush's)
 * own if that call failed and set one (e_call, errno right after it),
 * else the one recorded at the failed write, else errno as it was before
 * the close (e_before: a failed flush of this thread's, a fputs's, left
 * it), else EIO. */
int cli_write_errno(int call_failed, int e_call, int recorded, int e_before)
{
    if (call_failed && e_call)
        return e_call;
    return recorded ? recorded : e_before ? e_before : EIO;
}

