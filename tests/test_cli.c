/* test_cli.c: the sluice command line, run as a separate process (SL_TEST_BINARY).
 * Exit statuses (0 ok, 1 run failed, 2 bad command line or scene), error messages naming the
 * file, line and key, run folders that are never touched by a failed set-up, the files of a
 * good run and of a health failure, `sluice check`, `sluice devices`. Every run is tiny (C
 * backend, a few steps or small scenes); all work happens in a fresh folder under /tmp that
 * is removed at the end. */
#define _GNU_SOURCE
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sluice/backend.h"
#include "sluice/output.h"
#include "sluice/particles.h"

#define MAX_ARGS 32
#define CHILD_TIMEOUT_S 60 /* a hung child is killed by SIGALRM (alarm survives exec) */

static char g_tmp[512];    /* the test's temporary folder */
static int g_counter;      /* for unique sub-folder names */

/* ------------------------------------------------------------------------------------------ */
/* helpers                                                                                    */

static void src_path(char *buf, size_t len, const char *rel)
{
    snprintf(buf, len, "%s/%s", SL_TEST_SOURCE_DIR, rel);
}

/* a new, not yet existing path under the temporary folder */
static void fresh_path(char *buf, size_t len, const char *tag)
{
    snprintf(buf, len, "%s/%s_%d", g_tmp, tag, g_counter++);
}

/* Whole file into a NUL-terminated malloc'd buffer (NULL if it cannot be read). */
static char *slurp(const char *path, size_t *len_out)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, len = 0;
    char *buf = malloc(cap);
    size_t k;
    while (buf && (k = fread(buf + len, 1, cap - len - 1, f)) > 0) {
        len += k;
        if (cap - len - 1 == 0) {
            char *q = realloc(buf, cap * 2);
            if (!q) { free(buf); buf = NULL; break; }
            buf = q;
            cap *= 2;
        }
    }
    fclose(f);
    if (!buf) return NULL;
    buf[len] = '\0';
    if (len_out) *len_out = len;
    return buf;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    assert_int_equal(fputs(text, f) >= 0, 1);
    assert_int_equal(fclose(f), 0);
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

typedef struct result {
    int status;   /* exit status, or 128 + signal */
    char *out;    /* stdout */
    char *err;    /* stderr */
} result;

static void result_free(result *r)
{
    free(r->out);
    free(r->err);
    r->out = r->err = NULL;
}

/* Runs argv (argv[0] is the program, NULL-terminated) in folder cwd with stdout and stderr
 * captured into files of the temporary folder. */
static result run_argv(const char *cwd, char *const argv[])
{
    char outp[600], errp[600];
    int k = g_counter++;
    snprintf(outp, sizeof outp, "%s/.stdout_%d", g_tmp, k);
    snprintf(errp, sizeof errp, "%s/.stderr_%d", g_tmp, k);
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        int fo = open(outp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int fe = open(errp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fo < 0 || fe < 0 || dup2(fo, 1) < 0 || dup2(fe, 2) < 0) _exit(126);
        close(fo);
        close(fe);
        if (cwd && chdir(cwd) != 0) _exit(126);
        /* one thread: these runs are tiny, and a 2-thread OpenMP run on a loaded 2-core
         * machine is ~10x slower (spinning threads), which made this file take 10-30 s */
        setenv("OMP_NUM_THREADS", "1", 1);
        alarm(CHILD_TIMEOUT_S);
        execv(argv[0], argv);
        _exit(127);
    }
    int st = 0;
    while (waitpid(pid, &st, 0) < 0)
        assert_int_equal(errno, EINTR);
    result r;
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    r.out = slurp(outp, NULL);
    r.err = slurp(errp, NULL);
    if (!r.out) r.out = strdup("");
    if (!r.err) r.err = strdup("");
    unlink(outp);
    unlink(errp);
    return r;
}

/* sluice with the given arguments (NULL-terminated), run in the temporary folder */
static result sluice(const char *first, ...)
{
    char *argv[MAX_ARGS + 2];
    int n = 0;
    argv[n++] = (char *)SL_TEST_BINARY;
    va_list ap;
    va_start(ap, first);
    for (const char *a = first; a; a = va_arg(ap, const char *)) {
        assert_true(n < MAX_ARGS);
        argv[n++] = (char *)a;
    }
    va_end(ap);
    argv[n] = NULL;
    return run_argv(g_tmp, argv);
}

static void show(const char *what, const result *r)
{
    print_message("--- %s: exit %d\n--- stdout:\n%s--- stderr:\n%s---\n", what, r->status, r->out, r->err);
}

static void expect_status(const char *what, const result *r, int status)
{
    if (r->status != status) {
        print_error("%s: expected exit status %d\n", what, status);
        show(what, r);
    }
    assert_int_equal(r->status, status);
}

