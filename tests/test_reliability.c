/* test_reliability.c: a run survives being stopped and failing (issue 5).
 *  - stop and resume gives the same bytes as one run, on each backend (and across backends,
 *    which are bit-identical), for symplectic, Verlet, and mDBC + HBP scenes;
 *  - SIGTERM finishes the step, writes a checkpoint and a snapshot, exits 143, and the run
 *    resumes; a second signal during checkpoint writing never leaves a partial file;
 *  - a simulated full disk and a simulated device error stop the run with the path or the
 *    kernel named, exit 1, and keep what was written;
 *  - resume refuses what it cannot continue, with the reason. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <math.h>
#include <time.h>
#include "test_util.h"
#include "test_fs.h"
#include "sluice/output.h"
#include "sluice/sim.h"

static int have_cl;

/* ---- in-process runs ---- */

static void load(const char *scene, const char *const *ov, int nov, sl_scene *sc)
{
    char path[1024], err[2048];
    snprintf(path, sizeof(path), "%s/cases/%s", tu_source_dir(), scene);
    if (sl_scene_load(path, ov, nov, sc, err, sizeof(err)) != 0) fail_msg("%s", err);
}

static sl_run_options options(const char *dir, int kind, long max_steps, double every)
{
    sl_run_options o;
    memset(&o, 0, sizeof(o));
    o.out_dir = dir;
    o.force = 1;
    o.quiet = 1;
    o.max_steps = max_steps;
    o.checkpoint_every = every;
    o.backend.kind = kind;
    o.backend.platform = o.backend.device = -1;
    return o;
}

static void run_to(const sl_scene *sc, const char *const *ov, int nov, const char *dir, int kind,
                   long steps, double every)
{
    sl_run_options o = options(dir, kind, steps, every);
    o.overrides = ov;
    o.n_overrides = nov;
    sl_run_summary sum;
    char err[2048];
    int rc = sl_run(sc, &o, &sum, err, sizeof(err));
    if (rc != SL_RUN_OK) fail_msg("run to step %ld in %s: %s", steps, dir, err);
    assert_int_equal(sum.steps, steps);
}

static void resume_to(const char *dir, int kind, long steps)
{
    sl_run_options o = options(NULL, kind, steps, 0.0);
    sl_run_summary sum;
    char err[2048];
    int rc = sl_resume(dir, &o, &sum, err, sizeof(err));
    if (rc != SL_RUN_OK) fail_msg("resume of %s to step %ld: %s", dir, steps, err);
    assert_int_equal(sum.steps, steps);
}

static void read_ckpt(const char *dir, sl_checkpoint *k)
{
    char path[1200], err[1024];
    snprintf(path, sizeof(path), "%s/%s", dir, SL_CHECKPOINT_FILE);
    if (sl_checkpoint_read(path, k, NULL, err, sizeof(err)) != 0) fail_msg("%s", err);
}

/* the final states of two runs, as their end-of-run checkpoints hold them */
static void assert_same_state(const char *a, const char *b, const char *what)
{
    sl_checkpoint x, y;
    read_ckpt(a, &x);
    read_ckpt(b, &y);
    assert_int_equal(x.step, y.step);
    assert_true(x.time == y.time && x.dt == y.dt);
    assert_int_equal(x.nfields, y.nfields);
    for (int f = 0; f < x.nfields; f++) {
        assert_string_equal(x.field_name[f], y.field_name[f]);
        if (memcmp(x.field[f], y.field[f], x.n * x.real_size) != 0)
            fail_msg("%s: field %s differs after step %ld", what, x.field_name[f], x.step);
    }
    assert_memory_equal(x.id, y.id, x.n * 4);
    assert_memory_equal(x.kind, y.kind, x.n * 4);
    assert_true(x.nbody_values == y.nbody_values && x.ncontact_values == y.ncontact_values);
    if (x.nbody_values) assert_memory_equal(x.bodies, y.bodies, x.nbody_values * sizeof(double));
    if (x.ncontact_values)
        assert_memory_equal(x.contacts, y.contacts, x.ncontact_values * sizeof(double));
    assert_int_equal(x.has_drive, y.has_drive);
    if (x.has_drive) assert_memory_equal(x.drive, y.drive, sizeof(x.drive));
    printf("# %s: %zu particles, %d fields, %zu body and %zu contact values byte-identical at step "
           "%ld\n", what, x.n, x.nfields, x.nbody_values, x.ncontact_values, x.step);
    sl_checkpoint_free(&x);
    sl_checkpoint_free(&y);
}

