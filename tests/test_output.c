/* test_output.c: run folders, HDF5 snapshots and the XDMF index (src/output.c). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include "test_fs.h"

#include <dirent.h>
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sluice/output.h"
#include "sluice/particles.h"

#define ERRLEN 1024

/* ---------------------------------------------------------------- helpers */

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;

static double urand(void)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng_state >> 11) / 9007199254740992.0;
}

static void make_particles(sl_particles *pt, int dim, size_t n)
{
    assert_int_equal(sl_particles_init(pt, dim, 4), 0);
    for (size_t i = 0; i < n; i++) {
        double r[3] = { urand(), urand(), dim == 3 ? urand() : 0.0 };
        assert_int_equal(sl_particles_push(pt, r, 1000.0 + urand(), urand() < 0.3), 0);
        pt->vx[i] = 2.0 * urand() - 1.0;
        pt->vy[i] = 2.0 * urand() - 1.0;
        pt->vz[i] = dim == 3 ? 2.0 * urand() - 1.0 : 0.0;
        pt->p[i] = 1e4 * (urand() - 0.1);
    }
}

static double stored(double v, int float64) { return float64 ? v : (double)(float)v; }

static void assert_same_particles(const sl_particles *a, const sl_particles *b, int float64)
{
    assert_int_equal(b->dim, a->dim);
    assert_int_equal(b->n, a->n);
    for (size_t i = 0; i < a->n; i++) {
        assert_true(b->x[i] == stored(a->x[i], float64));
        assert_true(b->y[i] == stored(a->y[i], float64));
        assert_true(b->z[i] == (a->dim == 3 ? stored(a->z[i], float64) : 0.0));
        assert_true(b->vx[i] == stored(a->vx[i], float64));
        assert_true(b->vy[i] == stored(a->vy[i], float64));
        assert_true(b->vz[i] == (a->dim == 3 ? stored(a->vz[i], float64) : 0.0));
        assert_true(b->rho[i] == stored(a->rho[i], float64));
        assert_true(b->p[i] == stored(a->p[i], float64));
        assert_int_equal(b->kind[i], a->kind[i]);
        assert_int_equal(b->id[i], a->id[i]);
    }
}



static void spit(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static int count_tmp_files(const char *dir)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    int k = 0;
    while ((e = readdir(d)) != NULL) k += strstr(e->d_name, ".tmp") != NULL;
    closedir(d);
    return k;
}

/* Open HDF5 files, datasets and attributes, to check that every path closes them. */
static hsize_t h5_open_ids(void) { return (hsize_t)H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); }

static void path_in(char *buf, size_t len, const char *dir, const char *name)
{
    assert_true(snprintf(buf, len, "%s/%s", dir, name) < (int)len);
}

/* ---------------------------------------------------------------- round trips */

