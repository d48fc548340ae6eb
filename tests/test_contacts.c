/* test_contacts.c: DEM contacts (sluice/contacts.h) against closed forms (validation.md 10).
 * Bodies are built here without a fluid and advanced by the solver's own symplectic scheme
 * (sl_bodies_predict / correct) with the contact limit on the time step (eq 5.11), so what is
 * measured is what a run does: Hertz head-on impacts against the table, the coefficient of
 * restitution of the Hertz-Tsuji and linear laws at several e and speeds, the contact time,
 * sliding and rolling friction on a wall and an incline (the stick-slip transition), and an
 * ellipse (DCDEM, from its particles) hitting a frictionless wall at an angle, whose changes of
 * momentum match one normal impulse through the contact point. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sluice/contacts.h"

static const double PI = 3.14159265358979323846;
static const sl_material STEEL = {210e9, 0.30, 1.0, 0.0};
static const sl_material GLASS = {63e9, 0.24, 1.0, 0.0};

typedef struct world {
    sl_scene sc;
    sl_bodies B;
    sl_contacts C;
} world;

static void world_init(world *w, int dim, int nbodies, double dp)
{
    memset(w, 0, sizeof *w);
    snprintf(w->sc.path, sizeof w->sc.path, "test");
    w->sc.dim = dim;
    w->sc.dp = dp;
    w->sc.contacts.on = 1;
    w->sc.contacts.model = SL_CONTACT_HERTZ;
    w->B.n = nbodies;
    w->B.dim = dim;
    w->B.b = calloc((size_t)nbodies, sizeof(sl_body));
    w->B.first = calloc((size_t)nbodies + 1, sizeof(uint32_t));
    w->B.r0 = calloc(1, sizeof(double));
    for (int a = 0; a < 3; a++) w->B.len[a] = 1.0;
    assert_non_null(w->B.b);
}

/* a floor z = 0 (3D) or y = 0 (2D): the bottom face of a large box */
static void add_floor(world *w)
{
    sl_piece *p = &w->sc.pieces[w->sc.n_pieces++];
    p->kind = SL_PIECE_BOX;
    p->layers = 1;
    p->open_top = 1;
    for (int a = 0; a < 3; a++) {
        p->lo[a] = a == w->sc.dim - 1 ? 0.0 : -10.0;
        p->hi[a] = 10.0;
    }
}

static void set_sphere(sl_body *b, double r, double rho, const sl_material *m, int dim)
{
    memset(b, 0, sizeof *b);
    b->shape = dim == 3 ? SL_SHAPE_SPHERE : SL_SHAPE_CIRCLE;
    b->semi[0] = b->semi[1] = b->semi[2] = r;
    b->radius = r;
    b->material = *m;
    b->mass = dim == 3 ? 4.0 / 3.0 * PI * r * r * r * rho : PI * r * r * rho;
    double I = (dim == 3 ? 0.4 : 0.5) * b->mass * r * r;
    for (int a = 0; a < 3; a++) {
        b->inertia[4 * a] = I;
        b->inv_inertia[4 * a] = 1.0 / I;
    }
    b->q[0] = 1.0;
}

static void world_start(world *w)
{
    assert_int_equal(sl_contacts_init(&w->C, &w->sc, &w->B, NULL, 0), 0);
    assert_true(w->C.on);
}

static void world_free(world *w)
{
    sl_contacts_free(&w->C);
    sl_bodies_free(&w->B);
}

static void rates(world *w, double tau)
{
    double zero[SL_BODY_SUMS * 64] = {0};
    sl_bodies_set_forces(&w->B, zero);
    sl_contacts_forces(&w->C, &w->B, tau);
}

/* one step of the solver's symplectic scheme; returns dt */
static double step(world *w, double dt_max)
{
    rates(w, 0.0);
    double dt = fmin(dt_max, sl_contacts_dt(&w->C, dt_max));
    sl_bodies_predict(&w->B, dt);
    rates(w, 0.5 * dt);
    sl_bodies_correct(&w->B, dt);
    sl_contacts_commit(&w->C, dt);
    return dt;
}