/* one run of `total` steps against a run stopped at `stop` and resumed on `kind2` */
static void check_resume(const char *scene, const char *const *ov, int nov, int kind, int kind2,
                         long stop, long total, double every, const char *what)
{
    sl_scene sc;
    load(scene, ov, nov, &sc);
    char *one = tu_make_tmpdir("sl_one"), *two = tu_make_tmpdir("sl_two");
    run_to(&sc, ov, nov, one, kind, total, every);
    run_to(&sc, ov, nov, two, kind, stop, every);
    resume_to(two, kind2, total);
    assert_same_state(one, two, what);
    tu_rm_rf(one);
    tu_rm_rf(two);
    free(one);
    free(two);
}

static void test_resume_symplectic_c(void **s)
{
    check_resume("dam_break_2d.yaml", NULL, 0, SL_BACKEND_C, SL_BACKEND_C, 97, 240, 0.004,
                 "dam_break_2d symplectic, C, stopped at 97");
}

static void test_resume_verlet_c(void **s)
{
    const char *ov[] = {"numerics.integrator=verlet"};
    check_resume("dam_break_2d.yaml", ov, 1, SL_BACKEND_C, SL_BACKEND_C, 123, 240, 0.004,
                 "dam_break_2d Verlet, C, stopped at 123 (off the Euler step)");
}

static void test_resume_hbp_mdbc_c(void **s)
{
    check_resume("channel_hb_2d.yaml", NULL, 0, SL_BACKEND_C, SL_BACKEND_C, 60, 150, 0.0005,
                 "channel_hb_2d (HBP, mDBC), C, stopped at 60");
}

/* solids with DEM contacts: stopped while two bodies touch (from step 57) and one rests on the
 * floor, so the bodies' state and the tangential springs go through the checkpoint */
static void test_resume_bodies_contacts_c(void **s)
{
    check_resume("bodies_channel_2d.yaml", NULL, 0, SL_BACKEND_C, SL_BACKEND_C, 90, 160, 0.002,
                 "bodies_channel_2d (8 bodies, contacts), C, stopped at 90");
}

/* the pair kernel correction: its factors (field kc) are recomputed before every force pass,
 * so a resumed run must give the bytes of a run in one go with solids, walls and contacts */
static void test_resume_pair_correction_c(void **s)
{
    const char *ov[] = {"numerics.kernel_correction=pair"};
    check_resume("bodies_channel_2d.yaml", ov, 1, SL_BACKEND_C, SL_BACKEND_C, 90, 160, 0.002,
                 "bodies_channel_2d with kernel_correction: pair, C, stopped at 90");
}

/* RUN/name of two folders, byte for byte */
static void assert_same_file(const char *a, const char *b, const char *name)
{
    char pa[1200], pb[1200];
    snprintf(pa, sizeof pa, "%s/%s", a, name);
    snprintf(pb, sizeof pb, "%s/%s", b, name);
    char *x = tu_slurp(pa), *y = tu_slurp(pb);
    if (!x || !y) fail_msg("%s: missing in %s or %s", name, a, b);
    if (strcmp(x, y) != 0) fail_msg("%s differs between a run in one go and a resumed one", name);
    free(x);
    free(y);
}

/* the flow-rate drive: its force, integral and last mean velocity go through the checkpoint,
 * and the rows of drive.csv and bodies.csv a resumed run writes are those of a run in one go
 * (checkpoints every 0.002 s fall on body rows, every run.body_interval = 0.005 s) */
