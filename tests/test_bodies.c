/* test_bodies.c: rigid bodies (sluice/bodies.h, src/solids.c, kernels/bodies.h).
 * Scene keys and refusals; the discretised body (particles, mass, centre, inertia, ids); the
 * Newton-Euler integrators against closed forms; and the coupling: momentum exchanged with the
 * fluid is conserved, and a neutrally buoyant body in still water stays where it is. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_util.h"
#include "test_run.h"
#include "sluice/sim.h"
#include "params.h"
#include "setup.h"
#include <unistd.h>

static const char *TANK =
    "dimensions: 2\n"
    "domain: {min: [-0.1, -0.1], max: [1.1, 0.8]}\n"
    "fluid: {density: 1000.0, viscosity: 1.0e-6, sound_speed: 25.0}\n"
    "forces: {gravity: [0.0, -9.81]}\n"
    "numerics: {dp: 0.02, h_over_dp: 1.3, alpha: 0.05, density_diffusion: 0.1, cfl: 0.2}\n"
    "run: {end_time: 1.0, output_interval: 0.25, density_tolerance: 0.1}\n"
    "geometry:\n"
    "  - box: {min: [0.0, 0.0], max: [1.0, 0.6], layers: 3, open_top: true}\n"
    "  - fluid_block: {min: [0.0, 0.0], max: [1.0, 0.5]}\n";

/* the tank with the given solids: lines of a YAML list under `solids:` */
static int load_tank(const char *solids, sl_scene *sc, char *err, size_t errlen)
{
    char text[4096];
    snprintf(text, sizeof text, "%ssolids:\n%s", TANK, solids);
    return sl_scene_load_text("tank.yaml", text, strlen(text), NULL, 0, sc, err, errlen);
}

/* a loaded scene -> a simulation on the C backend; a scene text (with overrides) -> the same; one
 * step (until as sl_sim_step). Each fails the test with the library's message. */
static void sim_from_scene(sl_sim *s, const sl_scene *sc)
{
    char err[2048];
    sl_backend_request req = {SL_BACKEND_C, -1, -1};
    if (sl_sim_create(s, sc, &req, err, sizeof err) != 0) fail_msg("%s", err);
}

static void sim_from_text(sl_sim *s, const char *name, const char *text, const char *const *set,
                          int nset)
{
    sl_scene sc;
    char err[2048];
    if (sl_scene_load_text(name, text, strlen(text), set, nset, &sc, err, sizeof err) != 0)
        fail_msg("%s: %s", name, err);
    sim_from_scene(s, &sc);
}

static void sim_step(sl_sim *s, double until)
{
    char err[2048];
    if (sl_sim_step(s, until, err, sizeof err) != SL_STEP_OK) fail_msg("t = %g: %s", s->t, err);
}

static void expect_refused(const char *solids, const char *needle)
{
    sl_scene sc;
    char err[1024];
    assert_int_not_equal(load_tank(solids, &sc, err, sizeof err), 0);
    if (!strstr(err, needle)) fail_msg("expected '%s' in: %s", needle, err);
}

static void test_scene_refusals(void **state)
{
    expect_refused("  - {shape: sphere, centre: [0.5, 0.3], diameter: 0.1, density: 1000}\n",
                   "solids[0].shape: sphere is a 3D shape");
    expect_refused("  - {shape: circle, centre: [0.5, 0.3], density: 1000}\n",
                   "solids[0].diameter: missing");
    expect_refused("  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1000, colour: 1}\n",
                   "colour");
    expect_refused("  - {shape: circle, centre: [0.5, 0.3], diameter: 0.01, density: 1000}\n",
                   "at least 2 numerics.dp");
    expect_refused("  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: -1}\n",
                   "solids[0].density: must be > 0");
    expect_refused("  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1000, "
                   "motion: fixed, velocity: [1, 0]}\n", "a fixed solid takes no velocity");
    expect_refused("  - {shape: ellipse, centre: [0.5, 0.3], diameter: 0.1, density: 1000}\n",
                   "solids[0].diameter: is not a key of a ellipse");
    expect_refused("  - {shape: circle, centre: [2.5, 0.3], diameter: 0.1, density: 1000}\n",
                   "solids[0].centre: outside the domain");
    expect_refused("  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1000, "
                   "motion: floating}\n", "must be one of: free, fixed, prescribed");
}

static int build(const char *solids, sl_model *m, sl_particles *pt, sl_bodies *B, char *err,
                 size_t errlen)
{
    sl_scene sc;
    if (load_tank(solids, &sc, err, errlen) != 0) return -1;
    if (sl_setup_build(&sc, m, pt, err, errlen) != 0) return -1;
    int rc = sl_solids_build(&sc, m, pt, B, err, errlen);
    if (rc != 0) sl_particles_free(pt);
    return rc;
}

static void test_build_refusals(void **state)
{
    sl_model m;
    sl_particles pt;
    sl_bodies B;
    char err[1024];
    /* crossing the tank's floor */
    assert_int_not_equal(build("  - {shape: circle, centre: [0.5, 0.01], diameter: 0.1, density: 1000}\n",
                               &m, &pt, &B, err, sizeof err), 0);
    assert_non_null(strstr(err, "solids[0]: overlaps a wall"));
    /* two solids on one another */
    assert_int_not_equal(build("  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1000}\n"
                               "  - {shape: circle, centre: [0.52, 0.3], diameter: 0.1, density: 1000}\n",
                               &m, &pt, &B, err, sizeof err), 0);
    assert_non_null(strstr(err, "solids[1]: overlaps another solid"));
    /* half in the water, half in the air */
    assert_int_not_equal(build("  - {shape: circle, centre: [0.5, 0.5], diameter: 0.1, density: 1000}\n",
                               &m, &pt, &B, err, sizeof err), 0);
    assert_non_null(strstr(err, "of its volume lies in the fluid"));
    /* a cluster whose file is missing, and one whose file is malformed */
    assert_int_not_equal(build("  - {shape: cluster, file: /nonexistent/pts.csv, centre: [0.5, 0.3], density: 1000}\n",
                               &m, &pt, &B, err, sizeof err), 0);
    assert_non_null(strstr(err, "cannot open"));
    FILE *f = fopen("bad_cluster.csv", "w");
    fputs("# x, y\n0, 0\n0.02, 0, 7\n", f);
    fclose(f);
    char line[256];
    snprintf(line, sizeof line, "  - {shape: cluster, file: %s/bad_cluster.csv, centre: [0.5, 0.7], density: 1000}\n",
             getcwd((char[512]){0}, 512));
    assert_int_not_equal(build(line, &m, &pt, &B, err, sizeof err), 0);
    assert_non_null(strstr(err, "bad_cluster.csv:3: 2 finite coordinates expected"));
    remove("bad_cluster.csv");
}