/* ---- Hertz head-on impact of two identical spheres (validation.md 10 table) ---- */
typedef struct impact { double t_c, delta_max, f_max, e; int steps; } impact;

static impact head_on(const sl_material *m, double r, double rho, double v0)
{
    world w;
    world_init(&w, 3, 2, r / 5.0);
    for (int k = 0; k < 2; k++) {
        set_sphere(&w.B.b[k], r, rho, m, 3);
        w.B.b[k].x[0] = k ? r + 0.2 * r : -r - 0.2 * r;
        w.B.b[k].v[0] = k ? -0.5 * v0 : 0.5 * v0;
    }
    world_start(&w);
    impact out = {0};
    double t = 0.0, t_on = -1.0, prev_delta = -0.4 * r;
    for (int n = 0; n < 200000; n++) {
        double dt = step(&w, 1e-3 * r / v0);
        t += dt;
        double delta = 2.0 * r - (w.B.b[1].x[0] - w.B.b[0].x[0]);
        if (delta > 0.0 && t_on < 0.0) t_on = t - dt * delta / (delta - prev_delta);
        if (delta > 0.0) out.steps++;
        if (delta > out.delta_max) out.delta_max = delta;
        for (size_t k = 0; k < w.C.n; k++) out.f_max = fmax(out.f_max, w.C.c[k].fn);
        if (t_on >= 0.0 && delta <= 0.0) {
            out.t_c = t - dt * delta / (delta - prev_delta) - t_on;
            break;
        }
        prev_delta = delta;
    }
    out.e = (w.B.b[1].v[0] - w.B.b[0].v[0]) / v0;
    world_free(&w);
    return out;
}

static void test_hertz_head_on(void **state)
{
    (void)state;
    /* R, v0 and the table's delta_max, t_c, F_max */
    const struct { const sl_material *m; double rho, r, v0, dmax, tc, fmax; } rows[] = {
        {&STEEL, 7800, 0.005, 0.1, 1.616e-6, 4.755e-5, 15.80},
        {&STEEL, 7800, 0.005, 1.0, 1.020e-5, 3.000e-5, 250.4},
        {&STEEL, 7800, 0.005, 10., 6.432e-5, 1.893e-5, 3968},
        {&STEEL, 7800, 0.010, 1.0, 2.039e-5, 6.001e-5, 1002},
        {&GLASS, 2500, 0.005, 1.0, 1.062e-5, 3.124e-5, 77.07},
        {&GLASS, 2500, 0.010, 1.0, 2.123e-5, 6.248e-5, 308.3},
    };
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
        impact im = head_on(rows[k].m, rows[k].r, rows[k].rho, rows[k].v0);
        printf("  %s R %.3f v0 %5.1f: t_c %.4e (table %.4e, %+.2f%%), delta_max %.4e (%+.2f%%), "
               "F_max %.4g (%+.2f%%), e %.6f, %d steps in contact\n",
               rows[k].m == &STEEL ? "steel" : "glass", rows[k].r, rows[k].v0, im.t_c, rows[k].tc,
               100 * (im.t_c / rows[k].tc - 1), im.delta_max, 100 * (im.delta_max / rows[k].dmax - 1),
               im.f_max, 100 * (im.f_max / rows[k].fmax - 1), im.e, im.steps);
        /* the table has 4 digits: 1% on t_c, 0.5% on delta_max and F_max (validation.md) */
        assert_true(fabs(im.t_c / rows[k].tc - 1.0) < 0.01);
        assert_true(fabs(im.delta_max / rows[k].dmax - 1.0) < 0.005);
        assert_true(fabs(im.f_max / rows[k].fmax - 1.0) < 0.005);
        assert_true(fabs(im.e - 1.0) < 1e-4);   /* elastic: energy kept */
        assert_true(im.steps >= 45);            /* the eq 5.11 limit resolves the contact */
    }
}

