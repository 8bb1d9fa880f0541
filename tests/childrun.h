/* For the tests of functions that end the process (cli_die: status 2 and
 * one line on stderr) or that a signal stops: the code run in a forked
 * child, its stderr read through a pipe, its end waited for. */
#ifndef JETPACK_TESTS_CHILDRUN_H
#define JETPACK_TESTS_CHILDRUN_H

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

struct child {
    pid_t pid;
    int err_fd;     /* the read end of the child's stderr */
    int status;     /* waitpid's */
    char err[8192]; /* what the child wrote to stderr */
};

/* forks: 0 in the child (its stderr the pipe), 1 in the parent */
static inline int child_start(struct child *ch)
{
    int fd[2];
    fflush(stdout);
    fflush(stderr);
    if (pipe(fd) != 0) {
        perror("pipe");
        _exit(99);
    }
    ch->pid = fork();
    if (ch->pid < 0) {
        perror("fork");
        _exit(99);
    }
    if (ch->pid == 0) {
        dup2(fd[1], STDERR_FILENO);
        close(fd[0]);
        close(fd[1]);
        return 0;
    }
    close(fd[1]);
    ch->err_fd = fd[0];
    return 1;
}

/* the child's stderr read to its end, and its end waited for */
static inline void child_wait(struct child *ch)
{
    size_t n = 0;
    for (;;) {
        const ssize_t r = read(ch->err_fd, ch->err + n, sizeof ch->err - 1 - n);
        if (r > 0 && (n += (size_t)r) < sizeof ch->err - 1)
            continue;
        if (r < 0 && errno == EINTR)
            continue;
        break;
    }
    ch->err[n] = '\0';
    close(ch->err_fd);
    while (waitpid(ch->pid, &ch->status, 0) < 0 && errno == EINTR)
        continue;
}

/* the exit status, or 128 + the signal that ended it */
static inline int child_code(const struct child *ch)
{
    return WIFEXITED(ch->status) ? WEXITSTATUS(ch->status)
         : WIFSIGNALED(ch->status) ? 128 + WTERMSIG(ch->status) : -1;
}

/* Runs the statement (a block may hold commas) in a child: its exit code
 * and stderr into ch (the statement ending is exit 0) */
#define IN_CHILD(ch, ...)          \
    do {                           \
        if (!child_start(ch)) {    \
            __VA_ARGS__;           \
            fflush(stdout);        \
            _exit(0);              \
        }                          \
        child_wait(ch);            \
    } while (0)

#endif
