/* test_placement.c: random placement of solids (`count`, `volume_fraction`, `region`, `seed`;
 * src/solids.c, docs/scene.md "Solids"). The same seed gives the same bodies and another seed
 * others; every pair of bodies keeps a gap >= dp (minimum image on the periodic axis), every
 * body keeps >= dp from the walls and lies in its region; the count from a volume fraction; a
 * 40% area fraction in a periodic channel places (timed: cases/dense_channel_2d.yaml); an
 * impossible fraction fails saying so; the 3D path with spheres in a box and in a pipe. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "sluice/bodies.h"
#include "params.h"
#include "setup.h"

#define DP 0.0005

/* a 2D channel 0.07 m long (periodic), walls at y = 0 and 0.04 (3 layers of dp = 0.5 mm),
 * filled or not, with the given solids list */
static int channel_text(char *buf, size_t len, int fill, const char *solids)
{
    return snprintf(buf, len,
                    "dimensions: 2\n"
                    "domain: {min: [0.0, -0.002], max: [0.07, 0.042], periodic: [true, false]}\n"
                    "fluid: {density: 1000.0, viscosity: 1.0e-6, sound_speed: 10.0}\n"
                    "numerics: {dp: %g}\n"
                    "run: {end_time: 0.1}\n"
                    "geometry:\n"
                    "  - channel: {y_min: 0.0, y_max: 0.04, layers: 3, fill: %s}\n"
                    "solids:\n%s", DP, fill ? "true" : "false", solids);
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* scene text -> scene, particles and bodies; the return of the first step that fails */
static int build_text(const char *text, sl_scene *sc, sl_model *m, sl_particles *pt,
                      sl_bodies *B, char *err, size_t errlen)
{
    if (sl_scene_load_text("place.yaml", text, strlen(text), NULL, 0, sc, err, errlen) != 0)
        return -1;
    if (sl_setup_build(sc, m, pt, err, errlen) != 0) return -1;
    int rc = sl_solids_build(sc, m, pt, B, err, errlen);
    if (rc != 0) sl_particles_free(pt);
    return rc;
}

static void build_ok(const char *text, sl_scene *sc, sl_model *m, sl_particles *pt, sl_bodies *B)
{
    char err[1024];
    if (build_text(text, sc, m, pt, B, err, sizeof err) != 0) fail_msg("%s", err);
}

static void build_fails(const char *text, const char *const *needles)
{
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    sl_bodies B;
    char err[1024];
    assert_int_not_equal(build_text(text, &sc, &m, &pt, &B, err, sizeof err), 0);
    for (int i = 0; needles[i]; i++)
        if (!strstr(err, needles[i])) fail_msg("expected '%s' in: %s", needles[i], err);
}

/* x - y with the minimum image on periodic axes */
static void min_image(const sl_scene *sc, const double *x, const double *y, double d[3])
{
    for (int a = 0; a < 3; a++) {
        d[a] = a < sc->dim ? x[a] - y[a] : 0.0;
        if (a < sc->dim && sc->periodic[a]) {
            double len = sc->domain_hi[a] - sc->domain_lo[a];
            if (d[a] > 0.5 * len) d[a] -= len;
            if (d[a] < -0.5 * len) d[a] += len;
        }
    }
}

static double norm(const double d[3]) { return sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]); }

/* bodies standing in empty space are their own symmetric lattice: the centre of mass is the
 * drawn centre, so the placement's promises hold for b->x exactly: gap >= dp between every
 * pair, >= dp from the walls y = 0 and 0.04 (r = radius), inside the region */
static void check_centres(const sl_scene *sc, const sl_bodies *B, double r, const double lo[3],
                          const double hi[3], int wrap_x)
{
    const double tol = 1e-12;
    double closest = HUGE_VAL;
    for (int i = 0; i < B->n; i++) {
        const double *x = B->b[i].x;
        for (int j = i + 1; j < B->n; j++) {
            double d[3];
            min_image(sc, x, B->b[j].x, d);
            double gap = norm(d) - 2.0 * r;
            closest = gap < closest ? gap : closest;
            if (gap < sc->dp - tol) fail_msg("bodies %d and %d: gap %g < dp", i, j, gap);
        }
        for (int a = wrap_x ? 1 : 0; a < sc->dim; a++)
            if (x[a] - r < lo[a] - tol || x[a] + r > hi[a] + tol)
                fail_msg("body %d sticks out of the region along %c", i, "xyz"[a]);
        if (sc->dim == 2 && (x[1] - r < sc->dp - tol || x[1] + r > 0.04 - sc->dp + tol))
            fail_msg("body %d: closer than dp to a wall (y = %g)", i, x[1]);
    }
    printf("# %d bodies: closest gap %.4g dp\n", B->n, closest / sc->dp);
}

