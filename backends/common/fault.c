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
