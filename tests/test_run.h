/* test_run.h: runs a cmocka group with the selection the environment asks for.
 *   SL_TEST_FILTER=GLOB       runs only the tests whose names match GLOB (cmocka's filter);
 *   SL_TEST_SKIP=GLOB[,GLOB]  leaves out the tests whose names match any GLOB (fnmatch), and
 *                             prints one line per test left out, so a reduced run says so.
 * tools/ci-hardening.sh uses SL_TEST_SKIP to leave the long physics runs out of the sanitizer
 * stage; tools/test.sh sets neither, so the README's test command runs every test.
 * Include after <cmocka.h>. */
#ifndef SL_TEST_RUN_H
#define SL_TEST_RUN_H
#include <fnmatch.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* whether name matches one of the comma-separated globs of list; a glob too long to hold is
 * refused with a message (exit 2), not ignored */
static inline int tu_name_in_list(const char *name, const char *list)
{
    char glob[256];
    while (list && *list) {
        size_t len = strcspn(list, ",");
        if (len >= sizeof(glob)) {
            fprintf(stderr, "SL_TEST_SKIP: a glob of %zu characters (at most %zu): %.40s...\n", len,
                    sizeof(glob) - 1, list);
            exit(2);
        }
        if (len > 0) {
            memcpy(glob, list, len);
            glob[len] = 0;
            if (fnmatch(glob, name, 0) == 0) return 1;
        }
        list += len;
        if (*list == ',') list++;
    }
    return 0;
}

/* keeps the tests SL_TEST_SKIP does not name (in order, in place) and runs them as group */
static inline int tu_run_group(const char *group, struct CMUnitTest *tests, size_t n,
                               CMFixtureFunction setup, CMFixtureFunction teardown)
{
    const char *skip = getenv("SL_TEST_SKIP");
    size_t kept = 0;
    for (size_t k = 0; k < n; k++) {
        if (skip && tu_name_in_list(tests[k].name, skip)) {
            printf("[ LEFT OUT ] %s (SL_TEST_SKIP=%s)\n", tests[k].name, skip);
            continue;
        }
        tests[kept++] = tests[k];
    }
    if (getenv("SL_TEST_FILTER")) cmocka_set_test_filter(getenv("SL_TEST_FILTER"));
    return _cmocka_run_group_tests(group, tests, kept, setup, teardown);
}
#endif