/* ---- a sphere dropped on the floor without gravity at speed v0 ---- */
static impact wall_impact(sl_contact_model model, double e, double v0, double stiffness)
{
    world w;
    const double r = 0.005;
    world_init(&w, 3, 1, r / 5.0);
    add_floor(&w);
    w.sc.contacts.model = model;
    w.sc.contacts.stiffness = stiffness;
    sl_material m = STEEL;
    m.restitution = e;
    w.sc.contacts.walls = m;
    set_sphere(&w.B.b[0], r, 7800, &m, 3);
    w.B.b[0].x[2] = 1.2 * r;
    w.B.b[0].v[2] = -v0;
    world_start(&w);
    impact out = {0};
    double t = 0.0, t_on = -1.0, prev = -0.2 * r;
    for (int n = 0; n < 200000; n++) {
        double dt = step(&w, 1e-3 * r / v0);
        t += dt;
        double delta = r - w.B.b[0].x[2];
        if (delta > 0.0 && t_on < 0.0) t_on = t - dt * delta / (delta - prev);
        if (delta > 0.0) out.steps++;
        if (delta > out.delta_max) out.delta_max = delta;
        if (t_on >= 0.0 && delta <= 0.0) {
            out.t_c = t - dt * delta / (delta - prev) - t_on;
            break;
        }
        prev = delta;
    }
    out.e = w.B.b[0].v[2] / v0;
    world_free(&w);
    return out;
}

static void test_restitution_hertz(void **state)
{
    (void)state;
    /* Tsuji damping: e does not depend on the speed; the contact lengthens as in the table */
    const double es[] = {0.3, 0.48640, 0.7, 0.9};
    const double tc_table[] = {0.0, 3.232, 0.0, 0.0};   /* t_c v0 / delta_max,el at alpha 0.5 */
    const sl_material *m = &STEEL;
    double estar = 1.0 / ((1 - m->poisson_ratio * m->poisson_ratio) / m->young_modulus * 2.0);
    for (int k = 0; k < 4; k++)
        for (int s = 0; s < 3; s++) {
            double v0 = s == 0 ? 0.1 : s == 1 ? 1.0 : 10.0;
            impact im = wall_impact(SL_CONTACT_HERTZ, es[k], v0, 0.0);
            printf("  hertz e %.5f v0 %5.1f: measured %.5f (%+.3f%%), t_c %.4e s, %d steps\n",
                   es[k], v0, im.e, 100 * (im.e / es[k] - 1), im.t_c, im.steps);
            assert_true(fabs(im.e / es[k] - 1.0) < 0.005);
            if (tc_table[k] > 0.0) {
                /* elastic delta_max of the sphere on a rigid-like wall of the same steel */
                double mass = 4.0 / 3.0 * PI * 0.005 * 0.005 * 0.005 * 7800;
                double dmax = pow(15.0 * mass * v0 * v0 / (16.0 * estar * sqrt(0.005)), 0.4);
                double ratio = im.t_c * v0 / dmax;
                printf("    t_c v0 / delta_max,el = %.4f (table %.3f)\n", ratio, tc_table[k]);
                assert_true(fabs(ratio / tc_table[k] - 1.0) < 0.01);
            }
        }
}

static void test_restitution_linear(void **state)
{
    (void)state;
    const double es[] = {0.1, 0.5, 0.9};
    const double tcw[] = {3.8951, 3.2172, 3.1434};   /* t_c omega0, validation.md 10 */
    const double k_n = 1e6, mass = 4.0 / 3.0 * PI * 0.005 * 0.005 * 0.005 * 7800;
    for (int k = 0; k < 3; k++) {
        impact im = wall_impact(SL_CONTACT_LINEAR, es[k], 1.0, k_n);
        double tw = im.t_c * sqrt(k_n / mass);
        printf("  linear e %.2f: measured %.5f (%+.3f%%), t_c omega0 %.4f (table %.4f), %d steps\n",
               es[k], im.e, 100 * (im.e / es[k] - 1), tw, tcw[k], im.steps);
        assert_true(fabs(im.e / es[k] - 1.0) < 0.005);
        assert_true(fabs(tw / tcw[k] - 1.0) < 0.01);
    }
}

