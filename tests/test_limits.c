/* test_limits.c: scenes of absurd size are refused before anything is allocated, by the loader
 * (count, grid, snapshots, derived constants) and by setup (sl_setup_check_size, for scenes
 * built by hand through the API), with messages naming the keys, the estimate and the limit;
 * the particle estimate against what setup generates (docs/hardening.md, docs/scene.md), and
 * the particles and mDBC ghost offsets of obstacles. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sluice/scene.h"
#include "params.h"
#include "setup.h"

#define ERRLEN 2048

static void load_ok(const char *rel, const char *const *ov, int n, sl_scene *s)
{
    char path[1024], err[ERRLEN];
    snprintf(path, sizeof path, "%s/%s", SL_TEST_SOURCE_DIR, rel);
    int rc = sl_scene_load(path, ov, n, s, err, sizeof err);
    if (rc != 0) print_error("%s: unexpected error: %s\n", rel, err);
    assert_int_equal(rc, 0);
}

/* err is one line holding every one of the NULL-terminated substrings */
static void expect_subs(const char *err, const char *const *subs)
{
    assert_null(strchr(err, '\n'));
    for (int i = 0; subs[i]; i++) {
        if (!strstr(err, subs[i])) print_error("message '%s' lacks '%s'\n", err, subs[i]);
        assert_non_null(strstr(err, subs[i]));
    }
}

static void expect_load_error(const char *rel, const char *const *ov, int n, const char *const *subs)
{
    char path[1024], err[ERRLEN];
    sl_scene s;
    snprintf(path, sizeof path, "%s/%s", SL_TEST_SOURCE_DIR, rel);
    assert_int_not_equal(sl_scene_load(path, ov, n, &s, err, sizeof err), 0);
    expect_subs(err, subs);
}

/* sl_setup_check_size refuses sc (ram_bytes of memory) with every substring in its message */
static void expect_refused(const sl_scene *sc, double ram_bytes, const char *const *subs)
{
    char err[ERRLEN] = "";
    assert_int_not_equal(sl_setup_check_size(sc, ram_bytes, NULL, err, sizeof err), 0);
    expect_subs(err, subs);
}

/* ---- the estimate ---- */
/* the model setup derives for sc (which must build) */
static sl_model build(const sl_scene *sc)
{
    sl_model m;
    sl_particles pt;
    char err[ERRLEN];
    int rc = sl_setup_build(sc, &m, &pt, err, sizeof err);
    if (rc != 0) print_error("%s: %s\n", sc->path, err);
    assert_int_equal(rc, 0);
    assert_int_equal(m.n, pt.n);
    sl_particles_free(&pt);
    return m;
}

/* builds the scene and returns the particles generated; *estimate: setup's upper bound */
static size_t build_count(const sl_scene *sc, double *estimate)
{
    char err[ERRLEN];
    assert_int_equal(sl_setup_check_size(sc, 0.0, estimate, err, sizeof err), 0);
    return build(sc).n;
}

static void test_estimate_exact(void **state)
{
    static const char *const exact[] = {"cases/dam_break_2d.yaml", "cases/hydrostatic_2d.yaml",
                                        "cases/poiseuille_2d.yaml", "cases/channel_hb_2d.yaml",
                                        "tests/scenes/minimal.yaml", NULL};
    for (int i = 0; exact[i]; i++) {
        sl_scene sc;
        double est;
        load_ok(exact[i], NULL, 0, &sc);
        size_t n = build_count(&sc, &est);
        if ((double)n != est) print_error("%s: %zu particles, estimate %.17g\n", exact[i], n, est);
        assert_true((double)n == est);
    }
}

/* pipes: the disc is bounded by the cells inside radius R + dp / sqrt 2 */
static void test_estimate_pipe_bound(void **state)
{
    static const char *const pipes[] = {"tests/scenes/good_pipe_3d.yaml",
                                        "tests/scenes/good_pipe_block.yaml", NULL};
    for (int i = 0; pipes[i]; i++) {
        sl_scene sc;
        double est;
        load_ok(pipes[i], NULL, 0, &sc);
        size_t n = build_count(&sc, &est);
        assert_true((double)n <= est && est <= 1.2 * (double)n);
    }
}