static void roundtrip(int dim, int float64)
{
    char *tmp = tu_make_tmpdir("sluice_test_output"), run[4096], err[ERRLEN], path[4096];
    hsize_t ids = h5_open_ids();
    snprintf(run, sizeof run, "%s/a/run", tmp); /* parents are created */
    assert_int_equal(sl_output_prepare_dir(run, 0, err, sizeof err), 0);
    sl_output o;
    assert_int_equal(sl_output_open(&o, run, dim, float64, err, sizeof err), 0);

    const size_t counts[3] = { 37, 1, 64 };
    sl_particles pts[3];
    for (int k = 0; k < 3; k++) {
        make_particles(&pts[k], dim, counts[k]);
        int rc = sl_output_write_snapshot(&o, &pts[k], 0.125 * k + 0.1, 10L * k, NULL, 1, err, sizeof err);
        assert_int_equal(rc, 0);
    }
    assert_int_equal(o.n_snaps, 3);
    assert_int_equal(sl_output_write_snapshot(&o, &pts[1], 9.0, 99, "last_good", 0, err, sizeof err), 0);
    assert_int_equal(o.n_snaps, 3);

    for (int k = 0; k < 3; k++) {
        char name[64];
        snprintf(name, sizeof name, "snap_%05d.h5", k);
        assert_string_equal(o.snap_file[k], name);
        assert_int_equal(o.snap_n[k], counts[k]);
        path_in(path, sizeof path, run, name);
        sl_particles back;
        double t = -1;
        long step = -1;
        assert_int_equal(sl_snapshot_read(path, &back, &t, &step, err, sizeof err), 0);
        assert_true(t == 0.125 * k + 0.1);
        assert_int_equal(step, 10L * k);
        assert_same_particles(&pts[k], &back, float64);
        sl_particles_free(&back);
    }
    sl_particles back;
    path_in(path, sizeof path, run, "last_good.h5");
    assert_int_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
    assert_same_particles(&pts[1], &back, float64);
    sl_particles_free(&back);

    path_in(path, sizeof path, run, "sluice.xdmf");
    char *x = tu_slurp(path);
    assert_non_null(x);
    for (int k = 0; k < 3; k++) {
        char ref[64];
        snprintf(ref, sizeof ref, "snap_%05d.h5:/rho", k);
        assert_non_null(strstr(x, ref));
    }
    assert_null(strstr(x, "last_good"));
    assert_null(strstr(x, ".tmp"));
    assert_non_null(strstr(x, dim == 3 ? "GeometryType=\"X_Y_Z\"" : "GeometryType=\"X_Y\""));
    assert_non_null(strstr(x, float64 ? "Precision=\"8\"" : "Precision=\"4\""));
    assert_true((strstr(x, ":/z<") != NULL) == (dim == 3));
    free(x);
    assert_int_equal(count_tmp_files(run), 0);
    assert_int_equal(h5_open_ids(), ids);

    for (int k = 0; k < 3; k++) sl_particles_free(&pts[k]);
    sl_output_close(&o);
    if (!getenv("SL_KEEP_TEST_OUTPUT")) tu_rm_rf(tmp);
    else printf("kept %s\n", run);
    free(tmp);
}

static void test_roundtrip_2d_float32(void **state) { (void)state; roundtrip(2, 0); }
static void test_roundtrip_2d_float64(void **state) { (void)state; roundtrip(2, 1); }
static void test_roundtrip_3d_float32(void **state) { (void)state; roundtrip(3, 0); }
static void test_roundtrip_3d_float64(void **state) { (void)state; roundtrip(3, 1); }

static int count_substr(const char *s, const char *sub)
{
    int k = 0;
    for (const char *q = strstr(s, sub); q; q = strstr(q + 1, sub)) k++;
    return k;
}

/* Snapshots of 0, 1 and 2 particles: all read back; in sluice.xdmf the empty one is named in an
 * Information element and the single particle's velocity is given as scalars (ParaView's XDMF
 * reader cannot read an empty grid or JOIN single values). */
static void test_tiny_snapshots(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN], path[4096];
    sl_output o;
    assert_int_equal(sl_output_open(&o, tmp, 3, 0, err, sizeof err), 0);
    for (size_t n = 0; n < 3; n++) {
        sl_particles pt, back;
        make_particles(&pt, 3, n);
        assert_int_equal(sl_output_write_snapshot(&o, &pt, 1.5 * (double)n, 7, NULL, 1, err, sizeof err), 0);
        snprintf(path, sizeof path, "%s/snap_%05zu.h5", tmp, n);
        assert_int_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
        assert_same_particles(&pt, &back, 0);
        sl_particles_free(&back);
        sl_particles_free(&pt);
    }
    path_in(path, sizeof path, tmp, "sluice.xdmf");
    char *x = tu_slurp(path);
    assert_non_null(strstr(x, "<Information Name=\"empty snapshot\" Value=\"snap_00000.h5\"/>"));
    assert_null(strstr(x, "snap_00000.h5:/"));
    assert_int_equal(count_substr(x, "<Grid Name=\"snap_"), 2);
    assert_int_equal(count_substr(x, "<Attribute Name=\"vz\""), 1);
    assert_int_equal(count_substr(x, "JOIN($0, $1, $2)"), 1);
    free(x);
    sl_output_close(&o);
    tu_rm_rf(tmp);
    free(tmp);
}