static void expect_contains(const char *what, const char *text, const char *sub)
{
    if (!strstr(text, sub)) print_error("%s: output lacks '%s':\n%s\n", what, sub, text);
    assert_non_null(strstr(text, sub));
}

/* ---- folder listings ---- */

typedef struct listing { int n; char name[64][256]; } listing;

static int cmp_str(const void *a, const void *b) { return strcmp(a, b); }

/* sorted entries of dir other than . and .. */
static void list_dir(const char *dir, listing *l)
{
    DIR *d = opendir(dir);
    if (!d) print_error("cannot list %s: %s\n", dir, strerror(errno));
    assert_non_null(d);
    struct dirent *e;
    l->n = 0;
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        assert_true(l->n < 64);
        snprintf(l->name[l->n++], sizeof l->name[0], "%s", e->d_name);
    }
    closedir(d);
    qsort(l->name, (size_t)l->n, sizeof l->name[0], cmp_str);
}

static int listing_has(const listing *l, const char *name)
{
    for (int i = 0; i < l->n; i++)
        if (!strcmp(l->name[i], name)) return 1;
    return 0;
}

/* A folder holding only keep.txt with known content (and its mtime, to see it untouched). */
#define KEEP_TEXT "do not touch me\n"

static void make_kept_dir(const char *dir)
{
    char p[700];
    assert_int_equal(mkdir(dir, 0755), 0);
    snprintf(p, sizeof p, "%s/keep.txt", dir);
    write_file(p, KEEP_TEXT);
}

static void expect_kept_dir_untouched(const char *what, const char *dir)
{
    char p[700];
    listing l;
    list_dir(dir, &l);
    if (l.n != 1) {
        print_error("%s: %s holds %d entries, expected only keep.txt:\n", what, dir, l.n);
        for (int i = 0; i < l.n; i++) print_error("  %s\n", l.name[i]);
    }
    assert_int_equal(l.n, 1);
    assert_string_equal(l.name[0], "keep.txt");
    snprintf(p, sizeof p, "%s/keep.txt", dir);
    char *s = slurp(p, NULL);
    assert_non_null(s);
    assert_string_equal(s, KEEP_TEXT);
    free(s);
}

/* ---- snapshots ---- */

static void read_snapshot(const char *path, sl_particles *pt, double *time, long *step)
{
    char err[1024];
    int rc = sl_snapshot_read(path, pt, time, step, err, sizeof err);
    if (rc != 0) print_error("sl_snapshot_read(%s): %s\n", path, err);
    assert_int_equal(rc, 0);
}

static int particles_finite(const sl_particles *pt)
{
    for (size_t i = 0; i < pt->n; i++)
        if (!isfinite(pt->x[i]) || !isfinite(pt->y[i]) || !isfinite(pt->z[i]) || !isfinite(pt->vx[i]) ||
            !isfinite(pt->vy[i]) || !isfinite(pt->vz[i]) || !isfinite(pt->rho[i]) || !isfinite(pt->p[i]))
            return 0;
    return 1;
}

/* no hidden file and nothing ending in .tmp (the atomic writes' temporary names) */
static void expect_no_temp_files(const char *dir)
{
    listing l;
    list_dir(dir, &l);
    for (int i = 0; i < l.n; i++) {
        size_t len = strlen(l.name[i]);
        int bad = l.name[i][0] == '.' || (len >= 4 && !strcmp(l.name[i] + len - 4, ".tmp"));
        if (bad) print_error("leftover temporary file %s/%s\n", dir, l.name[i]);
        assert_false(bad);
    }
}

/* sluice.xdmf names every snap_*.h5 of dir, and every file it names exists; returns how many */
static int check_xdmf_matches_snapshots(const char *dir)
{
    char p[700];
    snprintf(p, sizeof p, "%s/sluice.xdmf", dir);
    char *x = slurp(p, NULL);
    assert_non_null(x);
    assert_non_null(strstr(x, "<Xdmf"));
    assert_non_null(strstr(x, "</Xdmf>"));
    listing l;
    list_dir(dir, &l);
    int nsnap = 0;
    for (int i = 0; i < l.n; i++) {
        if (strncmp(l.name[i], "snap_", 5) || !strstr(l.name[i], ".h5")) continue;
        char ref[300];
        snprintf(ref, sizeof ref, ">%s:/x<", l.name[i]);
        if (!strstr(x, ref)) print_error("%s does not name %s\n", p, l.name[i]);
        assert_non_null(strstr(x, ref));
        nsnap++;
    }
    /* every ">FILE:/x<" in the index is a file in the folder */
    int named = 0;
    for (const char *s = x; (s = strstr(s, ":/x<")) != NULL; s++) {
        const char *b = s;
        while (b > x && b[-1] != '>') b--;
        char name[256];
        snprintf(name, sizeof name, "%.*s", (int)(s - b), b);
        if (!listing_has(&l, name)) print_error("%s names %s, which is not in the folder\n", p, name);
        assert_true(listing_has(&l, name));
        named++;
    }
    assert_int_equal(named, nsnap);
    free(x);
    return nsnap;
}