/* a box wider than 4096 dp used to fail as "out of memory" (fixed-size coordinate lists) */
static void test_wide_box(void **state)
{
    static const char text[] =
        "dimensions: 2\n"
        "domain: {min: [-0.1, -0.1], max: [50.1, 1.1]}\n"
        "fluid: {density: 1000.0, sound_speed: 20.0}\n"
        "numerics: {dp: 0.01}\n"
        "run: {end_time: 1.0}\n"
        "geometry:\n"
        "  - box: {min: [0.0, 0.0], max: [50.0, 1.0], layers: 3}\n"
        "  - fluid_block: {min: [0.0, 0.0], max: [1.0, 0.5]}\n";
    sl_scene sc;
    char err[ERRLEN];
    double est;
    assert_int_equal(sl_scene_load_text("wide_box.yaml", text, strlen(text), NULL, 0, &sc, err,
                                        sizeof err), 0);
    size_t n = build_count(&sc, &est);
    /* walls: 2 x 3 layers x (5000 + 6) along x, 2 x 3 x 100 along y; fluid 100 x 50 */
    assert_int_equal(n, 2 * 3 * 5006 + 2 * 3 * 100 + 100 * 50);
    assert_true((double)n == est);
}

/* ---- obstacles ---- */
/* loads a scene of one obstacle (the piece's mapping) in dim dimensions at dp 0.1, with the
 * wall model walls */
static void load_obstacle(sl_scene *sc, int dim, const char *obstacle, const char *walls)
{
    char text[1024], err[ERRLEN];
    int n = snprintf(text, sizeof text, "dimensions: %d\n%s\nfluid: {density: 1000.0, "
                     "sound_speed: 20.0}\nnumerics: {dp: 0.1, walls: %s}\nrun: {end_time: 1.0}\n"
                     "geometry:\n  - obstacle: %s\n", dim,
                     dim == 3 ? "domain: {min: [-1, -1, -1], max: [2, 2, 2]}"
                              : "domain: {min: [-1, -1], max: [2, 2]}", walls, obstacle);
    assert_true(n > 0 && (size_t)n < sizeof text);
    int rc = sl_scene_load_text("obstacle.yaml", text, (size_t)n, NULL, 0, sc, err, sizeof err);
    if (rc != 0) print_error("%s\n", err);
    assert_int_equal(rc, 0);
}

/* a hollow shell `layers` deep, solid when the layers meet; the estimate is exact */
static void test_obstacle_count(void **state)
{
    static const struct { int dim; const char *piece; size_t n; } cases[] = {
        {3, "{min: [0, 0, 0], max: [0.6, 0.6, 0.6], layers: 1}", 6 * 6 * 6 - 4 * 4 * 4},
        {3, "{min: [0, 0, 0], max: [0.6, 0.6, 0.6], layers: 2}", 6 * 6 * 6 - 2 * 2 * 2},
        {3, "{min: [0, 0, 0], max: [0.6, 0.6, 0.6]}", 6 * 6 * 6},
        {3, "{min: [0, 0, 0], max: [0.65, 0.4, 1.0], layers: 1}", 6 * 4 * 10 - 4 * 2 * 8},
        {2, "{min: [0, 0], max: [0.6, 0.6], layers: 1}", 6 * 6 - 4 * 4},
        {2, "{min: [0, 0], max: [1.0, 0.3], layers: 1}", 10 * 3 - 8 * 1},
        {2, "{min: [0, 0], max: [1.0, 0.2], layers: 8}", 10 * 2},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        sl_scene sc;
        double est;
        load_obstacle(&sc, cases[i].dim, cases[i].piece, "dbc");
        size_t n = build_count(&sc, &est);
        if (n != cases[i].n)
            print_error("%s: %zu particles, expected %zu\n", cases[i].piece, n, cases[i].n);
        assert_int_equal(n, cases[i].n);
        assert_true((double)n == est);
    }
}