/* A circle in the water is the fluid lattice points inside it; mass, centre and inertia are
 * those of the particles; body particles come last with contiguous ids and kind 2 + body. */
static void test_discretised_body(void **state)
{
    sl_model m;
    sl_particles pt;
    sl_bodies B;
    char err[1024];
    if (build("  - {shape: circle, centre: [0.5, 0.25], diameter: 0.1, density: 1200}\n"
              "  - {shape: ellipse, centre: [0.5, 0.7], semi_axes: [0.08, 0.04], angle: 0.5, density: 800}\n",
              &m, &pt, &B, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(B.n, 2);
    assert_int_equal(m.nbodies, 2);
    assert_int_equal(m.n, pt.n);
    assert_int_equal(B.id0 + B.np, pt.n);
    const double dp = 0.02, cell = dp * dp;
    for (size_t i = 0; i < pt.n; i++) {
        assert_int_equal(pt.id[i], i);
        int body = i >= B.id0 ? (i - B.id0 >= B.first[1]) : -1;
        if (body >= 0) assert_int_equal(pt.kind[i], SL_KIND_BODY + body);
        else assert_true(pt.kind[i] == SL_KIND_FLUID || pt.kind[i] == SL_KIND_BOUNDARY);
    }
    /* the circle: the water's lattice points (0.01 + 0.02 k) within 0.05 of (0.5, 0.25) */
    size_t expect = 0;
    for (int i = 0; i < 50; i++)
        for (int j = 0; j < 25; j++) {
            double x = 0.01 + 0.02 * i - 0.5, y = 0.01 + 0.02 * j - 0.25;
            expect += x * x + y * y <= 0.05 * 0.05 * (1.0 + 1e-9);   /* 6 lie on the circle */
        }
    const sl_body *c = &B.b[0], *e = &B.b[1];
    assert_int_equal(B.first[1] - B.first[0], expect);
    assert_true(fabs(c->mass - 1200 * expect * cell) < 1e-12);
    assert_true(fabs(c->x[0] - 0.5) < 1e-12 && fabs(c->x[1] - 0.25) < 1e-12);
    /* the discrete area is the disc's to the lattice's resolution (~dp/d) */
    assert_true(fabs(c->volume / c->volume_shape - 1.0) < 0.2);
    /* inertia about z: that of a disc of the particles' area, M A / (2 pi), to the lattice's
     * resolution (5 particles across here) */
    double izz = c->mass * c->volume / (2.0 * M_PI);
    printf("# circle inertia %.5g vs disc of the same area %.5g\n", c->inertia[8], izz);
    assert_true(fabs(c->inertia[8] / izz - 1.0) < 0.1);
    /* the ellipse stands in air, so it is its own lattice, turned by 0.5 rad about its centre */
    assert_true(fabs(e->x[0] - 0.5) < 1e-12 && fabs(e->x[1] - 0.7) < 1e-12);
    assert_true(fabs(e->q[0] - cos(0.25)) < 1e-12 && fabs(e->q[3] - sin(0.25)) < 1e-12);
    assert_true(fabs(e->volume / e->volume_shape - 1.0) < 0.2);
    printf("# circle: %zu particles, area %.4g vs %.4g; ellipse: %u particles\n", expect,
           c->volume, c->volume_shape, B.first[2] - B.first[1]);
    sl_particles_free(&pt);
    sl_bodies_free(&B);
}

/* one free body with the given inertia (body frame, diagonal) */
static void one_body(sl_bodies *B, double mass, const double I[3])
{
    memset(B, 0, sizeof *B);
    B->n = 1;
    B->dim = 3;
    B->b = calloc(1, sizeof(sl_body));
    B->first = calloc(2, sizeof(uint32_t));
    sl_body *b = &B->b[0];
    b->mass = mass;
    b->volume = 1.0;
    b->q[0] = 1.0;
    for (int a = 0; a < 3; a++) {
        b->inertia[4 * a] = I[a];
        b->inv_inertia[4 * a] = 1.0 / I[a];
    }
}

/* constant force and torque about a principal axis: both schemes are exact for x(t), v(t) */
static void test_constant_force_exact(void **state)
{
    for (int scheme = 0; scheme < 2; scheme++) {
        sl_bodies B;
        one_body(&B, 2.0, (double[3]){1.0, 1.0, 0.5});
        double sums[SL_BODY_SUMS] = {4.0, -2.0, 1.0, 0.0, 0.0, 0.3};
        const double dt = 1e-3;
        const int n = 1000;
        for (int k = 0; k < n; k++) {
            sl_bodies_set_forces(&B, sums);
            if (scheme == 0) {
                sl_bodies_predict(&B, dt);
                sl_bodies_set_forces(&B, sums);
                sl_bodies_correct(&B, dt);
            } else {
                sl_bodies_verlet(&B, dt, k == 0);
            }
        }
        const sl_body *b = &B.b[0];
        double t = n * dt, a[3] = {2.0, -1.0, 0.5};
        for (int d = 0; d < 3; d++) {
            assert_true(fabs(b->v[d] - a[d] * t) < 1e-12);
            assert_true(fabs(b->x[d] - 0.5 * a[d] * t * t) < 1e-9);
        }
        /* omega_z = T t / I; the angle turned 0.5 alpha t^2 (error of the quaternion steps) */
        double wz = 0.3 * t / 0.5, angle = 2.0 * atan2(b->q[3], b->q[0]);
        assert_true(fabs(b->w[2] - wz) < 1e-12);
        assert_true(fabs(angle - 0.5 * 0.6 * t * t) < 1e-5);
        sl_bodies_free(&B);
    }
}

/* spin about the intermediate axis of an asymmetric body, slightly perturbed, for 10 s;
 * returns |E/E0 - 1| and the smallest body-frame omega_y seen (a tumble flips its sign) */
static double free_rotation(int scheme, double dt, double *wy_min)
{
    sl_bodies B;
    double I[3] = {1.0, 2.0, 3.0};
    one_body(&B, 1.0, I);
    sl_body *b = &B.b[0];
    double w0[3] = {0.01, 2.0, 0.01};
    for (int a = 0; a < 3; a++) b->L[a] = I[a] * w0[a];
    double e0 = 0.0;
    for (int a = 0; a < 3; a++) e0 += 0.5 * I[a] * w0[a] * w0[a];
    double L0[3] = {b->L[0], b->L[1], b->L[2]};
    double zero[SL_BODY_SUMS] = {0};
    memcpy(b->w, w0, sizeof w0);
    memcpy(b->L_n, b->L, sizeof b->L);
    *wy_min = 10.0;
    long n = lround(10.0 / dt);
    for (long k = 0; k < n; k++) {
        sl_bodies_set_forces(&B, zero);
        if (scheme == 0) {
            sl_bodies_predict(&B, dt);
            sl_bodies_set_forces(&B, zero);
            sl_bodies_correct(&B, dt);
        } else {
            sl_bodies_verlet(&B, dt, k == 0);
        }
        double R[9];
        sl_quat_matrix(b->q, R);
        double wy = R[1] * b->w[0] + R[4] * b->w[1] + R[7] * b->w[2];
        if (wy < *wy_min) *wy_min = wy;
    }
    for (int a = 0; a < 3; a++) assert_true(fabs(b->L[a] - L0[a]) < 1e-12);
    double e = 0.5 * (b->L[0] * b->w[0] + b->L[1] * b->w[1] + b->L[2] * b->w[2]);
    sl_bodies_free(&B);
    return fabs(e / e0 - 1.0);
}

/* torque-free: angular momentum is conserved exactly (the L update), the energy error shrinks
 * at second order with dt, and the intermediate-axis spin is unstable (the body tumbles) */
static void test_free_rotation(void **state)
{
    for (int scheme = 0; scheme < 2; scheme++) {
        double wy1, wy2;
        double e1 = free_rotation(scheme, 2e-3, &wy1), e2 = free_rotation(scheme, 1e-3, &wy2);
        printf("# free rotation (%s), 10 s: |dE/E| = %.3e at dt 2e-3, %.3e at 1e-3 (order %.2f); "
               "body-frame omega_y reaches %.3g\n", scheme ? "Verlet" : "symplectic", e1, e2,
               log2(e1 / e2), wy2);
        assert_true(e2 < 1e-3);
        assert_true(log2(e1 / e2) > 1.7);
        assert_true(wy2 < 0.0);
    }
}

/* fully periodic still fluid, no gravity, a circle launched at 0.2 m/s: the body loses
 * momentum to the fluid and the sum is conserved (m_k f_ka = -m_a f_ak, pair by pair), with the
 * kernel correction of the laminar term off (BOX) or in its pair form (test_momentum_exchange);
 * its particle form scales each particle's whole sum and conserves nothing exactly (fluid.h). */
#define BOX_WITH(KC)                                                                              \
    "dimensions: 2\n"                                                                             \
    "domain: {min: [0.0, 0.0], max: [0.4, 0.4], periodic: [true, true]}\n"                        \
    "fluid: {density: 1000.0, viscosity: 1.0e-4, sound_speed: 10.0}\n"                            \
    "numerics: {dp: 0.01, h_over_dp: 1.3, viscosity: laminar, density_diffusion: 0.1, cfl: 0.2,"  \
    " precision: float64, kernel_correction: " KC "}\n"                                           \
    "run: {end_time: 1.0, density_tolerance: 0.1}\n"                                              \
    "geometry:\n"                                                                                 \
    "  - fluid_block: {min: [0.0, 0.0], max: [0.4, 0.4]}\n"                                       \
    "solids:\n"                                                                                   \
    "  - {shape: circle, centre: [0.2, 0.2], diameter: 0.08, density: 1500, velocity: [0.2, 0.1]," \
    " angular_velocity: 3.0}\n"
static const char *BOX = BOX_WITH("false");
static const char *BOX_PAIR = BOX_WITH("pair");
static const char *BOX_PARTICLE = BOX_WITH("particle");

static void total_momentum(sl_sim *s, double P[2])
{
    char err[512];
    assert_int_equal(sl_sim_download(s, err, sizeof err), 0);
    P[0] = P[1] = 0.0;
    for (size_t i = 0; i < s->host.n; i++)
        if (s->host.kind[i] == SL_KIND_FLUID) {
            P[0] += s->model.mass * s->host.vx[i];
            P[1] += s->model.mass * s->host.vy[i];
        }
    P[0] += s->bodies.b[0].mass * s->bodies.b[0].v[0];
    P[1] += s->bodies.b[0].mass * s->bodies.b[0].v[1];
}

/* 400 steps of a box scene: the body's x-momentum before and after, and the change of the total
 * relative to the body's initial momentum */
static double momentum_drift(const char *name, const char *text, double *pb0, double *pb1)
{
    sl_sim s;
    sim_from_text(&s, name, text, NULL, 0);
    double P0[2], P1[2];
    total_momentum(&s, P0);
    *pb0 = s.bodies.b[0].mass * s.bodies.b[0].v[0];
    for (int k = 0; k < 400; k++)
        sim_step(&s, 0.0);
    total_momentum(&s, P1);
    *pb1 = s.bodies.b[0].mass * s.bodies.b[0].v[0];
    const double drift = fmax(fabs(P1[0] - P0[0]), fabs(P1[1] - P0[1])) / fabs(*pb0);
    printf("# periodic box, %s: %ld steps to t = %.3g s: body x-momentum %.4g -> %.4g, total "
           "(%.6g, %.6g) -> (%.6g, %.6g) kg m/s per m, change %.2e of the body's\n", name, s.step,
           s.t, *pb0, *pb1, P0[0], P0[1], P1[0], P1[1], drift);
    sl_sim_destroy(&s);
    return drift;
}

static void test_momentum_exchange(void **state)
{
    double pb0, pb1;
    const double off = momentum_drift("kernel_correction: false", BOX, &pb0, &pb1);
    /* the body has given a good part of its momentum away ... */
    assert_true(pb1 < 0.95 * pb0);
    /* ... and none was lost: to the float64 rounding of the sums */
    assert_true(off < 1e-9);
    /* the same with the pair form of the kernel correction on */
    const double pair = momentum_drift("kernel_correction: pair", BOX_PAIR, &pb0, &pb1);
    assert_true(pb1 < 0.95 * pb0);
    assert_true(pair < 1e-9);
    /* the particle form rescales each particle's whole viscous sum: this check sees it */
    const double particle = momentum_drift("kernel_correction: particle", BOX_PARTICLE, &pb0, &pb1);
    assert_true(particle > 1e3 * pair + 1e-9);
}

/* A neutrally buoyant circle in the still tank: the fluid's force balances its weight on
 * average, and it stays within a small fraction of its diameter of where it started (the
 * tank's own start-up waves and DBC currents of ~1e-2 m/s move it a little). */
static void test_neutral_buoyancy(void **state)
{
    sl_scene sc;
    sl_sim s;
    char err[2048];
    if (load_tank("  - {shape: circle, centre: [0.5, 0.25], diameter: 0.1, density: 1000}\n", &sc,
                  err, sizeof err) != 0)
        fail_msg("%s", err);
    sim_from_scene(&s, &sc);
    const sl_body *b = &s.bodies.b[0];
    double weight = b->mass * 9.81, fsum = 0.0, vmax = 0.0;
    long n = 0;
    while (s.t < 1.0) {
        sim_step(&s, 0.0);
        fsum += b->f_fluid[1];
        n++;
        double v = hypot(b->v[0], b->v[1]);
        vmax = v > vmax ? v : vmax;
    }
    double drift = hypot(b->x[0] - 0.5, b->x[1] - 0.25);
    printf("# neutral circle, %ld steps to t = %.3g s: mean fluid force / weight = %.5f, "
           "moved %.3g m (%.3g d), max |V| %.3g m/s\n", n, s.t, fsum / n / weight, drift,
           drift / 0.1, vmax);
    assert_true(fabs(fsum / n / weight - 1.0) < 5e-3);
    assert_true(drift < 0.1 * 0.1);
    assert_true(vmax < 0.05);
    sl_sim_destroy(&s);
}

/* forces.reduced_gravity: a circle of density ratio 1.5 in the still liquid, weightless, of the
 * tank, pulled by its weight less its buoyancy. At the first step the liquid is at rest and
 * uniform, so the body accelerates at (1 - rho0 V / M) g. Then, until drag and vortices
 * matter, potential flow gives a0 = g (rho_r - 1) / (rho_r + 1) (the added mass of a circle is
 * the displaced liquid's); the speed after 0.06 s (a fall of a tenth of d) is set against a0 t,
 * without artificial viscosity, which at alpha 0.05 adds about 8 % of drag by then. */
/* the tank with its `forces` line replaced, then `tail` */
static void tank_with_forces(char *text, size_t size, const char *forces_line, const char *tail)
{
    const char *forces = strstr(TANK, "forces:"), *rest = strstr(TANK, "numerics:");
    snprintf(text, size, "%.*s%s\n%s%s", (int)(forces - TANK), TANK, forces_line, rest, tail);
}

static sl_sim fall(const char *dp, double until, long max_steps)
{
    char text[4096];
    const char *set[] = {dp, "numerics.alpha=0"};
    tank_with_forces(text, sizeof text, "forces: {reduced_gravity: [0.0, -9.81]}",
                     "solids:\n  - {shape: circle, centre: [0.5, 0.35], diameter: 0.1, density: 1500}\n");
    sl_sim s;
    sim_from_text(&s, "tank.yaml", text, set, 2);
    for (long n = 0; s.t < until && n < max_steps; n++)
        sim_step(&s, until);
    return s;
}

static double fall_speed(const char *dp)
{
    sl_sim s = fall(dp, 0.06, 1L << 30);
    double v = -s.bodies.b[0].v[1];
    sl_sim_destroy(&s);
    return v;
}

static void test_reduced_gravity(void **state)
{
    char text[4096], err[1024];
    sl_scene sc;
    tank_with_forces(text, sizeof text,
                     "forces: {gravity: [0.0, -9.81], reduced_gravity: [0.0, -1.0]}", "");
    assert_int_not_equal(sl_scene_load_text("tank.yaml", text, strlen(text), NULL, 0, &sc, err,
                                            sizeof err), 0);
    if (!strstr(err, "forces.reduced_gravity: cannot be combined with a non-zero forces.gravity"))
        fail_msg("unexpected message: %s", err);

    sl_sim s = fall("numerics.dp=0.02", 1.0, 1);
    const sl_body *b = &s.bodies.b[0];
    double a_first = -b->v[1] / s.t, a_net = (1.0 - 1000.0 * b->volume / b->mass) * 9.81;
    printf("# first step: body acceleration %.6f m/s^2 against (1 - rho0 V / M) g = %.6f\n", a_first,
           a_net);
    assert_true(fabs(a_first / a_net - 1.0) < 1e-3);
    sl_sim_destroy(&s);

    double potential = 9.81 * 0.5 / 2.5 * 0.06;
    double e20 = fall_speed("numerics.dp=0.02") / potential - 1.0,
           e10 = fall_speed("numerics.dp=0.01") / potential - 1.0;
    printf("# circle of density ratio 1.5 under reduced gravity, speed after 0.06 s against "
           "potential flow a0 t = %.4f m/s: %+.2f %% (d = 5 dp), %+.2f %% (d = 10 dp)\n",
           potential, 100 * e20, 100 * e10);
    assert_true(fabs(e10) < 0.10 && fabs(e20) < 0.10);
}

/* ---- stiff hard cases with DEM contacts ---- */
static const char *CONTACTS =
    "contacts:\n"
    "  solids: {young_modulus: 1.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}\n"
    "  walls:  {young_modulus: 1.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}\n";

/* the largest overlap of a touching pair, in units of dp, and the number of touching pairs */
static double deepest_contact(const sl_sim *s, int *touching)
{
    double d = 0.0;
    *touching = 0;
    for (size_t k = 0; k < s->contacts.n; k++) {
        (*touching)++;
        if (s->contacts.c[k].delta > d) d = s->contacts.c[k].delta;
    }
    return d / s->scene.dp;
}

/* a body of density ratio 1.5 falls 0.1 m onto the floor of the tank and one starts on it: both
 * come to rest on the floor, the run stays healthy and the DEM limit holds the step */
static void test_settles_onto_wall(void **state)
{
    sl_sim s;
    char text[4096];
    snprintf(text, sizeof text, "%s%ssolids:\n"
             "  - {shape: circle, centre: [0.3, 0.2], diameter: 0.1, density: 1500}\n"
             "  - {shape: circle, centre: [0.7, 0.05], diameter: 0.1, density: 1500}\n", TANK, CONTACTS);
    sim_from_text(&s, "tank.yaml", text, NULL, 0);
    double dt_free = INFINITY, dt_contact = INFINITY, deepest = 0.0;
    int touching = 0;
    while (s.t < 1.0) {
        sim_step(&s, 0.0);
        if (s.t < 0.1 && s.dt < dt_free) dt_free = s.dt;
        if (s.t > 0.5 && isfinite(s.dt_dem) && s.dt_dem < dt_contact) dt_contact = s.dt_dem;
        if (s.t > 0.5) deepest = fmax(deepest, deepest_contact(&s, &touching));
    }
    deepest_contact(&s, &touching);
    printf("# two circles of density ratio 1.5 on the floor at t = %.2f s: centres at y = %.5f, "
           "%.5f m (r = 0.05), |V| %.2e, %.2e m/s; %d contacts, deepest overlap %.3f dp after "
           "0.5 s; DEM limit %.3g s\n", s.t, s.bodies.b[0].x[1], s.bodies.b[1].x[1],
           hypot(s.bodies.b[0].v[0], s.bodies.b[0].v[1]), hypot(s.bodies.b[1].v[0], s.bodies.b[1].v[1]),
           touching, deepest, dt_contact);
    for (int k = 0; k < 2; k++) {
        assert_true(fabs(s.bodies.b[k].x[1] - 0.05) < 0.1 * s.scene.dp);   /* on the floor, not in it */
        assert_true(hypot(s.bodies.b[k].v[0], s.bodies.b[k].v[1]) < 0.01);
    }
    assert_int_equal(touching, 2);
    assert_true(deepest < 0.1);
    assert_true(isfinite(dt_contact));
    sl_sim_destroy(&s);
}

/* Particle shifting next to a moving body (kernels/shifting.h, k_shift_density): the migration
 * case's d/D = 0.25 circle, coarse (7 dp across), in a 3.5 D periodic box at c0 = 1.5 m/s, the
 * flow rate held. When body particles took the shift's density change as well, their densities
 * crept up on the circle's wall side, the liquid there was pushed 1 dp off the surface and
 * compressed, and this run failed its health check at t = 0.54 s (|rho/rho0 - 1| > 0.1;
 * bench/results/migration_2d/README.md, "Box length"). Now it runs 1 s; after the start-up
 * waves (0.1 s) every density stays within 0.5 % of rho0, and so do the body particles'. */
static const char *SHIFTED_CIRCLE =
    "dimensions: 2\n"
    "domain: {min: [0.0, -0.02462], max: [0.14, 0.02462], periodic: [true, false]}\n"
    "fluid: {density: 1130.0, viscosity: 5.75e-6, sound_speed: 1.5}\n"
    "forces: {body_force: [2.17e-3, 0.0], mean_velocity: 0.0503125}\n"
    "numerics: {dp: 0.0014, viscosity: laminar, walls: mdbc, density_diffusion: 0.1, cfl: 0.2,"
    " precision: float32, shifting: 2}\n"
    "run: {end_time: 1.0, output_interval: 1.0}\n"
    "geometry:\n"
    "  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: true, initial_flow: steady}\n"
    "solids:\n"
    "  - {shape: circle, diameter: 0.01, centre: [0.01, -0.01], density: 1130.0,"
    " velocity: [0.0566087, 0.0]}\n";

static void test_shifting_next_to_body(void **state)
{
    sl_sim s;
    char err[2048];
    sim_from_text(&s, "shifted_circle.yaml", SHIFTED_CIRCLE, NULL, 0);
    double worst = 0.0;
    while (s.t < 1.0) {
        sim_step(&s, 0.0);
        if (s.t > 0.1) worst = fmax(worst, s.health.max_rho_dev);
    }
    assert_int_equal(sl_sim_download(&s, err, sizeof err), 0);
    double body_max = 0.0;
    for (size_t i = 0; i < s.host.n; i++)
        if (s.host.kind[i] >= SL_KIND_BODY)
            body_max = fmax(body_max, s.host.rho[i] / s.model.rho0 - 1.0);
    const sl_body *b = &s.bodies.b[0];
    printf("# shifted liquid around a d/D = 0.25 circle, 3.5 D box, 7 dp across: %ld steps to "
           "t = %.3g s; max |rho/rho0 - 1| after 0.1 s %.3g, body particles' max rho/rho0 - 1 "
           "at the end %.3g; circle at y = %.5f m, w = %.3f rad/s\n", s.step, s.t, worst, body_max,
           b->x[1], b->w[2]);
    assert_true(worst < 5e-3);
    assert_true(body_max < 5e-3);
    sl_sim_destroy(&s);
}

/* Circular Couette flow, Stokes (Omega a^2 / nu = 0.004): a circle of radius a = 2 mm turned at
 * Omega = 2 rad/s inside a fixed ring whose no-slip surface is at b = 8 mm, liquid between. The
 * steady torque on the circle is -4 pi mu Omega a^2 b^2 / (b^2 - a^2). The ring is a cluster of
 * the lattice points from b + dp/2 out to b + 3.5 dp. This checks the rotational traction
 * correction (sl_bodies_set_forces, docs/bodies.md "Torque"): without it the torque comes out
 * 54 % low at a = 2.9 dp. Returns the relative error of the circle's torque at t = 0.1 s
 * (28 diffusion times (b - a)^2 / nu) and sets the ring's over the circle's.
 * With flow_index n != 1 the liquid is a power law mu = k gdot^(n-1) instead, and the torque
 * -2 pi k X^n, X = (2 Omega / n) / (a^(-2/n) - b^(-2/n)) (the stress k gdot^n falls as r^-2;
 * Bird, Armstrong & Hassager 1987). There the correction uses the surface layer's viscosity
 * (rheology.h). */
static double couette_torque_error(double dp, double n_index, double *ring_over_circle,
                                   double *ring_error)
{
    const double a = 0.002, b = 0.008, omega = 2.0, mu = 1000.0 * 2.0e-3;
    /* the power law: k so that mu = 2 Pa s at the ring, where the shear rate is lowest */
    const double X = (2.0 * omega / n_index) / (pow(a, -2.0 / n_index) - pow(b, -2.0 / n_index));
    const double k = mu / pow(X * pow(b, -2.0 / n_index), n_index - 1.0);
    char fluid[256];
    if (n_index == 1.0)
        snprintf(fluid, sizeof fluid, "{density: 1000.0, viscosity: 2.0e-3, sound_speed: 0.5}");
    else
        snprintf(fluid, sizeof fluid, "{density: 1000.0, sound_speed: 0.5, rheology: "
                 "{consistency: %.9g, flow_index: %g, max_viscosity: 5.0}}", k, n_index);
    char dir[512], ring[700], text[4096];
    assert_non_null(getcwd(dir, sizeof dir));
    snprintf(ring, sizeof ring, "%s/couette_ring.csv", dir);
    FILE *f = fopen(ring, "w");
    assert_non_null(f);
    const int n = (int)ceil((b + 4.0 * dp) / dp);
    for (int i = -n; i < n; i++)
        for (int j = -n; j < n; j++) {
            const double x = (i + 0.5) * dp, y = (j + 0.5) * dp, r = hypot(x, y);
            if (r >= b + 0.5 * dp - 1e-12 && r < b + 3.5 * dp) fprintf(f, "%.9g,%.9g\n", x, y);
        }
    fclose(f);
    const double L = n * dp;
    snprintf(text, sizeof text,
             "dimensions: 2\n"
             "domain: {min: [%.9g, %.9g], max: [%.9g, %.9g], periodic: [true, true]}\n"
             "fluid: %s\n"
             "numerics: {dp: %g, viscosity: laminar, walls: mdbc, density_diffusion: 0.1, cfl: 0.2,"
             " precision: float32}\n"
             "run: {end_time: 0.1, output_interval: 0.1}\n"
             "geometry:\n"
             "  - fluid_block: {min: [%.9g, %.9g], max: [%.9g, %.9g]}\n"
             "solids:\n"
             "  - {shape: circle, diameter: %g, centre: [0.0, 0.0], density: 1000.0,"
             " motion: prescribed, angular_velocity: %g}\n"
             "  - {shape: cluster, file: %s, centre: [0.0, 0.0], density: 1000.0, motion: fixed}\n",
             -L, -L, L, L, fluid, dp, -L, -L, L, L, 2.0 * a, omega, ring);
    sl_sim s;
    sim_from_text(&s, "couette.yaml", text, NULL, 0);
    while (s.t < 0.1 - 1e-12)
        sim_step(&s, 0.1);
    const double exact = n_index == 1.0
                             ? -4.0 * M_PI * mu * omega * a * a * b * b / (b * b - a * a)
                             : -2.0 * M_PI * k * pow(X, n_index);
    const double got = s.bodies.b[0].t_fluid[2], ring_got = s.bodies.b[1].t_fluid[2];
    *ring_over_circle = ring_got / got;
    *ring_error = ring_got / -exact - 1.0;
    printf("# circular Couette, n = %g, a = %.2f dp: %ld steps; torque on the circle %.5g N m/m "
           "against %.5g (%+.2f %%), on the ring %.5g (%+.2f %%)\n", n_index, a / dp, s.step, got,
           exact, 100.0 * (got / exact - 1.0), ring_got, 100.0 * *ring_error);
    sl_sim_destroy(&s);
    remove(ring);
    return got / exact - 1.0;
}

static void test_couette_torque(void **state)
{
    double ring1, ring2, ring_e1, ring_e2;
    const double e1 = couette_torque_error(0.0007, 1.0, &ring1, &ring_e1);
    const double e2 = couette_torque_error(0.0005, 1.0, &ring2, &ring_e2);
    assert_true(fabs(e1) < 0.08);
    assert_true(fabs(e2) < fabs(e1));
    /* the liquid between is steady and turns the same way as the circle: the ring is pulled
     * along (the two torques match to 0.04 % at 2.9 dp and 1.8 % at 4 dp: the laminar sums
     * conserve angular momentum only to discretisation error) */
    assert_true(ring1 < -0.95 && ring2 < -0.95);
}

static void test_couette_torque_power_law(void **state)
{
    double ring1, ring2, ring_e1, ring_e2;
    const double e1 = couette_torque_error(0.0007, 0.6, &ring1, &ring_e1);
    const double e2 = couette_torque_error(0.0005, 0.6, &ring2, &ring_e2);
    /* the circle's torque converges to the power law's as the Newtonian one does to its own
     * (-9.2 % at 2.9 dp, -6.4 % at 4 dp; without the surface-layer viscosity 43 % low, without
     * the transpose term of the stress, kernels/fluid.h, the flow was another: -15 % and -13 %) */
    assert_true(fabs(e1) < 0.10);
    assert_true(fabs(e2) < 0.08 && fabs(e2) < fabs(e1));
    /* the fixed ring's torque, where the liquid is at rest, within 2 % (35 % high without the
     * transpose term) */
    assert_true(fabs(ring_e1) < 0.02 && fabs(ring_e2) < 0.02);
    assert_true(ring1 < -0.95 && ring2 < -0.95);
}

/* 40 % of a small periodic channel in circles denser than the liquid, placed at random: they
 * settle into a bed with many contacts at once and the run stays healthy */
static const char *DENSE =
    "dimensions: 2\n"
    "domain: {min: [0.0, -0.0115], max: [0.028, 0.0115], periodic: [true, false]}\n"
    "fluid: {density: 1130.0, viscosity: 5.75e-6, sound_speed: 4.5}\n"
    "forces: {gravity: [0.0, -9.81], body_force: [2.17e-3, 0.0]}\n"
    "numerics: {dp: 0.0005, viscosity: laminar, walls: mdbc, density_diffusion: 0.1, cfl: 0.2}\n"
    "run: {end_time: 1.0, output_interval: 0.1, density_tolerance: 0.1}\n"
    "geometry:\n"
    "  - channel: {y_min: -0.01, y_max: 0.01, layers: 3, fill: true}\n"
    "solids:\n"
    "  - {shape: circle, diameter: 0.004, density: 1500.0, volume_fraction: 0.4, seed: 8,\n"
    "     region: {min: [0.0, -0.01], max: [0.028, 0.01]}}\n";

static void test_dense_packing(void **state)
{
    sl_sim s;
    char text[4096];
    /* a stiffer solid than CONTACTS' (1 GPa): the overlaps under the bed's weight stay small */
    snprintf(text, sizeof text, "%s%s", DENSE,
             "contacts:\n"
             "  solids: {young_modulus: 1.0e9, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}\n"
             "  walls:  {young_modulus: 1.0e9, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}\n");
    sim_from_text(&s, "dense.yaml", text, NULL, 0);
    double deepest = 0.0, area = 0.0;
    int touching = 0, most = 0;
    long dem_steps = 0;
    for (int k = 0; k < s.bodies.n; k++) area += 3.14159265358979 * 0.002 * 0.002;
    while (s.t < 0.2) {
        sim_step(&s, 0.0);
        deepest = fmax(deepest, deepest_contact(&s, &touching));
        if (touching > most) most = touching;
        if (isfinite(s.dt_dem) && s.dt_dem <= s.dt) dem_steps++;
    }
    double lowest = INFINITY;
    for (int k = 0; k < s.bodies.n; k++) lowest = fmin(lowest, s.bodies.b[k].x[1]);
    printf("# dense channel: %d circles (%.1f %% of the area), t = %.2f s in %ld steps: up to %d "
           "contacts at once, deepest overlap %.3f dp, lowest centre %.5f m (floor + r = -0.008), "
           "max |rho/rho0 - 1| %.3g; the DEM limit set %ld steps\n", s.bodies.n,
           100 * area / (0.028 * 0.02), s.t, s.step, most, deepest, lowest, s.max_rho_dev, dem_steps);
    assert_int_equal(s.bodies.n, 18);
    assert_true(most >= 5);
    assert_true(deepest < 0.1);
    assert_true(lowest > -0.008 - 0.1 * s.scene.dp);
    sl_sim_destroy(&s);
}

/* the shipped dense case builds its 89 bodies */
static void test_dense_case_builds(void **state)
{
    sl_scene sc;
    sl_sim s;
    char err[2048], path[1200];
    snprintf(path, sizeof path, "%s/cases/dense_channel_2d.yaml", tu_source_dir());
    if (sl_scene_load(path, NULL, 0, &sc, err, sizeof err) != 0) fail_msg("%s", err);
    sim_from_scene(&s, &sc);
    double area = 0.0;
    for (int k = 0; k < s.bodies.n; k++) area += s.bodies.b[k].volume;
    printf("# cases/dense_channel_2d.yaml: %d bodies, %.1f %% of the channel (discrete volume)\n",
           s.bodies.n, 100 * area / (0.07 * 0.04));
    assert_int_equal(s.bodies.n, 89);
    assert_true(s.contacts.on);
    sl_sim_destroy(&s);
}

/* ---- a fixed body in a flow: Stokes flow through a square array of cylinders ---- */
/* A fixed circle of radius a in a fully periodic square cell of side L, the liquid driven by a
 * body force f: the drag per cylinder of a flow driven by a mean pressure gradient G at mean
 * (superficial: the cell average, the solid counting zero) velocity U is
 * K_SA = F / (mu U) = 4 pi / (-ln(c)/2 - 0.738 + c - 0.887 c^2 + 2.038 c^3), c = pi a^2 / L^2
 * (Hasimoto 1959; Sangani & Acrivos 1982, Int. J. Multiphase Flow 8:193), at Re = U a / nu << 1.
 * F = G L^2 includes the gradient's push on the solid's own volume; a body force on the liquid
 * alone is G = rho f acting on L^2 (1 - c), so the fluid force on the body is D = (1 - c) F and
 * K = D / (mu U) is compared with (1 - c) K_SA. Steady after 1 s (the slowest viscous mode
 * decays like exp(-4 pi^2 nu t / L^2), e^-40). */
/* the sum of vx over the fluid particles (downloaded now) and their number */
static double fluid_vx_sum(sl_sim *s, size_t *nf)
{
    char err[512];
    assert_int_equal(sl_sim_download(s, err, sizeof err), 0);
    double sum = 0.0;
    *nf = 0;
    for (size_t i = 0; i < s->host.n; i++)
        if (s->host.kind[i] == SL_KIND_FLUID) {
            sum += s->host.vx[i];
            (*nf)++;
        }
    return sum;
}

static double array_drag(int cells_per_side, const char *walls, const char *kc, double *U_out)
{
    const double L = 0.1, a = 0.02, nu = 0.01, rho = 1000.0, f = 0.35;
    char text[2048];
    snprintf(text, sizeof text,
             "dimensions: 2\n"
             "domain: {min: [0.0, 0.0], max: [%g, %g], periodic: [true, true]}\n"
             "fluid: {density: %g, viscosity: %g, sound_speed: 2.0}\n"
             "forces: {body_force: [%g, 0.0]}\n"
             "numerics: {dp: %.17g, viscosity: laminar, density_diffusion: 0.1, cfl: 0.2, walls: %s,"
             " kernel_correction: %s}\n"
             "run: {end_time: 1.0, density_tolerance: 0.05}\n"
             "geometry:\n"
             "  - fluid_block: {min: [0.0, 0.0], max: [%g, %g]}\n"
             "solids:\n"
             "  - {shape: circle, centre: [%g, %g], diameter: %g, density: 1000, motion: fixed}\n",
             L, L, rho, nu, f, L / cells_per_side, walls, kc, L, L, 0.5 * L, 0.5 * L, 2 * a);
    sl_sim s;
    sim_from_text(&s, "array.yaml", text, NULL, 0);
    while (s.t < 1.0)
        sim_step(&s, 0.0);
    size_t nf;
    double U = fluid_vx_sum(&s, &nf) * s.scene.dp * s.scene.dp / (L * L), D = s.bodies.b[0].f_fluid[0];
    *U_out = U;
    sl_sim_destroy(&s);
    return D / (rho * nu * U);
}

static void test_fixed_cylinder_array(void **state)
{
    const double c = 3.14159265358979 * 0.02 * 0.02 / (0.1 * 0.1);
    const double K_sa = 4.0 * 3.14159265358979 /
                        (-0.5 * log(c) - 0.738 + c - 0.887 * c * c + 2.038 * c * c * c);
    const double K_ref = (1.0 - c) * K_sa;
    /* DBC and mDBC with the default (particle) kernel correction, and mDBC with its pair form */
    static const char *const walls[3] = {"dbc", "mdbc", "mdbc"};
    static const char *const kc[3] = {"true", "true", "pair"};
    double e[3][2], K[3][2], U;
    for (int w = 0; w < 3; w++)
        for (int r = 0; r < 2; r++) {
            K[w][r] = array_drag(r ? 40 : 20, walls[w], kc[w], &U);
            e[w][r] = K[w][r] / K_ref - 1.0;
        }
    printf("# fixed cylinder in a periodic square array (c = %.4f, Re = U a / nu = %.3f), "
           "K = D / (mu U) against (1 - c) K_SA = %.3f:\n", c, U * 0.02 / 0.01, K_ref);
    static const char *const label[3] = {"DBC  (rigid body velocity)", "mDBC (mirrored, no-slip)",
                                         "mDBC (mirrored, no-slip)"};
    for (int w = 0; w < 3; w++)
        printf("#   %s, kernel_correction %s: %.3f at d = 8 dp (%+.2f %%), %.3f at 16 dp "
               "(%+.2f %%), order %.2f\n", label[w], kc[w], K[w][0], 100 * e[w][0], K[w][1],
               100 * e[w][1], log2(fabs(e[w][0] / e[w][1])));
    /* DBC: the rigid velocity is a weak no-slip, too little drag, first order in dp */
    assert_true(e[0][1] < 0.0 && fabs(e[0][1]) < fabs(e[0][0]));
    assert_true(log2(fabs(e[0][0] / e[0][1])) > 0.5);
    /* mDBC: the body's ghost no-slip; the series' own uncertainty at this c is 1-2 % */
    assert_true(fabs(e[1][0]) < 0.03 && fabs(e[1][1]) < 0.03);
    /* the pair form also corrects the liquid next to the body (the default leaves it
     * uncorrected, fluid.h), and the body feels more drag; it is not held to the bound above
     * (docs/bodies.md: +1.1 % at 8 dp, +4.6 % at 16 dp) */
    assert_true(K[2][0] > K[1][0] && K[2][1] > K[1][1]);
}

/* ---- a sphere settling at Re << 1: a periodic array of spheres (3D) ---- */
/* A sphere of 1500 kg/m^3 (d = 8 dp) in a fully periodic cube of side L = 2.5 d of liquid
 * (rho 1000, nu 0.01 m^2/s), gravity g along -x and a pressure gradient (body force b along
 * +x) that carries the weight of the liquid and of the sphere, so the total momentum stays put
 * and the sphere settles through the liquid at a steady relative speed: the sedimentation of a
 * simple cubic array. Its drag against the superficial relative velocity U = (V_f / L^3)
 * (u_f - u_s) is K = F / (6 pi mu a U) = 1 / (1 - 1.7601 c^1/3 + c - 1.5593 c^2 + 3.9799 c^8/3
 * - 3.0734 c^10/3), c = 4/3 pi a^3 / L^3 (Hasimoto 1959; Sangani & Acrivos 1982), times
 * (1 - c) for a force on the liquid alone (as in 2D). Re = U a / nu ~ 5e-4. */
static double cubic_array_k(double c)
{
    double c3 = cbrt(c);
    return 1.0 / (1.0 - 1.7601 * c3 + c - 1.5593 * c * c + 3.9799 * pow(c, 8.0 / 3.0) -
                  3.0734 * pow(c, 10.0 / 3.0));
}

/* the superficial speed of the liquid relative to body 0 along x, (V_f / V) (u_f - u_s); the
 * liquid's mean velocity in *uf */
static double relative_speed(sl_sim *s, double *uf)
{
    size_t nf;
    *uf = fluid_vx_sum(s, &nf) / (double)nf;
    return (double)nf / (double)s->host.n * (*uf - s->bodies.b[0].v[0]);
}

/* the sphere's relative speed against the drag law's, with kernel_correction kc */
static void settling_sphere(const char *kc, double *err_ref, double *steadiness, double *re)
{
    const double L = 0.05, a = 0.01, nu = 0.01, rho = 1000.0, rho_p = 1500.0, g = 1.0;
    const double c = 4.0 / 3.0 * 3.14159265358979 * a * a * a / (L * L * L);
    const double b = g * (1.0 + (rho_p / rho - 1.0) * c);   /* about: the analysis needs no more */
    char text[2048];
    snprintf(text, sizeof text,
             "dimensions: 3\n"
             "domain: {min: [0, 0, 0], max: [%g, %g, %g], periodic: [true, true, true]}\n"
             "fluid: {density: %g, viscosity: %g, sound_speed: 4.0}\n"
             "forces: {gravity: [%g, 0, 0], body_force: [%.17g, 0, 0]}\n"
             "numerics: {dp: %.17g, viscosity: laminar, density_diffusion: 0.0, cfl: 0.2, walls: mdbc,"
             " kernel_correction: %s}\n"
             "run: {end_time: 1.0, density_tolerance: 0.05}\n"
             "geometry:\n"
             "  - fluid_block: {min: [0, 0, 0], max: [%g, %g, %g]}\n"
             "solids:\n"
             "  - {shape: sphere, centre: [%g, %g, %g], diameter: %g, density: %g}\n",
             L, L, L, rho, nu, -g, b, L / 20, kc, L, L, L, L / 2, L / 2, L / 2, 2 * a, rho_p);
    sl_sim s;
    sim_from_text(&s, "settling.yaml", text, NULL, 0);
    const sl_body *bd = &s.bodies.b[0];
    double U_mid = 0.0, uf = 0.0, U = 0.0;
    while (s.t < 0.15) {
        sim_step(&s, 0.0);
        if ((U_mid == 0.0 && s.t >= 0.1) || s.t >= 0.15) {
            U = relative_speed(&s, &uf);
            if (U_mid == 0.0) U_mid = U;
        }
    }
    const double us = bd->v[0];
    const double D = bd->f_fluid[0], K = D / (6.0 * 3.14159265358979 * rho * nu * a * U);
    const double K_ref = (1.0 - c) * cubic_array_k(c);
    const double U_ref = D / (6.0 * 3.14159265358979 * rho * nu * a * K_ref);
    printf("# settling sphere, simple cubic array (c = %.4f, d = 8 dp), kernel_correction %s, t = %.2f s: sphere %.4e m/s, "
           "liquid %.3e m/s; relative superficial speed %.4e m/s (%.4e at t = 0.1 s) against "
           "%.4e from the drag law (%+.2f %%); K %.4f vs (1 - c) K_SA %.4f; Re %.2e\n", c, kc, s.t, us,
           uf, U, U_mid, U_ref, 100 * (U / U_ref - 1), K, K_ref, U * a / nu);
    *err_ref = U / U_ref - 1.0;
    *steadiness = U / U_mid - 1.0;
    *re = U * a / nu;
    sl_sim_destroy(&s);
}

static void test_settling_sphere_array(void **state)
{
    static const char *const kc[2] = {"pair", "particle"};
    for (int k = 0; k < 2; k++) {
        double e, steady, re;
        settling_sphere(kc[k], &e, &steady, &re);
        assert_true(fabs(steady) < 0.005);    /* terminal: steady */
        assert_true(fabs(e) < 0.05);
        assert_true(re < 1.0);
    }
}

int main(void)
{
    struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_refusals),
        cmocka_unit_test(test_build_refusals),
        cmocka_unit_test(test_discretised_body),
        cmocka_unit_test(test_constant_force_exact),
        cmocka_unit_test(test_free_rotation),
        cmocka_unit_test(test_momentum_exchange),
        cmocka_unit_test(test_neutral_buoyancy),
        cmocka_unit_test(test_reduced_gravity),
        cmocka_unit_test(test_fixed_cylinder_array),
        cmocka_unit_test(test_settling_sphere_array),
        cmocka_unit_test(test_settles_onto_wall),
        cmocka_unit_test(test_shifting_next_to_body),
        cmocka_unit_test(test_couette_torque),
        cmocka_unit_test(test_couette_torque_power_law),
        cmocka_unit_test(test_dense_packing),
        cmocka_unit_test(test_dense_case_builds),
    };
    return tu_run_group("bodies", tests, sizeof(tests) / sizeof(tests[0]), NULL, NULL);
}