/* A health-failure dump holds NaN and huge values: float32 keeps NaN, overflows to +-inf. */
static void test_non_finite_float32(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN], path[4096];
    sl_output o;
    sl_particles pt, back;
    make_particles(&pt, 2, 4);
    pt.p[0] = NAN;
    pt.p[1] = 1e300;
    pt.p[2] = -1e300;
    pt.rho[3] = INFINITY;
    assert_int_equal(sl_output_open(&o, tmp, 2, 0, err, sizeof err), 0);
    assert_int_equal(sl_output_write_snapshot(&o, &pt, 2.0, 3, "failed", 0, err, sizeof err), 0);
    path_in(path, sizeof path, tmp, "failed.h5");
    assert_int_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
    assert_true(isnan(back.p[0]));
    assert_true(isinf(back.p[1]) && back.p[1] > 0);
    assert_true(isinf(back.p[2]) && back.p[2] < 0);
    assert_true(isinf(back.rho[3]));
    assert_true(back.p[3] == (double)(float)pt.p[3]);
    sl_particles_free(&back);
    sl_particles_free(&pt);
    sl_output_close(&o);
    tu_rm_rf(tmp);
    free(tmp);
}

/* ---------------------------------------------------------------- run folder */

static void test_prepare_dir_refuses_non_empty(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN] = "", keep[4096];
    path_in(keep, sizeof keep, tmp, "keep.txt");
    spit(keep, "precious\n");
    assert_int_not_equal(sl_output_prepare_dir(tmp, 0, err, sizeof err), 0);
    assert_non_null(strstr(err, tmp));
    assert_non_null(strstr(err, "output folder exists and is not empty (use --force to overwrite)"));
    char *s = tu_slurp(keep);
    assert_string_equal(s, "precious\n");
    free(s);
    assert_int_equal(count_tmp_files(tmp), 0);

    assert_int_equal(sl_output_prepare_dir(tmp, 1, err, sizeof err), 0); /* force: keeps going */
    s = tu_slurp(keep);
    assert_string_equal(s, "precious\n");
    free(s);

    char empty[4096];
    path_in(empty, sizeof empty, tmp, "empty");
    assert_int_equal(mkdir(empty, 0777), 0);
    assert_int_equal(sl_output_prepare_dir(empty, 0, err, sizeof err), 0); /* existing but empty */
    tu_rm_rf(tmp);
    free(tmp);
}

static void test_prepare_dir_bad_paths(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN] = "", file[4096], under[4096];
    path_in(file, sizeof file, tmp, "plain");
    spit(file, "x");
    assert_int_not_equal(sl_output_prepare_dir(file, 1, err, sizeof err), 0);
    assert_non_null(strstr(err, file));
    path_in(under, sizeof under, file, "run");
    err[0] = '\0';
    assert_int_not_equal(sl_output_prepare_dir(under, 1, err, sizeof err), 0);
    assert_non_null(strstr(err, file));
    err[0] = '\0';
    assert_int_not_equal(sl_output_prepare_dir("/proc/sluice_test_run/x", 0, err, sizeof err), 0);
    assert_non_null(strstr(err, "/proc/sluice_test_run"));
    sl_output o;
    assert_int_not_equal(sl_output_open(&o, under, 2, 0, err, sizeof err), 0);
    assert_non_null(strstr(err, under));
    tu_rm_rf(tmp);
    free(tmp);
}

/* ---------------------------------------------------------------- failures keep earlier files */