/* ------------------------------------------------------------------------------------------ */
/* setup                                                                                      */

static int group_setup(void **state)
{
    (void)state;
    snprintf(g_tmp, sizeof g_tmp, "/tmp/sluice_test_cli_XXXXXX");
    if (!mkdtemp(g_tmp)) {
        fprintf(stderr, "mkdtemp: %s\n", strerror(errno));
        return -1;
    }
    if (access(SL_TEST_BINARY, X_OK) != 0) {
        fprintf(stderr, "%s is not executable: %s\n", SL_TEST_BINARY, strerror(errno));
        return -1;
    }
    return 0;
}

static int rm_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb; (void)flag; (void)ftw;
    return remove(path);
}

static int group_teardown(void **state)
{
    (void)state;
    if (g_tmp[0]) nftw(g_tmp, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    return 0;
}

/* ------------------------------------------------------------------------------------------ */
/* 1. malformed scenes                                                                        */

typedef struct bad_case { const char *file; const char *where; } bad_case;

/* where: what must follow "<path>" in the message (":line: key: ", or ": cannot open: ") */
static const bad_case BAD[] = {
    {"tests/scenes/bad_unknown_key.yaml", ":11: numerics.dpp: "},
    {"tests/scenes/bad_type_dp.yaml", ":10: numerics.dp: "},
    {"tests/scenes/bad_missing_density.yaml", ":6: fluid.density: "},
    {"tests/scenes/bad_negative_dp.yaml", ":10: numerics.dp: "},
    {"tests/scenes/bad_h_over_dp.yaml", ":11: numerics.h_over_dp: "},
    {"tests/scenes/bad_block_outside.yaml", ":15: geometry[1].fluid_block: "},
    {"tests/scenes/bad_unknown_piece_key.yaml", ":14: geometry[0].box.lyers: "},
    {"tests/scenes/no_such_scene.yaml", ": cannot open: "},
};

static void test_bad_scenes(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; i++) {
        char scene[700], msg[900], kept[600], absent[600];
        src_path(scene, sizeof scene, BAD[i].file);
        snprintf(msg, sizeof msg, "%s%s", scene, BAD[i].where);

        /* run into an existing folder with a file in it: exit 2, folder untouched */
        fresh_path(kept, sizeof kept, "bad_kept");
        make_kept_dir(kept);
        result r = sluice("run", scene, "--backend", "c", "--out", kept, NULL);
        expect_status(BAD[i].file, &r, 2);
        expect_contains(BAD[i].file, r.err, msg);
        assert_null(strstr(r.out, "summary:"));
        expect_kept_dir_untouched(BAD[i].file, kept);
        result_free(&r);

        /* even with --force nothing is written for a bad scene */
        r = sluice("run", scene, "--backend", "c", "--force", "--out", kept, NULL);
        expect_status(BAD[i].file, &r, 2);
        expect_contains(BAD[i].file, r.err, msg);
        expect_kept_dir_untouched(BAD[i].file, kept);
        result_free(&r);

        /* into a folder that does not exist: it is not created */
        fresh_path(absent, sizeof absent, "bad_absent");
        r = sluice("run", scene, "--out", absent, NULL);
        expect_status(BAD[i].file, &r, 2);
        expect_contains(BAD[i].file, r.err, msg);
        assert_false(exists(absent));
        result_free(&r);

        /* check: the same status and message */
        r = sluice("check", scene, NULL);
        expect_status(BAD[i].file, &r, 2);
        expect_contains(BAD[i].file, r.err, msg);
        assert_null(strstr(r.out, ": OK"));
        result_free(&r);
    }
}

/* an error found after the scene loads but before anything is written (no such OpenCL
 * platform) also exits 2 and leaves the folder alone */
static void test_setup_error_touches_nothing(void **state)
{
    (void)state;
    char scene[700], kept[600];
    src_path(scene, sizeof scene, "tests/scenes/minimal.yaml");
    fresh_path(kept, sizeof kept, "setup_kept");
    make_kept_dir(kept);
    result r = sluice("run", scene, "--backend", "opencl", "--platform", "99", "--force", "--out", kept, NULL);
    expect_status("--platform 99", &r, 2);
    expect_contains("--platform 99", r.err, "sluice run: ");
    expect_kept_dir_untouched("--platform 99", kept);
    result_free(&r);
}

/* ------------------------------------------------------------------------------------------ */
/* 2. existing output folder                                                                  */

