/* test_fs.h: temporary folders for tests (cmocka assertions on failure). */
#ifndef SL_TEST_FS_H
#define SL_TEST_FS_H
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* a fresh folder /tmp/<stem>_XXXXXX; free() the name */
static inline char *tu_make_tmpdir(const char *stem)
{
    char buf[256];
    snprintf(buf, sizeof buf, "/tmp/%s_XXXXXX", stem);
    char *t = strdup(buf);
    assert_non_null(t);
    assert_non_null(mkdtemp(t));
    return t;
}

/* removes path and, for a folder, everything below it (links are not followed) */
static inline void tu_rm_rf(const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0) return;
    if (!S_ISDIR(st.st_mode)) {
        unlink(path);
        return;
    }
    DIR *d = opendir(path);
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        size_t len = strlen(path) + strlen(e->d_name) + 2;
        char *sub = malloc(len);
        if (!sub) break;
        snprintf(sub, len, "%s/%s", path, e->d_name);
        tu_rm_rf(sub);
        free(sub);
    }
    if (d) closedir(d);
    rmdir(path);
}

/* the whole file as a NUL-terminated string (free() it), NULL if it cannot be opened */
static inline char *tu_slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)len + 1);
    assert_non_null(s);
    assert_int_equal(fread(s, 1, (size_t)len, f), (size_t)len);
    s[len] = '\0';
    fclose(f);
    return s;
}

#endif