/* ---- friction ---- */
/* a sphere sliding without spin on the floor under gravity decelerates at mu g until it rolls,
 * at t = 2 v0 / (7 mu g) with speed 5/7 v0 */
static void test_sliding_to_rolling(void **state)
{
    (void)state;
    world w;
    const double r = 0.005, g = 9.81, mu = 0.3, v0 = 1.0;
    world_init(&w, 3, 1, r / 5.0);
    add_floor(&w);
    sl_material m = STEEL;
    m.restitution = 0.5;
    m.friction = mu;
    m.young_modulus = 1e8;   /* soft: a quick rest on the floor, and a long test stays short */
    w.sc.contacts.walls = m;
    set_sphere(&w.B.b[0], r, 7800, &m, 3);
    w.B.gravity[2] = -g;
    double K = 4.0 / 3.0 * (m.young_modulus / (2 * (1 - m.poisson_ratio * m.poisson_ratio))) * sqrt(r);
    double rest = pow(w.B.b[0].mass * g / K, 2.0 / 3.0);
    w.B.b[0].x[2] = r - rest;
    world_start(&w);
    /* settle on the floor first, then slide */
    double t = 0.0;
    while (t < 0.01) t += step(&w, 1e-5);
    w.B.b[0].v[0] = v0;
    memset(w.B.b[0].L, 0, sizeof w.B.b[0].L);
    memset(w.B.b[0].w, 0, sizeof w.B.b[0].w);
    double t_roll = 2.0 * v0 / (7.0 * mu * g), t0 = t, v_half = 0.0;
    while (t - t0 < 1.5 * t_roll) {
        t += step(&w, 1e-5);
        if (v_half == 0.0 && t - t0 >= 0.5 * t_roll) v_half = w.B.b[0].v[0];
    }
    double v_end = w.B.b[0].v[0], spin = w.B.b[0].w[1] * r;
    double v_half_theory = v0 - mu * g * 0.5 * t_roll;
    printf("  sliding: v(t_roll/2) %.5f (theory %.5f), v end %.5f (5/7 v0 = %.5f), w r %.5f\n",
           v_half, v_half_theory, v_end, 5.0 / 7.0 * v0, spin);
    assert_true(fabs(v_half / v_half_theory - 1.0) < 0.01);
    assert_true(fabs(v_end / (5.0 / 7.0 * v0) - 1.0) < 0.01);
    assert_true(fabs(spin / v_end - 1.0) < 0.01);   /* rolls without slipping */
    world_free(&w);
}

/* a sphere on an incline (gravity tilted by theta): it rolls without slipping, accelerating at
 * 5/7 g sin(theta), while tan(theta) < 7/2 mu; beyond, it slips at g (sin - mu cos) */
static double incline_acceleration(double theta, double mu, double *slip_speed)
{
    world w;
    const double r = 0.005, g = 9.81;
    world_init(&w, 3, 1, r / 5.0);
    add_floor(&w);
    sl_material m = STEEL;
    m.restitution = 0.5;
    m.friction = mu;
    m.young_modulus = 1e8;
    w.sc.contacts.walls = m;
    set_sphere(&w.B.b[0], r, 7800, &m, 3);
    w.B.gravity[0] = g * sin(theta);
    w.B.gravity[2] = -g * cos(theta);
    double K = 4.0 / 3.0 * (m.young_modulus / (2 * (1 - m.poisson_ratio * m.poisson_ratio))) * sqrt(r);
    w.B.b[0].x[2] = r - pow(w.B.b[0].mass * g * cos(theta) / K, 2.0 / 3.0);
    world_start(&w);
    double t = 0.0, v1 = 0.0, t1 = 0.02, t2 = 0.06;
    while (t < t1) t += step(&w, 1e-5);
    v1 = w.B.b[0].v[0];
    double T1 = t;
    while (t < t2) t += step(&w, 1e-5);
    double a = (w.B.b[0].v[0] - v1) / (t - T1);
    *slip_speed = w.B.b[0].v[0] - w.B.b[0].w[1] * r;
    world_free(&w);
    return a;
}