static void test_existing_folder(void **state)
{
    (void)state;
    char scene[700], dir[600], p[700];
    src_path(scene, sizeof scene, "cases/dam_break_2d.yaml");
    fresh_path(dir, sizeof dir, "existing");
    make_kept_dir(dir);

    result r = sluice("run", scene, "--backend", "c", "--max-steps", "2", "--out", dir, NULL);
    expect_status("no --force", &r, 2);
    expect_contains("no --force", r.err, dir);
    expect_contains("no --force", r.err, "--force");
    expect_kept_dir_untouched("no --force", dir);
    result_free(&r);

    r = sluice("run", scene, "--backend", "c", "--max-steps", "2", "--quiet", "--force", "--out", dir, NULL);
    expect_status("--force", &r, 0);
    listing l;
    list_dir(dir, &l);
    assert_true(listing_has(&l, "snap_00000.h5"));
    assert_true(listing_has(&l, "sluice.xdmf"));
    assert_true(listing_has(&l, "scene.yaml"));
    assert_true(listing_has(&l, "log.txt"));
    /* --force writes its files and deletes nothing else (docs/output.md) */
    snprintf(p, sizeof p, "%s/keep.txt", dir);
    char *s = slurp(p, NULL);
    assert_non_null(s);
    assert_string_equal(s, KEEP_TEXT);
    free(s);
    sl_particles pt;
    long step = -1;
    snprintf(p, sizeof p, "%s/snap_00000.h5", dir);
    read_snapshot(p, &pt, NULL, &step);
    assert_int_equal(step, 0);
    assert_true(pt.n > 0);
    sl_particles_free(&pt);
    check_xdmf_matches_snapshots(dir);
    expect_no_temp_files(dir);
    result_free(&r);
}

/* a path that exists as a regular file is not a run folder */
static void test_out_is_a_file(void **state)
{
    (void)state;
    char scene[700], file[600];
    src_path(scene, sizeof scene, "cases/dam_break_2d.yaml");
    fresh_path(file, sizeof file, "plain_file");
    write_file(file, KEEP_TEXT);
    result r = sluice("run", scene, "--backend", "c", "--max-steps", "2", "--force", "--out", file, NULL);
    assert_int_not_equal(r.status, 0);
    expect_contains("--out FILE", r.err, file);
    char *s = slurp(file, NULL);
    assert_non_null(s);
    assert_string_equal(s, KEEP_TEXT);
    free(s);
    result_free(&r);
}

/* ------------------------------------------------------------------------------------------ */
/* 3. a good short run                                                                        */

static void test_good_run(void **state)
{
    (void)state;
    char scene[700], dir[600], p[700];
    src_path(scene, sizeof scene, "cases/dam_break_2d.yaml");
    fresh_path(dir, sizeof dir, "good/nested"); /* missing parents are created */
    result r = sluice("run", scene, "--backend", "c", "--max-steps", "20", "--out", dir, NULL);
    expect_status("good run", &r, 0);

    /* stdout: summary: 20 steps to t = T s in W s wall, N particles, R particle-steps/s,
     * max |rho/rho0 - 1| = D, ... */
    const char *sum = strstr(r.out, "summary: ");
    if (!sum) show("good run", &r);
    assert_non_null(sum);
    long steps = -1;
    double t = -1, wall = -1, rate = -1, dev = -1;
    size_t n = 0;
    int got = sscanf(sum, "summary: %ld steps to t = %lf s in %lf s wall, %zu particles, %lf particle-steps/s, "
                          "max |rho/rho0 - 1| = %lf", &steps, &t, &wall, &n, &rate, &dev);
    if (got != 6) print_error("cannot parse the summary line: %s\n", sum);
    assert_int_equal(got, 6);
    assert_int_equal(steps, 20);
    assert_true(t > 0.0 && t < 1.0);
    assert_true(wall >= 0.0 && wall < 60.0);
    assert_true(n > 1000);
    assert_true(rate > 0.0);
    assert_true(dev > 0.0 && dev < 0.1); /* run.density_tolerance of the case */

    /* scene.yaml is the case, byte for byte */
    size_t la = 0, lb = 0;
    char *a = slurp(scene, &la);
    snprintf(p, sizeof p, "%s/scene.yaml", dir);
    char *b = slurp(p, &lb);
    assert_non_null(a);
    assert_non_null(b);
    assert_int_equal(la, lb);
    assert_memory_equal(a, b, la);
    free(a);
    free(b);

    /* log.txt has the summary too */
    snprintf(p, sizeof p, "%s/log.txt", dir);
    char *log = slurp(p, NULL);
    assert_non_null(log);
    expect_contains("log.txt", log, "summary:");
    expect_contains("log.txt", log, "particle-steps/s");
    free(log);

    /* snapshots: the first at step 0, the last at step 20 (the run ends between outputs) */
    int nsnap = check_xdmf_matches_snapshots(dir);
    assert_true(nsnap >= 2);
    sl_particles pt;
    long step = -1;
    double time = -1;
    snprintf(p, sizeof p, "%s/snap_00000.h5", dir);
    read_snapshot(p, &pt, &time, &step);
    assert_int_equal(step, 0);
    assert_true(time == 0.0);
    assert_int_equal(pt.n, n);
    assert_int_equal(pt.dim, 2);
    assert_true(particles_finite(&pt));
    sl_particles_free(&pt);
    snprintf(p, sizeof p, "%s/snap_%05d.h5", dir, nsnap - 1);
    read_snapshot(p, &pt, &time, &step);
    assert_int_equal(step, 20);
    assert_true(fabs(time - t) <= 1e-5 * t);
    assert_int_equal(pt.n, n);
    assert_true(particles_finite(&pt));
    sl_particles_free(&pt);

    expect_no_temp_files(dir);
    listing l;
    list_dir(dir, &l);
    assert_false(listing_has(&l, "failed.h5"));
    assert_false(listing_has(&l, "last_good.h5"));
    result_free(&r);
}

