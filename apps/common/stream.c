/* The streamed tables and their writer thread; see stream.h. */
#include "stream.h"
#include "tables.h"
#include "numfmt.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <time.h>
#include <unistd.h>


/* streamed tables ------------------------------------------------------ */

void stream_begin(struct stream *st, FILE *fp, enum cli_format f, int ncol,
                  const char *const *names)
{
    st->fp = fp;
    st->format = f == FMT_JSON ? FMT_JSON : FMT_CSV;
    st->ncol = ncol;
    st->names = names;
    st->nrow = 0;
    st->async = NULL;
    if (st->format == FMT_CSV) {
        for (int i = 0; i < ncol; i++) {
            if (i)
                fputc(',', fp);
            fputs(names[i], fp);
        }
        fputc('\n', fp);
    } else {
        fputs("[\n", fp);
    }
}

/* row number `index` (from 0) of the table, written to st->fp */
static void put_row(const struct stream *st, long index, const double *v)
{
    FILE *fp = st->fp;
    if (st->format == FMT_CSV) {
        /* the row in one stdio call (a history has 35 columns and
         * thousands of rows) */
        struct lbuf l;
        lb_init(&l, fp);
        for (int i = 0; i < st->ncol; i++) {
            char b[NUMFMT_MAX];
            if (i)
                lb_put(&l, ",", 1);
            lb_put(&l, b, (size_t)cli_csv_cell(b, v[i]));
        }
        lb_put(&l, "\n", 1);
        lb_flush(&l);
    } else {
        struct lbuf l;
        lb_init(&l, fp);
        lb_str(&l, index ? ",\n  {" : "  {");
        for (int i = 0; i < st->ncol; i++) {
            lb_json_key(&l, i, st->names[i]);
            lb_json_number(&l, v[i]);
        }
        lb_put(&l, "}", 1);
        lb_flush(&l);
    }
}

/* The writer thread's queue: NBLOCK blocks of BLOCK_ROWS rows.  The
 * caller fills block cur = (head + queued) % NBLOCK, taken when it last
 * submitted, which is never one the writer is on while queued < NBLOCK
 * (the writer takes only queued blocks); it waits when all are queued. */
#define BLOCK_ROWS 128
#define NBLOCK 4
struct stream_async {
    pthread_t thread;
    pthread_mutex_t mu;
    pthread_cond_t cv; /* on every change of queued or done */
    double *rows;      /* NBLOCK * BLOCK_ROWS * ncol */
    int nrows[NBLOCK];
    int head, queued;  /* under mu */
    int cur, fill;     /* the caller's: its block, the rows in it */
    int done;          /* under mu: no more blocks */
    atomic_int failed; /* the writer's ferror so far */
};

static double *block_rows(const struct stream *st, int b)
{
    return st->async->rows + (size_t)b * BLOCK_ROWS * (size_t)st->ncol;
}

static void *writer(void *arg)
{
    struct stream *st = arg;
    struct stream_async *a = st->async;
    long index = 0;
    for (;;) {
        pthread_mutex_lock(&a->mu);
        while (a->queued == 0 && !a->done)
            pthread_cond_wait(&a->cv, &a->mu);
        if (a->queued == 0) {
            pthread_mutex_unlock(&a->mu);
            break;
        }
        const int b = a->head, n = a->nrows[b];
        pthread_mutex_unlock(&a->mu);
        const double *v = block_rows(st, b);
        for (int r = 0; r < n; r++, index++)
            put_row(st, index, v + (size_t)r * (size_t)st->ncol);
        if (ferror(st->fp))
            atomic_store(&a->failed, 1);
        pthread_mutex_lock(&a->mu);
        a->head = (a->head + 1) % NBLOCK;
        a->queued--;
        pthread_cond_broadcast(&a->cv);
        pthread_mutex_unlock(&a->mu);
    }
    return NULL;
}

void stream_async(struct stream *st)
{
    if (st->async || st->nrow > 0)
        return;
    struct stream_async *a = calloc(1, sizeof *a);
    double *rows = calloc((size_t)NBLOCK * BLOCK_ROWS, (size_t)(st->ncol > 0 ? st->ncol : 1) * sizeof *rows);
    const int mu = a && rows && pthread_mutex_init(&a->mu, NULL) == 0;
    const int cv = mu && pthread_cond_init(&a->cv, NULL) == 0;
    if (cv) {
        a->rows = rows;
        atomic_init(&a->failed, 0);
        st->async = a;
        if (pthread_create(&a->thread, NULL, writer, st) == 0)
            return;
        st->async = NULL;
    }
    /* no thread: the stream stays synchronous */
    if (cv)
        pthread_cond_destroy(&a->cv);
    if (mu)
        pthread_mutex_destroy(&a->mu);
    free(rows);
    free(a);
}

/* the caller's filled block to the writer; waits for a free one */
static void submit(struct stream *st)
{
    struct stream_async *a = st->async;
    pthread_mutex_lock(&a->mu);
    a->nrows[(a->head + a->queued) % NBLOCK] = a->fill;
    a->queued++;
    pthread_cond_broadcast(&a->cv);
    while (a->queued == NBLOCK)
        pthread_cond_wait(&a->cv, &a->mu);
    a->cur = (a->head + a->queued) % NBLOCK;
    pthread_mutex_unlock(&a->mu);
    a->fill = 0;
}

void stream_row(struct stream *st, const double *v)
{
    struct stream_async *a = st->async;
    if (!a) {
        put_row(st, st->nrow, v);
    } else {
        memcpy(block_rows(st, a->cur) + (size_t)a->fill * (size_t)st->ncol, v,
               (size_t)st->ncol * sizeof *v);
        if (++a->fill == BLOCK_ROWS)
            submit(st);
    }
    st->nrow++;
}

int stream_failed(const struct stream *st)
{
    return st->async ? atomic_load(&st->async->failed) : ferror(st->fp) != 0;
}

void stream_end(struct stream *st)
{
    struct stream_async *a = st->async;
    if (a) {
        if (a->fill > 0)
            submit(st);
        pthread_mutex_lock(&a->mu);
        a->done = 1;
        pthread_cond_broadcast(&a->cv);
        pthread_mutex_unlock(&a->mu);
        pthread_join(a->thread, NULL);
        pthread_cond_destroy(&a->cv);
        pthread_mutex_destroy(&a->mu);
        free(a->rows);
        free(a);
        st->async = NULL;
    }
    if (st->format == FMT_JSON)
        fputs(st->nrow ? "\n]\n" : "]\n", st->fp);
}