static void test_stick_slip(void **state)
{
    (void)state;
    const double g = 9.81, mu = 0.2, th_c = atan(3.5 * mu);
    for (int s = 0; s < 2; s++) {
        double theta = s == 0 ? atan(0.8 * 3.5 * mu) : atan(1.2 * 3.5 * mu), slip;
        double a = incline_acceleration(theta, mu, &slip);
        double expect = s == 0 ? 5.0 / 7.0 * g * sin(theta) : g * (sin(theta) - mu * cos(theta));
        printf("  incline %.2f deg (transition %.2f): a %.5f (theory %.5f, %s), slip speed %.3g m/s\n",
               theta * 180 / PI, th_c * 180 / PI, a, expect, s == 0 ? "rolling" : "slipping", slip);
        assert_true(fabs(a / expect - 1.0) < 0.01);
        if (s == 0) assert_true(fabs(slip) < 1e-3);
        else assert_true(slip > 0.01);
    }
}

/* ---- an ellipse (from its particles) hits a frictionless wall at an angle ---- */
static void test_oblique_ellipse(void **state)
{
    (void)state;
    const double dp = 0.001, a = 0.008, b = 0.004, rho = 2500, e = 0.8, angle = 0.5;
    world w;
    world_init(&w, 2, 1, dp);
    add_floor(&w);
    sl_material m = GLASS;
    m.restitution = e;
    w.sc.contacts.walls = m;
    sl_body *bd = &w.B.b[0];
    memset(bd, 0, sizeof *bd);
    bd->shape = SL_SHAPE_ELLIPSE;
    bd->semi[0] = a;
    bd->semi[1] = b;
    bd->material = m;
    /* body particles on the body-frame lattice inside the ellipse */
    double *r0 = malloc(3 * 2000 * sizeof(double));
    size_t np = 0;
    for (int i = -20; i <= 20; i++)
        for (int j = -20; j <= 20; j++) {
            double x = i * dp, y = j * dp;
            if ((x / a) * (x / a) + (y / b) * (y / b) <= 1.0) {
                r0[3 * np] = x;
                r0[3 * np + 1] = y;
                r0[3 * np + 2] = 0.0;
                np++;
            }
        }
    double pm = rho * dp * dp, I = 0.0, rmax = 0.0;
    for (size_t p = 0; p < np; p++) {
        double d2 = r0[3 * p] * r0[3 * p] + r0[3 * p + 1] * r0[3 * p + 1];
        I += pm * (d2 + dp * dp / 6.0);
        rmax = fmax(rmax, sqrt(d2));
    }
    free(w.B.r0);
    w.B.r0 = r0;
    w.B.np = np;
    w.B.first[1] = (uint32_t)np;
    bd->mass = pm * (double)np;
    bd->radius = rmax;
    for (int k = 0; k < 3; k++) {
        bd->inertia[4 * k] = I;
        bd->inv_inertia[4 * k] = 1.0 / I;
    }
    bd->q[0] = cos(0.5 * angle);
    bd->q[3] = sin(0.5 * angle);
    bd->x[0] = 0.0;
    bd->x[1] = a + 2 * dp;
    bd->v[0] = 0.03;
    bd->v[1] = -0.1;
    world_start(&w);
    assert_true(w.C.surface[1] < (int)np);   /* the interior is not on the surface */
    double P0[2] = {bd->mass * bd->v[0], bd->mass * bd->v[1]}, L0 = bd->L[2];
    double arm[3] = {0}, t = 0.0;
    int touched = 0;
    for (int n = 0; n < 200000 && !(touched && w.C.n == 0); n++) {
        double dt = step(&w, 1e-5);
        t += dt;
        if (w.C.n > 0) touched = 1;
    }
    assert_true(touched);
    double dP[2] = {bd->mass * bd->v[0] - P0[0], bd->mass * bd->v[1] - P0[1]}, dL = bd->L[2] - L0;
    /* where the impulse acted: dL = (p - c) x dP with dP along y gives p_x - c_x = dL / dP_y */
    arm[0] = dL / dP[1];
    /* the deepest point of the tilted ellipse at impact, relative to its centre */
    double ca = cos(angle), sa = sin(angle);
    double sx = -sa * ca * (a * a - b * b) / sqrt(a * a * sa * sa + b * b * ca * ca);
    printf("  oblique ellipse: dPx/|dP| %.2e, impulse arm %.5f m (support point %.5f m, dp %.4f)\n",
           dP[0] / fabs(dP[1]), arm[0], sx, dp);
    assert_true(fabs(dP[0]) < 1e-9 * fabs(dP[1]));   /* frictionless: no tangential impulse */
    assert_true(fabs(arm[0] - sx) < dp);             /* through the surfaces' contact point */
    /* one normal impulse J at the arm with restitution e at that point:
     * J = (1 + e) m_eff |v_n|, 1 / m_eff = 1 / M + arm^2 / I */
    double m_eff = 1.0 / (1.0 / bd->mass + arm[0] * arm[0] / I);
    double J = (1.0 + e) * m_eff * fabs(P0[1] / bd->mass);
    printf("  impulse %.6e N s/m, one-impulse theory %.6e (%+.3f%%)\n", dP[1], J,
           100 * (dP[1] / J - 1));
    assert_true(fabs(dP[1] / J - 1.0) < 0.02);
    world_free(&w);
}