/* --until stops at that time, and an override reaches the run */
static void test_until_and_set(void **state)
{
    (void)state;
    char scene[700], dir[600], p[700];
    src_path(scene, sizeof scene, "tests/scenes/minimal.yaml");
    fresh_path(dir, sizeof dir, "until");
    result r = sluice("run", scene, "--backend", "c", "--quiet", "--until", "0.002", "--set", "numerics.dp=0.03",
                      "--out", dir, NULL);
    expect_status("--until", &r, 0);
    long steps = -1;
    double t = -1;
    size_t n = 0;
    const char *sum = strstr(r.out, "summary: ");
    assert_non_null(sum);
    assert_int_equal(sscanf(sum, "summary: %ld steps to t = %lf s in %*f s wall, %zu particles", &steps, &t, &n), 3);
    assert_true(steps > 0);
    assert_true(fabs(t - 0.002) < 1e-9);
    /* minimal.yaml at dp 0.03: far fewer particles than at its own dp 0.02 */
    sl_particles pt;
    snprintf(p, sizeof p, "%s/snap_00000.h5", dir);
    read_snapshot(p, &pt, NULL, NULL);
    assert_int_equal(pt.n, n);
    sl_particles_free(&pt);
    result_free(&r);
    r = sluice("check", scene, "--set", "numerics.dp=0.03", NULL);
    expect_status("check dp 0.03", &r, 0);
    expect_contains("check dp 0.03", r.out, "dp 0.03 m");
    char want[64];
    snprintf(want, sizeof want, "particles: %zu (", n);
    expect_contains("check dp 0.03", r.out, want);
    result_free(&r);
}

/* ------------------------------------------------------------------------------------------ */
/* 4. health failure                                                                          */

typedef struct failure { long step; unsigned id; double x, y, z; } failure;

/* "health check failed at step S (t = T s): particle id I (KIND) at (X, Y, Z) m: REASON" */
static failure parse_failure(const result *r, const char *reason)
{
    failure f = {-1, 0, NAN, NAN, NAN};
    const char *s = strstr(r->err, "health check failed at step ");
    if (!s) show("health failure", r);
    assert_non_null(s);
    char kind[16] = "";
    int got = sscanf(s, "health check failed at step %ld (t = %*f s): particle id %u (%15[a-z]) at (%lf, %lf, %lf) m: ",
                     &f.step, &f.id, kind, &f.x, &f.y, &f.z);
    if (got != 6) print_error("cannot parse the failure message: %s\n", s);
    assert_int_equal(got, 6);
    assert_string_equal(kind, "fluid");
    expect_contains("health failure", s, reason);
    /* the last line of stderr is the command's own error line */
    expect_contains("health failure", r->err, "sluice run: health check failed at step ");
    return f;
}

static size_t index_of_id(const sl_particles *pt, unsigned id)
{
    for (size_t i = 0; i < pt->n; i++)
        if (pt->id[i] == id) return i;
    fail_msg("particle id %u not in the snapshot", id);
    return 0;
}

/* failed.h5 and last_good.h5 exist, at steps f->step and f->step - 1; the named particle is in
 * failed.h5 where the message says; last_good is finite; snap_00000.h5 still reads. */