/* bodies in the liquid are its lattice points inside the shape: particles of two bodies are
 * >= dp apart (their shapes are), body particles lie >= dp inside the walls and the region */
static void check_particles(const sl_scene *sc, const sl_bodies *B, const sl_particles *pt,
                            double r, const double lo[3], const double hi[3], int wrap_x)
{
    const double tol = 1e-12;
    for (int i = 0; i < B->n; i++) {
        size_t fi = B->id0 + B->first[i], ni = B->first[i + 1] - B->first[i];
        assert_true(ni > 0);
        for (size_t p = fi; p < fi + ni; p++) {
            double x[3] = {pt->x[p], pt->y[p], pt->z[p]};
            for (int a = wrap_x ? 1 : 0; a < sc->dim; a++)
                if (x[a] < lo[a] - tol || x[a] > hi[a] + tol)
                    fail_msg("body %d: a particle outside the region along %c", i, "xyz"[a]);
            for (int a = 0; a < sc->dim; a++) {
                if (sc->periodic[a]) continue;
                double wlo = sc->dim == 2 ? (a == 1 ? 0.0 : -HUGE_VAL) : 0.0;
                double whi = sc->dim == 2 ? (a == 1 ? 0.04 : HUGE_VAL) : 0.02;
                if (x[a] < wlo + sc->dp - tol || x[a] > whi - sc->dp + tol)
                    fail_msg("body %d: a particle closer than dp to a wall along %c", i, "xyz"[a]);
            }
        }
        for (int j = i + 1; j < B->n; j++) {
            double d[3];
            min_image(sc, B->b[i].x, B->b[j].x, d);
            if (norm(d) > 2.0 * r + 3.0 * sc->dp) continue;
            size_t fj = B->id0 + B->first[j], nj = B->first[j + 1] - B->first[j];
            for (size_t p = fi; p < fi + ni; p++)
                for (size_t q = fj; q < fj + nj; q++) {
                    double xp[3] = {pt->x[p], pt->y[p], pt->z[p]}, xq[3] = {pt->x[q], pt->y[q], pt->z[q]};
                    min_image(sc, xp, xq, d);
                    if (norm(d) < sc->dp - tol) fail_msg("bodies %d and %d: particles %g apart", i, j, norm(d));
                }
        }
    }
}

/* the same seed twice: the same bodies; another seed: others. In empty space, so the centres
 * are exact; an explicit circle stays clear of the placed ones too. Every body carries its
 * item, shape, semi-axes and (no contacts section) a zero material. */