/* ---- the committed contact list goes through a checkpoint unchanged ---- */
static void test_pack_roundtrip(void **state)
{
    (void)state;
    world w;
    const double r = 0.005;
    world_init(&w, 3, 1, r / 5.0);
    add_floor(&w);
    sl_material m = STEEL;
    m.friction = 0.3;
    m.young_modulus = 1e8;
    w.sc.contacts.walls = m;
    set_sphere(&w.B.b[0], r, 7800, &m, 3);
    w.B.gravity[2] = -9.81;
    w.B.b[0].x[2] = r - 1e-6;
    w.B.b[0].v[0] = 0.1;
    world_start(&w);
    for (int n = 0; n < 50; n++) step(&w, 1e-5);
    assert_int_equal((int)w.C.n, 1);
    assert_true(fabs(w.C.c[0].xi[0]) > 0.0);
    double packed[SL_CONTACT_PACKED];
    sl_contacts_pack(&w.C, packed);
    world w2 = w;
    memset(&w2.C, 0, sizeof w2.C);
    assert_int_equal(sl_contacts_init(&w2.C, &w.sc, &w.B, NULL, 0), 0);
    assert_int_equal(sl_contacts_unpack(&w2.C, packed, 1), 0);
    assert_int_equal(w2.C.c[0].i, 0);
    assert_int_equal(w2.C.c[0].j, -1 - 4);   /* the floor: faces x-, x+, y-, y+, then z- */
    assert_memory_equal(w2.C.c[0].xi, w.C.c[0].xi, sizeof w.C.c[0].xi);
    sl_contacts_free(&w2.C);
    world_free(&w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hertz_head_on),
        cmocka_unit_test(test_restitution_hertz),
        cmocka_unit_test(test_restitution_linear),
        cmocka_unit_test(test_sliding_to_rolling),
        cmocka_unit_test(test_stick_slip),
        cmocka_unit_test(test_oblique_ellipse),
        cmocka_unit_test(test_pack_roundtrip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