static void test_resume_drive_c(void **s)
{
    const char *ov[] = {"forces.mean_velocity=0.05", "forces.mean_velocity_time=0.005"};
    sl_scene sc;
    load("bodies_channel_2d.yaml", ov, 2, &sc);
    char *one = tu_make_tmpdir("sl_one"), *two = tu_make_tmpdir("sl_two");
    run_to(&sc, ov, 2, one, SL_BACKEND_C, 160, 0.002);
    run_to(&sc, ov, 2, two, SL_BACKEND_C, 90, 0.002);
    sl_checkpoint k;
    read_ckpt(two, &k);
    assert_true(k.has_drive && k.drive[0] != sc.body_force[0] && isfinite(k.drive[2]));
    sl_checkpoint_free(&k);
    resume_to(two, SL_BACKEND_C, 160);
    assert_same_state(one, two, "bodies_channel_2d with the flow-rate drive, C, stopped at 90");
    assert_same_file(one, two, "drive.csv");
    assert_same_file(one, two, "bodies.csv");
    tu_rm_rf(one);
    tu_rm_rf(two);
    free(one);
    free(two);
}

/* with a Verlet list: the checkpoint holds the list's reference positions, so the resumed run
 * rebuilds the very list and gives the same bytes (the dam break rebuilds its list on the way;
 * the HB channel has mDBC walls, whose ghosts keep lists, and a periodic axis) */
static void test_resume_verlet_list(void **s)
{
    const char *ov[] = {"numerics.neighbour_list=verlet"};
    check_resume("dam_break_2d.yaml", ov, 1, SL_BACKEND_C, SL_BACKEND_C, 97, 240, 0.004,
                 "dam_break_2d with a Verlet list, C, stopped at 97");
    check_resume("channel_hb_2d.yaml", ov, 1, SL_BACKEND_C, SL_BACKEND_C, 60, 150, 0.0005,
                 "channel_hb_2d with a Verlet list, C, stopped at 60");
    if (!have_cl) {
        printf("# the Verlet list resume across backends skipped: no OpenCL device\n");
        return;
    }
    check_resume("channel_hb_2d.yaml", ov, 1, SL_BACKEND_C, SL_BACKEND_OPENCL, 60, 150, 0.0005,
                 "channel_hb_2d with a Verlet list, C stopped at 60, resumed on OpenCL");
}

static void test_resume_opencl(void **s)
{
    if (!have_cl) skip();
    check_resume("dam_break_2d.yaml", NULL, 0, SL_BACKEND_OPENCL, SL_BACKEND_OPENCL, 97, 240,
                 0.004, "dam_break_2d, OpenCL, stopped at 97");
    check_resume("channel_hb_2d.yaml", NULL, 0, SL_BACKEND_OPENCL, SL_BACKEND_OPENCL, 60, 150,
                 0.0005, "channel_hb_2d, OpenCL, stopped at 60");
}

static void test_resume_across_backends(void **s)
{
    if (!have_cl) skip();
    check_resume("channel_hb_2d.yaml", NULL, 0, SL_BACKEND_C, SL_BACKEND_OPENCL, 60, 150, 0.0005,
                 "channel_hb_2d, C stopped at 60, resumed on OpenCL");
}

static void test_resume_cuda(void **s)
{
#ifdef SLUICE_HAVE_CUDA
    char why[256];
    if (sl_cuda_device_count(why, sizeof(why)) == 0) {
        printf("# CUDA resume skipped: no CUDA device (%s)\n", why);
        skip();
    }
    check_resume("dam_break_2d.yaml", NULL, 0, SL_BACKEND_CUDA, SL_BACKEND_CUDA, 97, 240, 0.004,
                 "dam_break_2d, CUDA, stopped at 97");
#else
    printf("# CUDA resume skipped: built without CUDA\n");
    skip();
#endif
}

/* ---- the command line: signals and faults ---- */

typedef struct child { pid_t pid; char out[1200], err[1200]; } child;