/* the count its header gives: fluid 47 x 78 x 35; the tank's one-layer shell, open on top;
 * the obstacle 14 x 14 x 52 less its core 12 x 12 x 50 */
static void test_bench_dam_break_3d_count(void **state)
{
    sl_scene sc;
    double est;
    load_ok("cases/bench_dam_break_3d.yaml", NULL, 0, &sc);
    size_t fluid = 47 * 78 * 35, obstacle = 14 * 14 * 52 - 12 * 12 * 50;
    size_t tank = 2 * 80 * 48 + 2 * 188 * 48 + 188 * 78;
    assert_int_equal(build_count(&sc, &est), fluid + tank + obstacle);
    assert_int_equal(fluid + tank + obstacle, 171694);
    assert_true(est == 171694.0);
}

/* the ghost offset of the wall particle at r: mirrored through the nearest face, edge or corner */
static void expect_ghost(const sl_particles *pt, const double r[3], const double o[3])
{
    for (size_t i = 0; i < pt->n; i++) {
        if (fabs(pt->x[i] - r[0]) > 1e-9 || fabs(pt->y[i] - r[1]) > 1e-9 ||
            fabs(pt->z[i] - r[2]) > 1e-9)
            continue;
        assert_int_equal(pt->kind[i], SL_KIND_BOUNDARY);
        if (fabs(pt->gox[i] - o[0]) > 1e-9 || fabs(pt->goy[i] - o[1]) > 1e-9 ||
            fabs(pt->goz[i] - o[2]) > 1e-9)
            print_error("ghost of (%g, %g, %g): (%g, %g, %g), expected (%g, %g, %g)\n", r[0], r[1],
                        r[2], pt->gox[i], pt->goy[i], pt->goz[i], o[0], o[1], o[2]);
        assert_true(fabs(pt->gox[i] - o[0]) <= 1e-9 && fabs(pt->goy[i] - o[1]) <= 1e-9 &&
                    fabs(pt->goz[i] - o[2]) <= 1e-9);
        return;
    }
    print_error("no particle at (%g, %g, %g)\n", r[0], r[1], r[2]);
    fail();
}

/* mDBC: every obstacle particle's ghost lies outside the block, in the fluid */
static void test_obstacle_ghosts(void **state)
{
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    char err[ERRLEN];
    load_obstacle(&sc, 3, "{min: [0, 0, 0], max: [0.6, 0.6, 0.8], layers: 2}", "mdbc");
    assert_int_equal(sl_setup_build(&sc, &m, &pt, err, sizeof err), 0);
    expect_ghost(&pt, (const double[]){0.05, 0.25, 0.35}, (const double[]){-0.1, 0, 0});
    expect_ghost(&pt, (const double[]){0.15, 0.35, 0.45}, (const double[]){-0.3, 0, 0});
    expect_ghost(&pt, (const double[]){0.35, 0.55, 0.45}, (const double[]){0, 0.1, 0});
    expect_ghost(&pt, (const double[]){0.25, 0.35, 0.75}, (const double[]){0, 0, 0.1});
    expect_ghost(&pt, (const double[]){0.05, 0.05, 0.35}, (const double[]){-0.1, -0.1, 0});
    expect_ghost(&pt, (const double[]){0.15, 0.15, 0.45}, (const double[]){-0.3, -0.3, 0});
    expect_ghost(&pt, (const double[]){0.55, 0.05, 0.75}, (const double[]){0.1, -0.1, 0.1});
    expect_ghost(&pt, (const double[]){0.15, 0.05, 0.45}, (const double[]){0, -0.1, 0});
    for (size_t i = 0; i < pt.n; i++) { /* the ghost is outside [min, max] */
        double g[3] = {pt.x[i] + pt.gox[i], pt.y[i] + pt.goy[i], pt.z[i] + pt.goz[i]};
        assert_true(g[0] < 0.0 || g[0] > 0.6 || g[1] < 0.0 || g[1] > 0.6 || g[2] < 0.0 || g[2] > 0.8);
    }
    sl_particles_free(&pt);
    load_obstacle(&sc, 2, "{min: [0, 0], max: [0.3, 0.4], layers: 1}", "mdbc");
    assert_int_equal(sl_setup_build(&sc, &m, &pt, err, sizeof err), 0);
    assert_int_equal(pt.n, 3 * 4 - 1 * 2);
    expect_ghost(&pt, (const double[]){0.25, 0.35, 0}, (const double[]){0.1, 0.1, 0});
    expect_ghost(&pt, (const double[]){0.05, 0.15, 0}, (const double[]){-0.1, 0, 0});
    expect_ghost(&pt, (const double[]){0.15, 0.05, 0}, (const double[]){0, -0.1, 0});
    sl_particles_free(&pt);
}