static void check_failure_files(const char *dir, const failure *f, size_t n_expected)
{
    char p[700];
    listing l;
    list_dir(dir, &l);
    assert_true(listing_has(&l, "failed.h5"));
    assert_true(listing_has(&l, "last_good.h5"));
    assert_true(listing_has(&l, "snap_00000.h5"));
    expect_no_temp_files(dir);

    sl_particles bad, good, first;
    long sbad = -1, sgood = -1, sfirst = -1;
    double tbad = -1, tgood = -1;
    snprintf(p, sizeof p, "%s/failed.h5", dir);
    read_snapshot(p, &bad, &tbad, &sbad);
    snprintf(p, sizeof p, "%s/last_good.h5", dir);
    read_snapshot(p, &good, &tgood, &sgood);
    snprintf(p, sizeof p, "%s/snap_00000.h5", dir);
    read_snapshot(p, &first, NULL, &sfirst);

    assert_int_equal(sbad, f->step);
    assert_int_equal(sgood, sbad - 1);
    assert_true(tgood < tbad);
    assert_int_equal(sfirst, 0);
    assert_int_equal(bad.n, n_expected);
    assert_int_equal(good.n, n_expected);
    assert_int_equal(first.n, n_expected);
    assert_true(particles_finite(&good));
    assert_true(particles_finite(&first));

    size_t i = index_of_id(&bad, f->id);
    assert_int_equal(bad.kind[i], 0); /* fluid */
    double tol = 1e-5;                /* %.6g in the message, float32 in the file */
    if (fabs(bad.x[i] - f->x) > tol || fabs(bad.y[i] - f->y) > tol)
        print_error("particle %u: message says (%g, %g), failed.h5 has (%g, %g)\n", f->id, f->x, f->y,
                    bad.x[i], bad.y[i]);
    assert_true(fabs(bad.x[i] - f->x) <= tol && fabs(bad.y[i] - f->y) <= tol && fabs(f->z) <= tol);

    sl_particles_free(&bad);
    sl_particles_free(&good);
    sl_particles_free(&first);

    /* the failure files are not in the time series */
    snprintf(p, sizeof p, "%s/sluice.xdmf", dir);
    char *x = slurp(p, NULL);
    assert_non_null(x);
    assert_null(strstr(x, "failed.h5"));
    assert_null(strstr(x, "last_good.h5"));
    free(x);
    check_xdmf_matches_snapshots(dir);
}

/* tests/scenes/cli_blowup.yaml: a wall-less block falls out of the domain after some steps */
static void test_health_left_domain(void **state)
{
    (void)state;
    char scene[700], dir[600], p[700];
    src_path(scene, sizeof scene, "tests/scenes/cli_blowup.yaml");
    fresh_path(dir, sizeof dir, "blowup");
    result r = sluice("run", scene, "--backend", "c", "--quiet", "--max-steps", "2000", "--out", dir, NULL);
    expect_status("blowup", &r, 1);
    failure f = parse_failure(&r, "left the domain");
    assert_true(f.step > 1);               /* some healthy steps came first */
    assert_true(f.y < 0.0);                /* out through the bottom (domain y from 0) */
    check_failure_files(dir, &f, 50);      /* 10 x 5 particles at dp 0.02 */
    /* snapshots written before the failure are all there, in the index, and healthy */
    int nsnap = check_xdmf_matches_snapshots(dir);
    assert_true(nsnap >= 2);
    sl_particles pt;
    long step = -1;
    snprintf(p, sizeof p, "%s/snap_%05d.h5", dir, nsnap - 1);
    read_snapshot(p, &pt, NULL, &step);
    assert_true(step > 0 && step < f.step);
    assert_true(particles_finite(&pt));
    sl_particles_free(&pt);
    snprintf(p, sizeof p, "%s/log.txt", dir);
    char *log = slurp(p, NULL);
    assert_non_null(log);
    expect_contains("log.txt", log, "health check failed at step ");
    free(log);
    result_free(&r);
}

/* an impossible density tolerance: the first step fails */
static void test_health_density(void **state)
{
    (void)state;
    char scene[700], dir[600];
    src_path(scene, sizeof scene, "tests/scenes/cli_slam.yaml");
    fresh_path(dir, sizeof dir, "slam");
    result r = sluice("run", scene, "--backend", "c", "--quiet", "--max-steps", "400",
                      "--out", dir, NULL);
    expect_status("density tolerance", &r, 1);
    failure f = parse_failure(&r, "density deviation");
    assert_true(f.step > 1);
    check_failure_files(dir, &f, 326); /* what sluice check reports for the scene */
    result_free(&r);
}

/* a tolerance the initial hydrostatic state already breaks is a scene error: exit 2, no output */
static void test_health_initial_state(void **state)
{
    (void)state;
    char scene[700], dir[600];
    src_path(scene, sizeof scene, "cases/dam_break_2d.yaml");
    fresh_path(dir, sizeof dir, "tolerance");
    result r = sluice("run", scene, "--backend", "c", "--quiet", "--max-steps", "5",
                      "--set", "run.density_tolerance=1e-9", "--out", dir, NULL);
    expect_status("initial health", &r, 2);
    expect_contains("initial health", r.err, "the initial state fails the health check");
    expect_contains("initial health", r.err, "run.density_tolerance");
    assert_int_equal(access(dir, F_OK), -1);
    result_free(&r);
}

/* ------------------------------------------------------------------------------------------ */
/* 5. check, help and command-line errors                                                     */