static void test_seed_and_gaps(void **state)
{
    char text[4096];
    const char *solids =
        "  - {shape: circle, centre: [0.035, 0.02], diameter: 0.006, density: 1000, motion: fixed}\n"
        "  - {shape: circle, diameter: 0.004, density: 1100, count: 40, seed: %d,\n"
        "     region: {min: [0.0, 0.0], max: [0.07, 0.04]}}\n";
    char list[512];
    sl_scene sc;
    sl_model m;
    sl_particles pt[3];
    sl_bodies B[3];
    const int seeds[3] = {7, 7, 8};
    for (int k = 0; k < 3; k++) {
        snprintf(list, sizeof list, solids, seeds[k]);
        channel_text(text, sizeof text, 0, list);
        build_ok(text, &sc, &m, &pt[k], &B[k]);
        assert_int_equal(B[k].n, 41);
    }
    for (int i = 0; i < 41; i++) {
        assert_memory_equal(B[0].b[i].x, B[1].b[i].x, sizeof B[0].b[i].x);
        assert_int_equal(B[0].b[i].solid, i == 0 ? 0 : 1);
        assert_int_equal(B[0].b[i].shape, SL_SHAPE_CIRCLE);
        assert_true(B[0].b[i].semi[0] == (i == 0 ? 0.003 : 0.002) && B[0].b[i].semi[1] == B[0].b[i].semi[0]);
        assert_true(B[0].b[i].material.restitution == 0.0 && B[0].b[i].material.friction == 0.0);
    }
    assert_int_equal(pt[0].n, pt[1].n);
    assert_memory_equal(pt[0].x, pt[1].x, pt[0].n * sizeof(double));
    assert_memory_equal(pt[0].y, pt[1].y, pt[0].n * sizeof(double));
    int differ = 0;
    for (int i = 1; i < 41; i++) differ += B[0].b[i].x[0] != B[2].b[i].x[0];
    assert_true(differ >= 39);
    /* the explicit circle is where the scene put it; gaps counted with the largest radius
     * (0.003) are conservative for the 0.002 circles only, so check them on their own */
    assert_true(B[0].b[0].x[0] == 0.035 && B[0].b[0].x[1] == 0.02);
    double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.07, 0.04, 0.0};
    for (int i = 1; i < 41; i++) {
        double d[3];
        min_image(&sc, B[0].b[i].x, B[0].b[0].x, d);
        if (norm(d) - 0.005 < DP - 1e-12) fail_msg("placed body %d within dp of the explicit one", i);
    }
    B[0].n -= 1;     /* the placed ones alone */
    B[0].b += 1;
    check_centres(&sc, &B[0], 0.002, lo, hi, 1);
    B[0].b -= 1;
    B[0].n += 1;
    /* some body straddles the periodic ends (the region spans the whole x axis) */
    int straddle = 0;
    for (int k = 0; k < 2; k++)
        for (int i = 1; i < 41; i++)
            straddle += B[k].b[i].x[0] < 0.002 || B[k].b[i].x[0] > 0.068;
    printf("# seed 7: %d of 80 centres within r of the periodic ends\n", straddle);
    for (int k = 0; k < 3; k++) {
        sl_particles_free(&pt[k]);
        sl_bodies_free(&B[k]);
    }
}

/* volume_fraction in a region that is not the whole domain: the count is round(phi A / (pi
 * r^2)), bodies in the liquid stay in the region and clear of each other at particle level */
static void test_volume_fraction_count(void **state)
{
    char text[4096];
    channel_text(text, sizeof text, 1,
                 "  - {shape: circle, diameter: 0.004, density: 1100, volume_fraction: 0.25,\n"
                 "     region: {min: [0.01, 0.005], max: [0.05, 0.035]}}\n");
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    sl_bodies B;
    build_ok(text, &sc, &m, &pt, &B);
    int expect = (int)floor(0.25 * 0.04 * 0.03 / (M_PI * 0.002 * 0.002) + 0.5);
    assert_int_equal(expect, 24);
    assert_int_equal(sc.solids[0].placement.count, expect);
    assert_int_equal(B.n, expect);
    double lo[3] = {0.01, 0.005, 0.0}, hi[3] = {0.05, 0.035, 0.0};
    check_particles(&sc, &B, &pt, 0.002, lo, hi, 0);
    for (int i = 0; i < B.n; i++) assert_int_equal(B.b[i].solid, 0);
    sl_particles_free(&pt);
    sl_bodies_free(&B);
}

/* cases/dense_channel_2d.yaml to come: 40% area fraction of d = 4 mm circles in the D = 40 mm
 * periodic channel 0.07 m long, in the liquid */
static void test_dense_channel(void **state)
{
    char text[4096];
    channel_text(text, sizeof text, 1,
                 "  - {shape: circle, diameter: 0.004, density: 1100, volume_fraction: 0.4,\n"
                 "     region: {min: [0.0, 0.0], max: [0.07, 0.04]}, seed: 3}\n");
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    sl_bodies B;
    char err[1024];
    assert_int_equal(sl_scene_load_text("dense.yaml", text, strlen(text), NULL, 0, &sc, err,
                                        sizeof err), 0);
    assert_int_equal(sl_setup_build(&sc, &m, &pt, err, sizeof err), 0);
    double t0 = now();
    int rc = sl_solids_build(&sc, &m, &pt, &B, err, sizeof err);
    double t = now() - t0;
    if (rc != 0) fail_msg("%s", err);
    assert_int_equal(B.n, 89);
    double area = 0.0;
    for (int i = 0; i < B.n; i++) area += B.b[i].volume_shape;
    printf("# dense channel: %d circles, area fraction %.4f, built in %.3f s (dp %g, %zu particles)\n",
           B.n, area / (0.07 * 0.04), t, DP, pt.n);
    double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.07, 0.04, 0.0};
    check_particles(&sc, &B, &pt, 0.002, lo, hi, 1);
    assert_true(t < 1.0);
    sl_particles_free(&pt);
    sl_bodies_free(&B);
}