/* ---- refused by the loader ---- */
static void test_loader_limits(void **state)
{
    expect_load_error("tests/scenes/bad_too_many_particles_3d.yaml", NULL, 0, (const char *[]){
        "bad_too_many_particles_3d.yaml:9: numerics.dp: ", "~5.88e+09 particles",
        "limit 2147483647 = 2^31-1", NULL});
    expect_load_error("tests/scenes/bad_grid_cells.yaml", NULL, 0, (const char *[]){
        "bad_grid_cells.yaml:5: domain.max: ", "~1.46e+15 cells of 2h = 0.026 m", "limit 1e9", NULL});
    expect_load_error("tests/scenes/bad_zero_dp.yaml", NULL, 0, (const char *[]){
        "bad_zero_dp.yaml:7: numerics.dp: ", "must be > 0 (got 0)", NULL});
    expect_load_error("tests/scenes/bad_layers_huge.yaml", NULL, 0, (const char *[]){
        "bad_layers_huge.yaml:12: geometry[0].box.layers: ", "must be an integer (got 1.0e300)", NULL});
    const char *f = "tests/scenes/minimal.yaml";
    expect_load_error(f, (const char *[]){"numerics.dp=1e-320"}, 1, (const char *[]){
        "minimal.yaml:0: numerics.dp: ", "h^dimensions = 0 is not a positive normal float32 number", NULL});
    expect_load_error(f, (const char *[]){"numerics.dp=1e-10"}, 1, (const char *[]){
        ":0: numerics.dp: ", "1 / h^(dimensions + 2) (the kernel gradient normalisation) = 3.50128e+39",
        "float32", NULL});
    expect_load_error(f, (const char *[]){"numerics.dp=.nan"}, 1, (const char *[]){
        ":0: numerics.dp: ", "must be a finite number", NULL});
    expect_load_error(f, (const char *[]){"numerics.dp=-.inf"}, 1, (const char *[]){
        ":0: numerics.dp: ", "must be a finite number", NULL});
    expect_load_error(f, (const char *[]){"numerics.dp=1e999"}, 1, (const char *[]){
        ":0: numerics.dp: ", "must be a finite number", NULL});
    expect_load_error(f, (const char *[]){"run.output_interval=1e-9"}, 1, (const char *[]){
        ":0: run.output_interval: ", "1e+09 snapshots (limit 1e6)", NULL});
    expect_load_error(f, (const char *[]){"domain.max=[1e308, 1]"}, 1, (const char *[]){
        ":0: domain.max: ", "1e+308 is beyond the largest float32 number", NULL});
    expect_load_error(f, (const char *[]){"domain.max=[1e308, 1]", "numerics.precision=float64"}, 2,
                      (const char *[]){":0: domain.max: ", "~inf cells of 2h", "limit 1e9", NULL});
}