static child spawn(const char *dir, const char *fault, const char *const *args)
{
    child c;
    snprintf(c.out, sizeof(c.out), "%s.stdout", dir);
    snprintf(c.err, sizeof(c.err), "%s.stderr", dir);
    c.pid = fork();
    assert_true(c.pid >= 0);
    if (c.pid == 0) {
        int o = open(c.out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int e = open(c.err, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(o, 1);
        dup2(e, 2);
        if (fault) setenv("SLUICE_FAULT", fault, 1);
        else unsetenv("SLUICE_FAULT");
        const char *argv[24];
        int n = 0;
        argv[n++] = SL_TEST_BINARY;
        for (int i = 0; args[i] && n < 23; i++) argv[n++] = args[i];
        argv[n] = NULL;
        execv(SL_TEST_BINARY, (char *const *)argv);
        _exit(127);
    }
    return c;
}

static int wait_status(child *c)
{
    int st = 0;
    assert_int_equal(waitpid(c->pid, &st, 0), c->pid);
    assert_true(WIFEXITED(st));
    return WEXITSTATUS(st);
}

static char *child_text(const char *path)
{
    char *t = tu_slurp(path);
    return t ? t : strdup("");
}

static void scene_path(char *buf, size_t len, const char *scene)
{
    snprintf(buf, len, "%s/cases/%s", tu_source_dir(), scene);
}

static void sleep_s(double s)
{
    struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
    nanosleep(&ts, NULL);
}

/* every file a reader can see is whole: the checkpoint (if any) and each listed snapshot */
static int count_readable(const char *dir, int *has_ckpt)
{
    char path[1200], err[1024];
    sl_checkpoint k;
    snprintf(path, sizeof(path), "%s/%s", dir, SL_CHECKPOINT_FILE);
    *has_ckpt = access(path, F_OK) == 0;
    if (*has_ckpt) {
        if (sl_checkpoint_read(path, &k, NULL, err, sizeof(err)) != 0) fail_msg("partial checkpoint: %s", err);
        sl_checkpoint_free(&k);
    }
    int n = 0;
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL) {
        if (strncmp(e->d_name, "snap_", 5) != 0) continue;
        sl_particles pt;
        double t;
        long step;
        snprintf(path, sizeof(path), "%s/%s", dir, e->d_name);
        if (sl_snapshot_read(path, &pt, &t, &step, err, sizeof(err)) != 0) fail_msg("partial snapshot: %s", err);
        sl_particles_free(&pt);
        n++;
    }
    if (d) closedir(d);
    return n;
}

static void test_sigterm_then_resume(void **s)
{
    char *dir = tu_make_tmpdir("sl_sigterm"), scene[1024];
    scene_path(scene, sizeof(scene), "dam_break_2d.yaml");
    const char *args[] = {"run", scene, "--backend", "c", "--out", dir, "--force", "--quiet",
                          "--checkpoint-every", "0.01", NULL};
    child c = spawn(dir, NULL, args);
    sleep_s(2.0);
    kill(c.pid, SIGTERM);
    assert_int_equal(wait_status(&c), 128 + SIGTERM);
    char *out = child_text(c.out);
    assert_non_null(strstr(out, "stopped by signal 15"));
    assert_non_null(strstr(out, "continue with: sluice resume"));
    int has_ckpt = 0;
    int snaps = count_readable(dir, &has_ckpt);
    assert_true(has_ckpt && snaps >= 2);
    sl_checkpoint k;
    read_ckpt(dir, &k);
    long stopped = k.step;
    sl_checkpoint_free(&k);
    char steps[32];
    snprintf(steps, sizeof(steps), "%ld", stopped + 50);
    const char *rargs[] = {"resume", dir, "--max-steps", steps, "--quiet", NULL};
    child r = spawn(dir, NULL, rargs);
    assert_int_equal(wait_status(&r), 0);
    read_ckpt(dir, &k);
    assert_int_equal(k.step, stopped + 50);
    sl_checkpoint_free(&k);
    printf("# SIGTERM at step %ld: exit 143, checkpoint and %d snapshots whole; resumed to step %ld\n",
           stopped, snaps, stopped + 50);
    free(out);
    tu_rm_rf(dir);
    free(dir);
}

/* checkpoints every step, so that signals land while one is being written */
static void test_second_signal_never_partial(void **s)
{
    char scene[1024];
    scene_path(scene, sizeof(scene), "dam_break_2d.yaml");
    int with_ckpt = 0, trials = 8;
    uint64_t seed = 12345;
    for (int t = 0; t < trials; t++) {
        char *dir = tu_make_tmpdir("sl_sig2");
        const char *args[] = {"run", scene, "--backend", "c", "--out", dir, "--force", "--quiet",
                              "--checkpoint-every", "1e-6", NULL};
        child c = spawn(dir, NULL, args);
        sleep_s(0.4 + 1.2 * tu_rand(&seed));
        kill(c.pid, SIGTERM);
        sleep_s(0.02 * tu_rand(&seed));
        kill(c.pid, SIGTERM);
        assert_int_equal(wait_status(&c), 128 + SIGTERM);
        int has = 0;
        count_readable(dir, &has);
        with_ckpt += has;
        tu_rm_rf(dir);
        free(dir);
    }
    printf("# %d double-SIGTERM trials: every checkpoint and snapshot on disk whole (%d had a "
           "checkpoint)\n", trials, with_ckpt);
}

static void test_disk_full(void **s)
{
    char *dir = tu_make_tmpdir("sl_full"), scene[1024];
    scene_path(scene, sizeof(scene), "dam_break_2d.yaml");
    /* files written: scene copy, overrides, run_info, snap 0 + index, checkpoint, snap 1 + ... */
    const char *args[] = {"run", scene, "--backend", "c", "--out", dir, "--force", "--quiet",
                          "--until", "0.2", "--checkpoint-every", "0.04", NULL};
    child c = spawn(dir, "write:9", args);
    assert_int_equal(wait_status(&c), 1);
    char *err = child_text(c.err);
    assert_non_null(strstr(err, "No space left on device (simulated by SLUICE_FAULT)"));
    assert_non_null(strstr(err, dir));
    assert_non_null(strstr(err, "kept: "));
    int has = 0, snaps = count_readable(dir, &has);
    assert_true(snaps >= 1);
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL)
        if (strstr(e->d_name, ".tmp")) fail_msg("temporary file %s left behind", e->d_name);
    if (d) closedir(d);
    printf("# simulated full disk: exit 1, '%.*s...', %d snapshots%s kept\n", 60, err, snaps,
           has ? " and the checkpoint" : "");
    free(err);
    tu_rm_rf(dir);
    free(dir);
}