/* what cannot be placed says why */
static void test_refusals(void **state)
{
    char text[4096];
    /* 59% of 4 mm circles in a 20 mm square: beyond random sequential addition's jamming */
    channel_text(text, sizeof text, 1,
                 "  - {shape: circle, diameter: 0.004, density: 1100, volume_fraction: 0.59,\n"
                 "     region: {min: [0.01, 0.01], max: [0.03, 0.03]}}\n");
    double t0 = now();
    build_fails(text, (const char *[]){"place.yaml:9: solids[0]: placed only ", " of 19 bodies at "
                "random in the region after 95000 tries (volume fraction 0.59 is too dense for "
                "random sequential placement: lower it or enlarge the region)", NULL});
    printf("# impossible fraction refused in %.3f s\n", now() - t0);
    /* the region narrower than a body */
    channel_text(text, sizeof text, 1,
                 "  - {shape: circle, diameter: 0.004, density: 1100, count: 2,\n"
                 "     region: {min: [0.01, 0.01], max: [0.03, 0.013]}}\n");
    build_fails(text, (const char *[]){"solids[0]: a body of bounding radius 0.002 m does not "
                "fit in the region (y in [0.01, 0.013])", NULL});
    /* a region touching the wall: placement keeps dp from it, so all 3 of 3 cannot fit */
    channel_text(text, sizeof text, 1,
                 "  - {shape: circle, diameter: 0.004, density: 1100, count: 3,\n"
                 "     region: {min: [0.01, 0.0], max: [0.03, 0.004]}}\n");
    build_fails(text, (const char *[]){"solids[0]: placed only 0 of 3 bodies", NULL});
}

/* a placed copy's own failure names the item and the copy: in a tank half full, bodies drawn
 * in a band about the free surface straddle it */
static void test_copy_named(void **state)
{
    const char *text =
        "dimensions: 2\n"
        "domain: {min: [-0.01, -0.01], max: [0.11, 0.11]}\n"
        "fluid: {density: 1000.0, sound_speed: 10.0}\n"
        "numerics: {dp: 0.002}\n"
        "run: {end_time: 0.1}\n"
        "geometry:\n"
        "  - box: {min: [0.0, 0.0], max: [0.1, 0.1], layers: 3}\n"
        "  - fluid_block: {min: [0.0, 0.0], max: [0.1, 0.05]}\n"
        "solids:\n"
        "  - {shape: circle, centre: [0.05, 0.025], diameter: 0.01, density: 1000}\n"
        "  - {shape: circle, diameter: 0.012, density: 1000, count: 3,\n"
        "     region: {min: [0.0, 0.04], max: [0.1, 0.06]}}\n";
    build_fails(text, (const char *[]){"place.yaml:11: solids[1] (body 1 of 3): only ",
                "of its volume lies in the fluid", NULL});
}

/* a cluster's bounding sphere is its farthest point + dp/2 */
static void test_cluster_count(void **state)
{
    char path[] = "/tmp/sluice_cluster_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    assert_non_null(f);
    /* an L of 5 points: centroid (0.0008, 0.0008) */
    fputs("0, 0\n0.001, 0\n0.002, 0\n0, 0.001\n0, 0.002\n", f);
    fclose(f);
    char list[512], text[4096];
    snprintf(list, sizeof list, "  - {shape: cluster, file: %s, density: 2000, count: 25, seed: 4,\n"
             "     region: {min: [0.0, 0.0], max: [0.07, 0.04]}}\n", path);
    channel_text(text, sizeof text, 0, list);
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    sl_bodies B;
    build_ok(text, &sc, &m, &pt, &B);
    remove(path);
    assert_int_equal(B.n, 25);
    /* the farthest point from the centroid: (0.002, 0) - (0.0008, 0.0008) */
    double r = sqrt(0.0012 * 0.0012 + 0.0008 * 0.0008) + 0.5 * DP;
    double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.07, 0.04, 0.0};
    check_centres(&sc, &B, r, lo, hi, 1);
    assert_int_equal(B.first[25], 25 * 5);
    sl_particles_free(&pt);
    sl_bodies_free(&B);
}

