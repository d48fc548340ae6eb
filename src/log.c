/* log.c: see log.h */
#include <stdarg.h>
#include <time.h>
#include "log.h"

static FILE *log_file;

void sl_log_to_file(FILE *f) { log_file = f; }

static void emit(FILE *tty, const char *fmt, va_list ap)
{
    va_list copy;
    va_copy(copy, ap);
    vfprintf(tty, fmt, ap);
    fflush(tty);
    if (log_file) {
        vfprintf(log_file, fmt, copy);
        fflush(log_file);
    }
    va_end(copy);
}

void sl_log(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    emit(stdout, fmt, ap);
    va_end(ap);
}

void sl_log_err(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    emit(stderr, fmt, ap);
    va_end(ap);
}

double sl_wall_time(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