static void test_check_poiseuille(void **state)
{
    (void)state;
    char scene[700];
    src_path(scene, sizeof scene, "cases/poiseuille_2d.yaml");
    result r = sluice("check", scene, NULL);
    expect_status("check poiseuille", &r, 0);
    expect_contains("check", r.out, ": OK");
    /* 10 x 20 fluid particles (x: 5e-4 m / 5e-5, gap 1e-3 m / 5e-5), 2 walls x 3 layers x 10 */
    expect_contains("check", r.out, "particles: 260 (200 fluid, 60 fixed boundary), 2D");
    expect_contains("check", r.out, "first dt: ");
    expect_contains("check", r.out, "modules: ");
    expect_contains("check", r.out, "laminar viscosity");
    expect_contains("check", r.out, "periodic x");
    const char *fl = strstr(r.out, "OpenCL build flags: ");
    assert_non_null(fl);
    assert_non_null(strstr(fl, "-DSL_CFG_dim=2"));
    assert_non_null(strstr(fl, "-DSL_CFG_periodic_x=1"));
    double dt = 0;
    const char *d = strstr(r.out, "first dt: ");
    assert_int_equal(sscanf(d, "first dt: %lf s", &dt), 1);
    assert_true(dt > 0.0 && dt < 1.0);
    assert_int_equal(r.err[0], '\0');
    result_free(&r);
}

static void test_help_and_version(void **state)
{
    (void)state;
    result r = sluice("--help", NULL);
    expect_status("--help", &r, 0);
    expect_contains("--help", r.out, "usage: sluice run SCENE");
    expect_contains("--help", r.out, "sluice check SCENE");
    expect_contains("--help", r.out, "sluice devices");
    result_free(&r);
    r = sluice("--version", NULL);
    expect_status("--version", &r, 0);
    expect_contains("--version", r.out, "sluice ");
    result_free(&r);
    r = sluice(NULL);
    expect_status("no arguments", &r, 2);
    expect_contains("no arguments", r.err, "usage:");
    result_free(&r);
    r = sluice("frobnicate", NULL);
    expect_status("unknown command", &r, 2);
    expect_contains("unknown command", r.err, "frobnicate");
    result_free(&r);
}

typedef struct cli_error { const char *args[8]; const char *names; } cli_error;

static void test_cli_errors(void **state)
{
    (void)state;
    char scene[700];
    src_path(scene, sizeof scene, "cases/dam_break_2d.yaml");
    const cli_error E[] = {
        {{"run", "@", "--bogus"}, "--bogus"},
        {{"check", "@", "--bogus"}, "--bogus"},
        {{"run", "@", "--backend", "foo"}, "'foo'"},
        {{"check", "@", "--backend", "foo"}, "'foo'"},
        {{"run", "@", "--backend", "c", "--set", "numerics.dp=-1"}, "numerics.dp"},
        {{"check", "@", "--set", "numerics.dp=-1"}, "numerics.dp"},
        {{"run", "@", "--backend", "c", "--set", "numerics.bogus=1"}, "numerics.bogus"},
        {{"run", "@", "--backend", "c", "--max-steps", "2.5"}, "--max-steps"},
        {{"run", "@", "--backend", "c", "--until", "soon"}, "'soon'"},
        {{"run", "@", "--backend"}, "--backend"},
        {{"run"}, "no scene"},
        {{"run", "@", "@"}, "unexpected argument"},
    };
    for (size_t i = 0; i < sizeof E / sizeof E[0]; i++) {
        char dir[600], what[256] = "";
        fresh_path(dir, sizeof dir, "cli_error");
        char *argv[MAX_ARGS];
        int n = 0;
        argv[n++] = (char *)SL_TEST_BINARY;
        for (int k = 0; k < 8 && E[i].args[k]; k++) {
            argv[n++] = !strcmp(E[i].args[k], "@") ? scene : (char *)E[i].args[k];
            snprintf(what + strlen(what), sizeof what - strlen(what), " %s", E[i].args[k]);
        }
        int is_run = !strcmp(E[i].args[0], "run");
        if (is_run && n >= 3 && strcmp(argv[n - 1], "--backend")) {
            argv[n++] = "--out";
            argv[n++] = dir;
        }
        argv[n] = NULL;
        result r = run_argv(g_tmp, argv);
        expect_status(what, &r, 2);
        expect_contains(what, r.err, E[i].names);
        assert_null(strstr(r.out, "summary:"));
        assert_false(exists(dir));
        result_free(&r);
    }
}

/* ------------------------------------------------------------------------------------------ */
/* 6. devices                                                                                 */