static void test_failed_write_keeps_earlier(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN] = "", path[4096], block[4096], xdmf[4096];
    hsize_t ids = h5_open_ids();
    sl_output o;
    sl_particles a, b, back;
    make_particles(&a, 2, 20);
    make_particles(&b, 2, 30);
    assert_int_equal(sl_output_open(&o, tmp, 2, 1, err, sizeof err), 0);
    assert_int_equal(sl_output_write_snapshot(&o, &a, 0.5, 5, NULL, 1, err, sizeof err), 0);
    assert_int_equal(sl_output_write_snapshot(&o, &a, 0.5, 5, "last_good", 0, err, sizeof err), 0);
    path_in(xdmf, sizeof xdmf, tmp, "sluice.xdmf");
    char *before = tu_slurp(xdmf);

    /* a directory where the temporary file goes makes the write fail, even for root */
    path_in(block, sizeof block, tmp, ".last_good.h5.tmp");
    assert_int_equal(mkdir(block, 0777), 0);
    assert_int_not_equal(sl_output_write_snapshot(&o, &b, 1.0, 10, "last_good", 0, err, sizeof err), 0);
    path_in(path, sizeof path, tmp, "last_good.h5");
    assert_non_null(strstr(err, path));
    assert_non_null(strstr(err, "cannot write"));
    assert_int_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
    assert_same_particles(&a, &back, 1); /* the earlier file is untouched */
    sl_particles_free(&back);
    rmdir(block);

    /* a blocked index: the snapshot is written but the series and sluice.xdmf stay as they were */
    path_in(block, sizeof block, tmp, ".sluice.xdmf.tmp");
    assert_int_equal(mkdir(block, 0777), 0);
    assert_int_not_equal(sl_output_write_snapshot(&o, &b, 1.0, 10, NULL, 1, err, sizeof err), 0);
    assert_non_null(strstr(err, xdmf));
    assert_int_equal(o.n_snaps, 1);
    char *after = tu_slurp(xdmf);
    assert_string_equal(before, after);
    free(after);
    rmdir(block);

    /* a folder path whose parent is a regular file */
    char saved[sizeof o.dir];
    memcpy(saved, o.dir, sizeof saved);
    path_in(o.dir, sizeof o.dir, tmp, "snap_00000.h5");
    err[0] = '\0';
    assert_int_not_equal(sl_output_write_snapshot(&o, &b, 1.0, 10, NULL, 1, err, sizeof err), 0);
    assert_non_null(strstr(err, o.dir));
    assert_non_null(strstr(err, "Not a directory"));
    memcpy(o.dir, saved, sizeof saved);
    path_in(path, sizeof path, tmp, "snap_00000.h5");
    assert_int_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
    assert_same_particles(&a, &back, 1);
    sl_particles_free(&back);

    /* and the series goes on once the obstacle is gone */
    assert_int_equal(sl_output_write_snapshot(&o, &b, 1.0, 10, NULL, 1, err, sizeof err), 0);
    assert_int_equal(o.n_snaps, 2);
    assert_int_equal(count_tmp_files(tmp), 0);
    assert_int_equal(h5_open_ids(), ids);
    free(before);
    sl_particles_free(&a);
    sl_particles_free(&b);
    sl_output_close(&o);
    tu_rm_rf(tmp);
    free(tmp);
}

static void test_bad_arguments(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN] = "";
    sl_output o;
    sl_particles pt;
    make_particles(&pt, 3, 4);
    assert_int_not_equal(sl_output_open(&o, tmp, 4, 0, err, sizeof err), 0);
    assert_int_equal(sl_output_open(&o, tmp, 2, 0, err, sizeof err), 0);
    assert_int_not_equal(sl_output_write_snapshot(&o, &pt, 0, 0, NULL, 1, err, sizeof err), 0); /* 3D into 2D */
    pt.dim = 2;
    assert_int_not_equal(sl_output_write_snapshot(&o, &pt, 0, 0, "../escape", 0, err, sizeof err), 0);
    assert_non_null(strstr(err, "../escape"));
    assert_int_not_equal(sl_output_write_snapshot(&o, &pt, 0, 0, ".hidden", 0, err, sizeof err), 0);
    assert_int_equal(o.n_snaps, 0);
    sl_particles_free(&pt);
    sl_output_close(&o);
    tu_rm_rf(tmp);
    free(tmp);
}