/* ---- refused by setup, for scenes built through the API ---- */
static void test_setup_count(void **state)
{
    sl_scene sc;
    load_ok("tests/scenes/bad_too_many_particles_3d.yaml", (const char *[]){"numerics.dp=0.01"}, 1,
            &sc);
    sc.dp = 0.0005;   /* past the loader: setup checks again before allocating */
    expect_refused(&sc, 0.0, (const char *[]){"bad_too_many_particles_3d.yaml: numerics.dp: ",
                   "dp = 0.0005 m would make ~5.", "particles (limit 2147483647 = 2^31-1", NULL});
    double est = sl_setup_estimate(&sc);
    assert_true(est > 5.8e9 && est < 6.0e9);
}

static void test_setup_memory(void **state)
{
    sl_scene sc;
    double n;
    char err[ERRLEN];
    load_ok("tests/scenes/minimal.yaml", NULL, 0, &sc);
    assert_int_equal(sl_setup_check_size(&sc, 1e12, &n, err, sizeof err), 0);
    assert_true(n == sl_setup_estimate(&sc));
    assert_true(n == 2 * 3 * 46 + 2 * 3 * 40 + 20 * 20); /* minimal.yaml: box walls, block */
    expect_refused(&sc, 1e5, (const char *[]){"minimal.yaml: numerics.dp: ",
                   "particles at dp = 0.02 m need ~", "B per particle", "physical memory", NULL});
    /* the memory this machine reports is the one /proc/meminfo gives */
    FILE *f = fopen("/proc/meminfo", "r");
    double kib = 0.0;
    if (f) {
        assert_int_equal(fscanf(f, "MemTotal: %lf kB", &kib), 1);
        fclose(f);
        double ram = sl_setup_physical_memory();
        assert_true(fabs(ram - 1024.0 * kib) < 0.01 * ram);
    }
}

static void test_setup_absurd(void **state)
{
    sl_scene base, sc;
    load_ok("tests/scenes/minimal.yaml", NULL, 0, &base);
    const double bad_dp[] = {0.0, -0.01, NAN, INFINITY};
    for (int i = 0; i < 4; i++) {
        sc = base;
        sc.dp = bad_dp[i];
        expect_refused(&sc, 0.0, (const char *[]){"numerics.dp: needs a finite dp > 0", NULL});
    }
    sc = base;
    sc.h_over_dp = NAN;
    expect_refused(&sc, 0.0, (const char *[]){"h_over_dp in [1, 3]", NULL});
    sc = base;
    sc.pieces[0].layers = 2147483647;
    expect_refused(&sc, 0.0, (const char *[]){":14: geometry[0]: layers must be 1 to 8", NULL});
    sc = base;   /* 5e29 dp long, 1e-15 dp thin: no particle, but (long) of 5e29 was UB */
    sc.pieces[1].hi[0] = 1e28;
    sc.pieces[1].hi[1] = nextafter(sc.pieces[1].lo[1], 1.0);
    expect_refused(&sc, 0.0, (const char *[]){
                   ":15: geometry[1].fluid_block: spans ~5e+29 numerics.dp", "limit 2147483647", NULL});
    sc = base;
    sc.pieces[1].hi[1] = NAN;
    expect_refused(&sc, 0.0, (const char *[]){"geometry[1]: max must be > min", NULL});
    sc = base;
    sc.domain_hi[0] = 1e300;
    expect_refused(&sc, 0.0, (const char *[]){"minimal.yaml: domain: the neighbour grid would have ~",
                   "limit 1e9", NULL});
    sc = base;
    sc.n_pieces = SL_MAX_PIECES + 1;
    expect_refused(&sc, 0.0, (const char *[]){"geometry: 33 pieces (limit 32)", NULL});
}