static void test_device_error(void **s)
{
    if (!have_cl) skip();
    char *dir = tu_make_tmpdir("sl_devfail"), scene[1024];
    scene_path(scene, sizeof(scene), "dam_break_2d.yaml");
    const char *args[] = {"run", scene, "--backend", "opencl", "--out", dir, "--force", "--quiet",
                          "--checkpoint-every", "0.005", NULL};
    child c = spawn(dir, "launch:fluid_forces:300", args);
    assert_int_equal(wait_status(&c), 1);
    char *err = child_text(c.err);
    assert_non_null(strstr(err, "clEnqueueNDRangeKernel failed for fluid_forces: CL_OUT_OF_RESOURCES"));
    assert_non_null(strstr(err, "checkpoint.h5"));
    int has = 0;
    count_readable(dir, &has);
    assert_true(has);
    free(err);
    tu_rm_rf(dir);
    free(dir);
}

static void test_device_too_small(void **s)
{
    if (!have_cl) skip();
    char *dir = tu_make_tmpdir("sl_devmem"), scene[1024];
    scene_path(scene, sizeof(scene), "dam_break_3d.yaml");
    const char *args[] = {"run", scene, "--backend", "opencl", "--out", dir, "--force", "--quiet", NULL};
    child c = spawn(dir, "device_memory:1048576", args);
    assert_int_equal(wait_status(&c), 2);
    char *err = child_text(c.err);
    assert_non_null(strstr(err, "of device memory, the device has 1.0 MiB"));
    assert_non_null(strstr(err, "use --backend c or a coarser numerics.dp"));
    printf("# %s", err);
    int has = 0;
    assert_int_equal(count_readable(dir, &has), 0);
    free(err);
    tu_rm_rf(dir);
    free(dir);
}