/* 3D: spheres in a box of liquid, and the same in an empty box (exact centres) */
static void test_spheres_in_box(void **state)
{
    char text[4096];
    for (int fill = 1; fill >= 0; fill--) {
        snprintf(text, sizeof text,
                 "dimensions: 3\n"
                 "domain: {min: [-0.004, -0.004, -0.004], max: [0.024, 0.024, 0.024]}\n"
                 "fluid: {density: 1000.0, sound_speed: 10.0}\n"
                 "numerics: {dp: 0.001}\n"
                 "run: {end_time: 0.1}\n"
                 "geometry:\n"
                 "  - box: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], layers: 3}\n"
                 "%s"
                 "solids:\n"
                 "  - {shape: sphere, diameter: 0.004, density: 1100, volume_fraction: 0.1,\n"
                 "     region: {min: [0, 0, 0], max: [0.02, 0.02, 0.02]}, seed: 11}\n",
                 fill ? "  - fluid_block: {min: [0, 0, 0], max: [0.02, 0.02, 0.02]}\n" : "");
        sl_scene sc;
        sl_model m;
        sl_particles pt;
        sl_bodies B;
        build_ok(text, &sc, &m, &pt, &B);
        int expect = (int)floor(0.1 * 8e-6 / (4.0 / 3.0 * M_PI * 8e-9) + 0.5);
        assert_int_equal(B.n, expect);
        double lo[3] = {0, 0, 0}, hi[3] = {0.02, 0.02, 0.02};
        if (fill) {
            check_particles(&sc, &B, &pt, 0.002, lo, hi, 0);
        } else {
            for (int i = 0; i < B.n; i++) {
                for (int a = 0; a < 3; a++)
                    if (B.b[i].x[a] - 0.002 < 0.001 - 1e-12 || B.b[i].x[a] + 0.002 > 0.019 + 1e-12)
                        fail_msg("sphere %d closer than dp to a wall along %c", i, "xyz"[a]);
                for (int j = i + 1; j < B.n; j++) {
                    double d[3];
                    min_image(&sc, B.b[i].x, B.b[j].x, d);
                    if (norm(d) - 0.004 < 0.001 - 1e-12) fail_msg("spheres %d and %d: gap < dp", i, j);
                }
            }
        }
        printf("# 3D box (%s): %d spheres, %zu particles\n", fill ? "liquid" : "empty", B.n, pt.n);
        sl_particles_free(&pt);
        sl_bodies_free(&B);
    }
}

/* 3D pipe (R = 10 mm about the x axis, periodic along x), empty: every sphere keeps dp from the
 * inner cylinder and from the others */
static void test_spheres_in_pipe(void **state)
{
    const char *text =
        "dimensions: 3\n"
        "domain: {min: [0, -0.014, -0.014], max: [0.02, 0.014, 0.014], periodic: [true, false, false]}\n"
        "fluid: {density: 1000.0, sound_speed: 10.0}\n"
        "numerics: {dp: 0.001}\n"
        "run: {end_time: 0.1}\n"
        "geometry:\n"
        "  - pipe: {centre: [0, 0], diameter: 0.02, layers: 3, fill: false}\n"
        "solids:\n"
        "  - {shape: sphere, diameter: 0.004, density: 1100, count: 12, seed: 2}\n";
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    sl_bodies B;
    build_ok(text, &sc, &m, &pt, &B);
    assert_int_equal(B.n, 12);
    for (int i = 0; i < B.n; i++) {
        const double *x = B.b[i].x;
        if (hypot(x[1], x[2]) + 0.002 > 0.01 - 0.001 + 1e-12)
            fail_msg("sphere %d closer than dp to the pipe wall", i);
        for (int j = i + 1; j < B.n; j++) {
            double d[3];
            min_image(&sc, x, B.b[j].x, d);
            if (norm(d) - 0.004 < 0.001 - 1e-12) fail_msg("spheres %d and %d: gap < dp", i, j);
        }
    }
    sl_particles_free(&pt);
    sl_bodies_free(&B);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_seed_and_gaps),  cmocka_unit_test(test_volume_fraction_count),
        cmocka_unit_test(test_dense_channel),  cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_copy_named),     cmocka_unit_test(test_cluster_count),
        cmocka_unit_test(test_spheres_in_box), cmocka_unit_test(test_spheres_in_pipe),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