/* sl_setup_build itself refuses (and allocates nothing: pt stays empty) */
static void test_build_refuses(void **state)
{
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    char err[ERRLEN];
    load_ok("tests/scenes/minimal.yaml", NULL, 0, &sc);
    sc.dp = 1e-7;
    assert_int_not_equal(sl_setup_build(&sc, &m, &pt, err, sizeof err), 0);
    expect_subs(err, (const char *[]){"neighbour grid", "limit 1e9", NULL});
    assert_null(pt.x);
    assert_int_equal(pt.n, 0);
}

/* ---- numerics.cell_size ---- */
/* the model setup derives: its stencil reach and grid */
static sl_model built_model(const char *rel, const char *const *ov, int n)
{
    sl_scene sc;
    load_ok(rel, ov, n, &sc);
    return build(&sc);
}

/* auto takes cells of h only in 3D with h/dp >= 1.5 (the measured win); 2h and h force either;
 * the grid has floor(L / (2h / reach)) cells per axis */
static void test_cell_size(void **state)
{
    const char *b3 = "cases/bench_dam_break_3d.yaml";
    sl_model m = built_model(b3, NULL, 0);
    assert_int_equal(m.cell_reach, 2);
    for (int a = 0; a < 3; a++) {
        assert_int_equal(m.ncell[a], (int)floor(m.len[a] / m.h));
        assert_true(m.cell_size[a] >= m.h);
    }
    m = built_model(b3, (const char *[]){"numerics.cell_size=2h"}, 1);
    assert_int_equal(m.cell_reach, 1);
    for (int a = 0; a < 3; a++) assert_int_equal(m.ncell[a], (int)floor(m.len[a] / m.support));
    m = built_model("cases/dam_break_3d.yaml", NULL, 0);       /* h/dp = 1.3 */
    assert_int_equal(m.cell_reach, 1);
    m = built_model("cases/bench_dam_break_2d.yaml", NULL, 0); /* 2D */
    assert_int_equal(m.cell_reach, 1);
    m = built_model("cases/bench_dam_break_2d.yaml", (const char *[]){"numerics.cell_size=h"}, 1);
    assert_int_equal(m.cell_reach, 2);
    assert_int_equal(m.ncell[0], (int)floor(m.len[0] / m.h));
    expect_load_error(b3, (const char *[]){"numerics.cell_size=4h"}, 1,
                      (const char *[]){":0: numerics.cell_size: ", "auto, 2h, h", "'4h'", NULL});
}

/* a periodic axis needs 2 reach + 1 cells, so that no cell is visited twice; the loader's
 * 3 x 2h rule leaves at least 6 cells of h. The shortest periodic axis it accepts (the 16 mm
 * channel at h = 16/6 mm) builds with cells of h; a shorter one is refused by the loader. */
static void test_cell_size_periodic(void **state)
{
    const char *ch = "cases/channel_newtonian_2d.yaml";
    const char *ov[] = {"numerics.cell_size=h", "numerics.dp=0.002", "numerics.h_over_dp=1.3333333"};
    sl_model m = built_model(ch, ov, 3);
    assert_int_equal(m.cell_reach, 2);
    assert_true(m.periodic[0]);
    assert_int_equal(m.ncell[0], 6);
    const char *shorter[] = {"numerics.cell_size=h", "numerics.dp=0.002", "numerics.h_over_dp=1.5"};
    expect_load_error(ch, shorter, 3, (const char *[]){"periodic", NULL});
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_estimate_exact),  cmocka_unit_test(test_estimate_pipe_bound),
        cmocka_unit_test(test_wide_box),        cmocka_unit_test(test_obstacle_count),
        cmocka_unit_test(test_obstacle_ghosts), cmocka_unit_test(test_bench_dam_break_3d_count),
        cmocka_unit_test(test_loader_limits),
        cmocka_unit_test(test_setup_count),     cmocka_unit_test(test_setup_memory),
        cmocka_unit_test(test_setup_absurd),    cmocka_unit_test(test_build_refuses),
        cmocka_unit_test(test_cell_size),       cmocka_unit_test(test_cell_size_periodic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