static void test_resume_refusals(void **s)
{
    char *dir = tu_make_tmpdir("sl_refuse"), scene[1024], path[1200];
    scene_path(scene, sizeof(scene), "dam_break_2d.yaml");
    const char *nock[] = {"run", scene, "--backend", "c", "--out", dir, "--force", "--quiet",
                          "--max-steps", "5", NULL};
    child c = spawn(dir, NULL, nock);
    assert_int_equal(wait_status(&c), 0);
    const char *res[] = {"resume", dir, NULL};
    c = spawn(dir, NULL, res);
    assert_int_equal(wait_status(&c), 2);
    char *err = child_text(c.err);
    assert_non_null(strstr(err, "no checkpoint to resume from"));
    free(err);
    const char *with[] = {"run", scene, "--backend", "c", "--out", dir, "--force", "--quiet",
                          "--max-steps", "5", "--checkpoint-every", "1", NULL};
    c = spawn(dir, NULL, with);
    assert_int_equal(wait_status(&c), 0);
    const char *set[] = {"resume", dir, "--set", "numerics.dp=0.02", NULL};
    c = spawn(dir, NULL, set);
    assert_int_equal(wait_status(&c), 2);
    err = child_text(c.err);
    assert_non_null(strstr(err, "--set, --out and --force do not apply"));
    free(err);
    snprintf(path, sizeof(path), "%s/overrides.txt", dir);
    FILE *f = fopen(path, "w");
    fputs("numerics.precision=float64\n", f);
    fclose(f);
    c = spawn(dir, NULL, res);
    assert_int_equal(wait_status(&c), 2);
    err = child_text(c.err);
    assert_non_null(strstr(err, "changed since it was written"));
    free(err);
    /* a new run in the folder (--force) without checkpoints leaves none of the old run's */
    c = spawn(dir, NULL, nock);
    assert_int_equal(wait_status(&c), 0);
    snprintf(path, sizeof(path), "%s/%s", dir, SL_CHECKPOINT_FILE);
    assert_int_equal(access(path, F_OK), -1);
    snprintf(path, sizeof(path), "%s/run_info.txt", dir);
    char *info = tu_slurp(path);
    assert_non_null(info);
    assert_non_null(strstr(info, "sluice: " SLUICE_VERSION));
    assert_non_null(strstr(info, "build: "));
    assert_non_null(strstr(info, "backend: c"));
    free(info);
    tu_rm_rf(dir);
    free(dir);
}

int main(void)
{
    have_cl = tu_have_opencl();
    if (have_cl < 0) return 1;
    if (!have_cl) printf("# the OpenCL cases skip: no OpenCL device\n");
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resume_symplectic_c),
        cmocka_unit_test(test_resume_verlet_c),
        cmocka_unit_test(test_resume_hbp_mdbc_c),
        cmocka_unit_test(test_resume_bodies_contacts_c),
        cmocka_unit_test(test_resume_pair_correction_c),
        cmocka_unit_test(test_resume_drive_c),
        cmocka_unit_test(test_resume_verlet_list),
        cmocka_unit_test(test_resume_opencl),
        cmocka_unit_test(test_resume_across_backends),
        cmocka_unit_test(test_resume_cuda),
        cmocka_unit_test(test_sigterm_then_resume),
        cmocka_unit_test(test_second_signal_never_partial),
        cmocka_unit_test(test_disk_full),
        cmocka_unit_test(test_device_error),
        cmocka_unit_test(test_device_too_small),
        cmocka_unit_test(test_resume_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
