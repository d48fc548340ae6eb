/* fault.c: see fault.h */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fault.h"

int sl_fault_launch(const char *kernel)
{
    static long count;
    const char *f = getenv("SLUICE_FAULT");
    char name[64];
    long n;
    if (!f || sscanf(f, "launch:%63[^:]:%ld", name, &n) != 2 || strcmp(name, kernel) != 0) return 0;
    return ++count == n;
}

double sl_fault_device_memory(double actual)
{
    const char *f = getenv("SLUICE_FAULT");
    double bytes;
    if (!f || sscanf(f, "device_memory:%lf", &bytes) != 1) return actual;
    return bytes;
}
