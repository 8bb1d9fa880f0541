/* The streamed table: rows written as they are made, optionally by a
 * writer thread. */
#ifndef JETPACK_APPS_STREAM_H
#define JETPACK_APPS_STREAM_H

#include <stdio.h>

#include "tables.h"

/* A table written row by row as it is made (bounded memory), CSV or JSON
 * (a table format streams as CSV); numbers as in table_print.
 *
 * stream_async hands the rows' text to a writer thread: stream_row then
 * copies the row into a block of rows, and the thread formats and writes
 * the blocks in order while the caller computes the next rows (on a
 * second core, the history's numbers cost no time of the run's).  The
 * bytes are the same as without it.  The rows in flight are bounded (a
 * few blocks); stream_end writes the rest and joins the thread.  Without
 * a thread (pthread_create fails) the stream stays synchronous. */
struct stream_async;
struct stream {
    FILE *fp;
    enum cli_format format;
    int ncol;
    const char *const *names;
    long nrow;
    struct stream_async *async;
};
void stream_begin(struct stream *st, FILE *fp, enum cli_format f, int ncol,
                  const char *const *names);
void stream_async(struct stream *st);
void stream_row(struct stream *st, const double *v);
/* whether a write has failed so far (asynchronously: as far as the
 * writer has come) */
int stream_failed(const struct stream *st);
void stream_end(struct stream *st);

#endif