/* 1: clinfo lists a platform; 0: it lists none; -1: clinfo is not there */
static int clinfo_platforms(void)
{
    FILE *f = popen("clinfo -l 2>/dev/null", "r");
    if (!f) return -1;
    char line[512];
    int found = 0, any = 0;
    while (fgets(line, sizeof line, f)) {
        any = 1;
        if (strstr(line, "Platform #")) found = 1;
    }
    int st = pclose(f);
    if (!any && (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) == 127)) return -1;
    return found;
}

/* --backend cuda: runs where a CUDA device exists; elsewhere a clear error that touches nothing */
static void test_cuda_backend(void **state)
{
    (void)state;
    char scene[700], kept[600];
    src_path(scene, sizeof scene, "tests/scenes/minimal.yaml");
    fresh_path(kept, sizeof kept, "cuda_kept");
    result d = sluice("devices", NULL);
#ifdef SLUICE_HAVE_CUDA
    char why[256];
    int have = sl_cuda_device_count(why, sizeof why);
    expect_contains("devices", d.out, "CUDA (runtime ");
    if (have > 0) {
        expect_contains("devices", d.out, "  device 0: ");
        result r = sluice("run", scene, "--backend", "cuda", "--quiet", "--out", kept, NULL);
        expect_status("--backend cuda with a device", &r, 0);
        result_free(&r);
    } else {
        expect_contains("devices", d.out, "no device (");
        make_kept_dir(kept);
        result r = sluice("run", scene, "--backend", "cuda", "--force", "--out", kept, NULL);
        expect_status("--backend cuda without a device", &r, 2);
        expect_contains("--backend cuda without a device", r.err, "CUDA: no device (");
        expect_contains("--backend cuda without a device", r.err, "--backend opencl or c");
        expect_kept_dir_untouched("--backend cuda without a device", kept);
        result_free(&r);
    }
#else
    expect_contains("devices", d.out, "built without CUDA");
    make_kept_dir(kept);
    result r = sluice("run", scene, "--backend", "cuda", "--force", "--out", kept, NULL);
    expect_status("--backend cuda in a build without CUDA", &r, 2);
    expect_contains("--backend cuda in a build without CUDA", r.err, "built without CUDA");
    expect_kept_dir_untouched("--backend cuda in a build without CUDA", kept);
    result_free(&r);
#endif
    result_free(&d);
}

static void test_devices(void **state)
{
    (void)state;
    int have = clinfo_platforms();
    if (have <= 0) {
        print_message("skipping test_devices: %s\n",
                      have < 0 ? "clinfo is not installed, so whether an OpenCL platform exists is unknown"
                               : "'clinfo -l' lists no OpenCL platform");
        skip();
    }
    result r = sluice("devices", NULL);
    if (strstr(r.out, "built without OpenCL")) {
        print_message("skipping test_devices: sluice was built with SLUICE_OPENCL=OFF\n");
        result_free(&r);
        skip();
    }
    expect_status("devices", &r, 0);
    expect_contains("devices", r.out, "platform 0: ");
    expect_contains("devices", r.out, "  device 0: ");
    result_free(&r);
}

/* an OpenCL program that fails to build: exit 2, the build log in the message, nothing written */
static void test_opencl_build_error(void **state)
{
    (void)state;
    if (clinfo_platforms() <= 0) {
        print_message("skipping test_opencl_build_error: no OpenCL platform to build on\n");
        skip();
    }
    char scene[700], dir[600];
    src_path(scene, sizeof scene, "cases/dam_break_2d.yaml");
    fresh_path(dir, sizeof dir, "clbuild");
    setenv("SLUICE_CL_OPTIONS", "-DSL_CFG_dim=not_a_number", 1);
    result r = sluice("run", scene, "--backend", "opencl", "--max-steps", "2", "--out", dir, NULL);
    unsetenv("SLUICE_CL_OPTIONS");
    expect_status("OpenCL build error", &r, 2);
    expect_contains("OpenCL build error", r.err, "OpenCL: building kernels/");
    expect_contains("OpenCL build error", r.err, "CL_BUILD_PROGRAM_FAILURE");
    expect_contains("OpenCL build error", r.err, "not_a_number");   /* the build log */
    assert_int_equal(access(dir, F_OK), -1);
    result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_scenes),
        cmocka_unit_test(test_setup_error_touches_nothing),
        cmocka_unit_test(test_existing_folder),
        cmocka_unit_test(test_out_is_a_file),
        cmocka_unit_test(test_good_run),
        cmocka_unit_test(test_until_and_set),
        cmocka_unit_test(test_health_left_domain),
        cmocka_unit_test(test_health_density),
        cmocka_unit_test(test_health_initial_state),
        cmocka_unit_test(test_check_poiseuille),
        cmocka_unit_test(test_help_and_version),
        cmocka_unit_test(test_cli_errors),
        cmocka_unit_test(test_devices),
        cmocka_unit_test(test_cuda_backend),
        cmocka_unit_test(test_opencl_build_error),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