/* ---------------------------------------------------------------- reading errors */

static void test_read_errors(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN] = "", path[4096];
    hsize_t ids = h5_open_ids();
    sl_output o;
    sl_particles pt, back;
    make_particles(&pt, 2, 8);
    assert_int_equal(sl_output_open(&o, tmp, 2, 0, err, sizeof err), 0);
    assert_int_equal(sl_output_write_snapshot(&o, &pt, 0, 0, "s", 0, err, sizeof err), 0);
    path_in(path, sizeof path, tmp, "s.h5");
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    assert_true(f >= 0);
    assert_true(H5Ldelete(f, "rho", H5P_DEFAULT) >= 0);
    H5Fclose(f);
    assert_int_not_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
    assert_non_null(strstr(err, path));
    assert_non_null(strstr(err, "rho"));
    assert_null(back.x);

    path_in(path, sizeof path, tmp, "missing.h5");
    assert_int_not_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
    assert_non_null(strstr(err, path));
    path_in(path, sizeof path, tmp, "text.h5");
    spit(path, "not hdf5\n");
    assert_int_not_equal(sl_snapshot_read(path, &back, NULL, NULL, err, sizeof err), 0);
    assert_non_null(strstr(err, path));
    assert_int_equal(h5_open_ids(), ids);
    sl_particles_free(&pt);
    sl_output_close(&o);
    tu_rm_rf(tmp);
    free(tmp);
}

/* ---------------------------------------------------------------- text files */

static void test_text_and_copy(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_output"), err[ERRLEN] = "", a[4096], b[4096], bad[4096];
    path_in(a, sizeof a, tmp, "log.txt");
    path_in(b, sizeof b, tmp, "scene.yaml");
    assert_int_equal(sl_output_write_text(a, "first\n", err, sizeof err), 0);
    assert_int_equal(sl_output_write_text(a, "second\nline\n", err, sizeof err), 0);
    assert_int_equal(sl_output_copy_file(a, b, err, sizeof err), 0);
    char *s = tu_slurp(b);
    assert_string_equal(s, "second\nline\n");
    free(s);

    path_in(bad, sizeof bad, a, "x.txt"); /* parent is a regular file */
    assert_int_not_equal(sl_output_write_text(bad, "x", err, sizeof err), 0);
    assert_non_null(strstr(err, bad));
    assert_int_not_equal(sl_output_copy_file(a, bad, err, sizeof err), 0);
    assert_non_null(strstr(err, bad));
    path_in(bad, sizeof bad, tmp, "nope.yaml");
    assert_int_not_equal(sl_output_copy_file(bad, b, err, sizeof err), 0);
    assert_non_null(strstr(err, bad));
    assert_non_null(strstr(err, "No such file"));
    s = tu_slurp(b);
    assert_string_equal(s, "second\nline\n"); /* untouched */
    free(s);
    assert_int_equal(count_tmp_files(tmp), 0);
    tu_rm_rf(tmp);
    free(tmp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_roundtrip_2d_float32),
        cmocka_unit_test(test_roundtrip_2d_float64),
        cmocka_unit_test(test_roundtrip_3d_float32),
        cmocka_unit_test(test_roundtrip_3d_float64),
        cmocka_unit_test(test_tiny_snapshots),
        cmocka_unit_test(test_non_finite_float32),
        cmocka_unit_test(test_prepare_dir_refuses_non_empty),
        cmocka_unit_test(test_prepare_dir_bad_paths),
        cmocka_unit_test(test_failed_write_keeps_earlier),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_read_errors),
        cmocka_unit_test(test_text_and_copy),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
