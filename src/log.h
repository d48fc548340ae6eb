/* log.h: messages to the terminal and, once a run folder exists, to its log.txt as well. */
#ifndef SLUICE_LOG_H
#define SLUICE_LOG_H
#include <stdio.h>

void sl_log_to_file(FILE *f);     /* NULL stops copying */
void sl_log(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void sl_log_err(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
double sl_wall_time(void);        /* monotonic seconds */

#endif
