/* test_analyze.c: the analytic steady profiles (src/analytic.c) against the tables of
 * validation.md 1c, the regularised exact profile, `sluice analyze profile` (src/analyze.c) on
 * synthetic run folders whose fluid carries an analytic velocity field, and `sluice analyze
 * trajectory` on synthetic bodies.csv files with a designed approach to equilibrium. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include "test_fs.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sluice/analytic.h"
#include "sluice/analyze.h"
#include "sluice/output.h"
#include "sluice/particles.h"
#include "sluice/scene.h"

#define ERRLEN 4096

/* ---------------------------------------------------------------- helpers */

/* |v - table| within half a unit of the table's last digit */
static void assert_digits(double v, double table, int decimals, const char *what)
{
    double tol = 0.5 * pow(10.0, -decimals) * (1.0 + 1e-9);
    if (!(fabs(v - table) <= tol)) {
        printf("# %s: got %.8f, table %.*f\n", what, v, decimals, table);
        fail();
    }
}

static sl_flow_ref unit_ref(sl_flow_geometry g, sl_reference_kind kind, double n, double tau_y)
{
    /* R = h = 1, tau_w = 1 (pipe: G = 2; channel: G = 1), k = 1 */
    sl_flow_ref f;
    memset(&f, 0, sizeof(f));
    f.geometry = g;
    f.kind = kind;
    f.half_width = 1.0;
    f.G = g == SL_FLOW_PIPE ? 2.0 : 1.0;
    f.rho0 = 1000.0;
    f.k = 1.0;
    f.n = n;
    f.tau_y = tau_y;
    f.m = 0.0;
    f.mu_max = INFINITY;
    return f;
}


static void spit(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}


static int file_exists(const char *dir, const char *name)
{
    char p[8192];
    struct stat st;
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return stat(p, &st) == 0;
}

/* a scene filled in C (the loader is tested in test_scene.c) */
static void channel_scene(sl_scene *s, double y_min, double y_max)
{
    memset(s, 0, sizeof(*s));
    snprintf(s->path, sizeof s->path, "channel.yaml");
    snprintf(s->name, sizeof s->name, "channel");
    s->dim = 2;
    s->rho0 = 1000.0;
    s->nu = 1e-3;
    s->body_force[0] = 1.0;
    s->t_end = 1.0;
    s->reference = SL_REF_NEWTONIAN;
    s->average_from = 0.4;
    s->bins = 40;
    s->n_pieces = 1;
    s->pieces[0].kind = SL_PIECE_CHANNEL;
    s->pieces[0].lo[1] = y_min;
    s->pieces[0].hi[1] = y_max;
    s->pieces[0].layers = 3;
    s->pieces[0].fill = 1;
}

static void pipe_scene(sl_scene *s, double yc, double zc, double R)
{
    channel_scene(s, 0.0, 1.0);
    snprintf(s->path, sizeof s->path, "pipe.yaml");
    snprintf(s->name, sizeof s->name, "pipe");
    s->dim = 3;
    s->pieces[0].kind = SL_PIECE_PIPE;
    s->pieces[0].centre[1] = yc;
    s->pieces[0].centre[2] = zc;
    s->pieces[0].radius = R;
}

static void set_rheology(sl_scene *s, double k, double n, double tau_y, double m, double mu_max)
{
    s->rheology.on = 1;
    s->rheology.k = k;
    s->rheology.n = n;
    s->rheology.tau_y = tau_y;
    s->rheology.m = m;
    s->rheology.mu_max = mu_max;
    s->nu = 0.0;
}

typedef double (*vel_fn)(const sl_flow_ref *f, double s);

/* Writes a run folder: snapshots at the given times; at t < 0.25 the fluid is at rest (it must
 * fall outside the window), later it carries u(s). Fluid on a dp lattice inside the channel or
 * pipe, plus boundary particles outside with a velocity that would spoil the profile. */
static void write_run(const char *dir, const sl_flow_ref *f, vel_fn u, double dp, int float64,
                      const double *times, int n_times)
{
    char err[ERRLEN];
    sl_output o;
    sl_particles pt;
    int pipe = f->geometry == SL_FLOW_PIPE, dim = pipe ? 3 : 2;
    double h = f->half_width, yc = f->centre[1], zc = f->centre[2];
    int nh = (int)ceil(h / dp) + 3;
    assert_int_equal(sl_output_prepare_dir(dir, 0, err, sizeof err), 0);
    assert_int_equal(sl_output_open(&o, dir, dim, float64, err, sizeof err), 0);
    assert_int_equal(sl_particles_init(&pt, dim, 1024), 0);
    double *speed = NULL;
    size_t ns = 0;
    if (!pipe) { /* one value per lattice row, the rows are shared by the columns */
        speed = malloc(sizeof(double) * (size_t)(2 * nh));
        assert_non_null(speed);
        for (int j = -nh; j < nh; j++) speed[j + nh] = u(f, (j + 0.5) * dp);
    }
    int ncols = pipe ? 1 : 4;
    for (int c = 0; c < ncols; c++)
        for (int j = -nh; j < nh; j++)
            for (int l = pipe ? -nh : 0; l < (pipe ? nh : 1); l++) {
                double dy = (j + 0.5) * dp, dz = pipe ? (l + 0.5) * dp : 0.0;
                double s = pipe ? hypot(dy, dz) : fabs(dy);
                int fluid = s < h;
                if (s > h + 3 * dp) continue;
                double r[3] = { c * dp, yc + dy, pipe ? zc + dz : 0.0 };
                assert_int_equal(sl_particles_push(&pt, r, f->rho0, fluid ? 0 : 1), 0);
                pt.vx[pt.n - 1] = fluid ? (pipe ? u(f, s) : speed[j + nh]) : 1e3;
                ns++;
            }
    double *vx = malloc(sizeof(double) * pt.n);
    assert_non_null(vx);
    memcpy(vx, pt.vx, sizeof(double) * pt.n);
    for (int i = 0; i < n_times; i++) {
        for (size_t p = 0; p < pt.n; p++) pt.vx[p] = times[i] < 0.25 ? 0.0 : vx[p];
        assert_int_equal(sl_output_write_snapshot(&o, &pt, times[i], 100 * i, NULL, 1, err, sizeof err), 0);
    }
    sl_output_close(&o);
    sl_particles_free(&pt);
    free(vx);
    free(speed);
}

static sl_profile_options quiet_options(void)
{
    sl_profile_options o = { NAN, NAN, 0, 0, 0, 1, 1 };
    return o;
}

static double width_of_bin_at(const sl_profile_result *r, double s, sl_profile_side side)
{
    for (int i = 0; i < r->n_bins; i++)
        if (r->bins[i].side == side && s >= r->bins[i].lo && s <= r->bins[i].hi)
            return r->bins[i].hi - r->bins[i].lo;
    return NAN;
}

static void print_result(const char *what, const sl_profile_result *r)
{
    printf("# %s: L2 ref %.3e hbp %.3e, Linf ref %.3e hbp %.3e, Q sim/ref %.6f sim/hbp %.6f, "
           "tau_w %.5g sim %.5g, plug sim %.5g ref %.5g, Re %.4g\n", what, r->l2_ref, r->l2_hbp,
           r->linf_ref, r->linf_hbp, r->q_sim / r->q_ref, r->q_sim / r->q_hbp, r->tau_w,
           r->tau_w_sim, r->plug_sim, r->plug_ref, r->re_sim);
}

/* ---------------------------------------------------------------- closed forms */

static void test_power_law_tables(void **state)
{
    (void)state;
    /* pipe, u/U_mean (validation.md 1c) */
    static const double n[5] = { 0.3, 0.5, 0.7, 1.0, 1.5 };
    static const double r[8] = { 0.0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.9, 0.95 };
    static const double t[8][5] = {
        { 1.4615, 1.6667, 1.8235, 2.0000, 2.2000 }, { 1.4602, 1.6533, 1.7869, 1.9200, 2.0495 },
        { 1.4340, 1.5600, 1.6265, 1.6800, 1.7223 }, { 1.3018, 1.3067, 1.2961, 1.2800, 1.2610 },
        { 1.1500, 1.0950, 1.0567, 1.0200, 0.9859 }, { 0.9058, 0.8133, 0.7629, 0.7200, 0.6833 },
        { 0.5357, 0.4517, 0.4117, 0.3800, 0.3543 }, { 0.2913, 0.2377, 0.2136, 0.1950, 0.1803 } };
    for (int j = 0; j < 5; j++) {
        sl_flow_ref f = unit_ref(SL_FLOW_PIPE, SL_REF_POWER_LAW, n[j], 0.0);
        double U = sl_flow_ref_mean_velocity(&f);
        for (int i = 0; i < 8; i++) assert_digits(sl_flow_ref_velocity(&f, r[i]) / U, t[i][j], 4, "power-law pipe");
        assert_true(fabs(sl_flow_ref_velocity(&f, 0.0) / U - (3 * n[j] + 1) / (n[j] + 1)) < 1e-12);
        /* the same, n = 1, is the Newtonian parabola */
        if (n[j] == 1.0) {
            sl_flow_ref g = unit_ref(SL_FLOW_PIPE, SL_REF_NEWTONIAN, 1.0, 0.0);
            for (int i = 0; i < 8; i++)
                assert_true(fabs(sl_flow_ref_velocity(&g, r[i]) - 2.0 * (1 - r[i] * r[i]) / 4.0) < 1e-14);
            assert_true(fabs(sl_flow_ref_flow_rate(&g) - M_PI * 2.0 / 8.0) < 1e-14);
        }
    }
    /* channel, u/U_mean at y/h = 0, 0.2, 0.4, 0.6, 0.8, 0.9 */
    static const double y[6] = { 0.0, 0.2, 0.4, 0.6, 0.8, 0.9 };
    static const double c05[6] = { 1.3333, 1.3227, 1.2480, 1.0453, 0.6507, 0.3613 };
    static const double c15[6] = { 1.6000, 1.4906, 1.2526, 0.9171, 0.4969, 0.2577 };
    for (int j = 0; j < 2; j++) {
        sl_flow_ref f = unit_ref(SL_FLOW_CHANNEL, SL_REF_POWER_LAW, j ? 1.5 : 0.5, 0.0);
        double U = sl_flow_ref_mean_velocity(&f);
        for (int i = 0; i < 6; i++)
            assert_digits(sl_flow_ref_velocity(&f, y[i]) / U, j ? c15[i] : c05[i], 4, "power-law channel");
        assert_true(fabs(sl_flow_ref_velocity(&f, 0.0) / U - (2 * f.n + 1) / (f.n + 1)) < 1e-12);
        /* symmetric, and zero at and beyond the wall */
        assert_true(sl_flow_ref_velocity(&f, -0.3) == sl_flow_ref_velocity(&f, 0.3));
        assert_true(sl_flow_ref_velocity(&f, 1.0) == 0.0 && sl_flow_ref_velocity(&f, 1.2) == 0.0);
    }
}

static void test_bingham_tables(void **state)
{
    (void)state;
    /* u / (tau_w R / mu_p), pipe and channel alike */
    static const double phi[5] = { 0.0, 0.1, 0.2, 0.3, 0.5 };
    static const double r[5] = { 0.0, 0.4, 0.6, 0.8, 0.9 };
    static const double t[5][5] = {
        { 0.5000, 0.4050, 0.3200, 0.2450, 0.1250 }, { 0.4200, 0.3600, 0.3000, 0.2400, 0.1250 },
        { 0.3200, 0.2800, 0.2400, 0.2000, 0.1200 }, { 0.1800, 0.1600, 0.1400, 0.1200, 0.0800 },
        { 0.0950, 0.0850, 0.0750, 0.0650, 0.0450 } };
    static const double qp[5] = { 1.0, 0.8667, 0.7339, 0.6027, 0.3542 };
    static const double qc[5] = { 1.0, 0.8505, 0.7040, 0.5635, 0.3125 };
    for (int g = 0; g < 2; g++) {
        sl_flow_geometry geo = g ? SL_FLOW_CHANNEL : SL_FLOW_PIPE;
        sl_flow_ref N = unit_ref(geo, SL_REF_NEWTONIAN, 1.0, 0.0);
        double qn = sl_flow_ref_flow_rate(&N);
        for (int j = 0; j < 5; j++) {
            sl_flow_ref f = unit_ref(geo, SL_REF_BINGHAM, 1.0, phi[j]);
            assert_true(fabs(sl_flow_ref_wall_stress(&f) - 1.0) < 1e-15);
            assert_true(fabs(sl_flow_ref_plug(&f) - phi[j]) < 1e-15); /* r0/R = y0/h = phi */
            for (int i = 0; i < 5; i++) assert_digits(sl_flow_ref_velocity(&f, r[i]), t[i][j], 4, "Bingham");
            assert_digits(sl_flow_ref_flow_rate(&f) / qn, g ? qc[j] : qp[j], 4, "Bingham flow rate");
            /* Buckingham-Reiner and its channel analogue, exactly */
            double p = phi[j], exact = g ? 1 - 1.5 * p + 0.5 * p * p * p : 1 - 4 * p / 3 + p * p * p * p / 3;
            assert_true(fabs(sl_flow_ref_flow_rate(&f) / qn - exact) < 1e-13);
            /* the closed-form flow rate against the integral of the closed-form profile */
            double q_int = sl_flow_ref_bin_mean(&f, g ? -1.0 : 0.0, 1.0, 0) * (g ? 2.0 : M_PI);
            assert_true(fabs(q_int / sl_flow_ref_flow_rate(&f) - 1.0) < 1e-9);
        }
    }
    /* a plug wider than the duct: no flow */
    sl_flow_ref f = unit_ref(SL_FLOW_PIPE, SL_REF_BINGHAM, 1.0, 1.5);
    assert_true(sl_flow_ref_velocity(&f, 0.0) == 0.0 && sl_flow_ref_flow_rate(&f) == 0.0);
    assert_true(sl_flow_ref_plug(&f) == 1.0);
}

static void test_herschel_bulkley_table(void **state)
{
    (void)state;
    /* pipe, u / [(tau_w/K)^(1/n) R] at: plug, r/R = 0.5, 0.7, 0.9 */
    static const double n[4] = { 0.5, 0.5, 0.8, 1.0 }, phi[4] = { 0.2, 0.4, 0.3, 0.3 };
    static const double r[4] = { 0.0, 0.5, 0.7, 0.9 };
    static const double t[4][4] = { { 0.17067, 0.07200, 0.19920, 0.24500 },
                                    { 0.16167, 0.07167, 0.18731, 0.22500 },
                                    { 0.12900, 0.06300, 0.14265, 0.16500 },
                                    { 0.05633, 0.03033, 0.05838, 0.06500 } };
    for (int j = 0; j < 4; j++) {
        sl_flow_ref f = unit_ref(SL_FLOW_PIPE, SL_REF_HERSCHEL_BULKLEY, n[j], phi[j]);
        for (int i = 0; i < 4; i++) assert_digits(sl_flow_ref_velocity(&f, r[i]), t[i][j], 5, "HB pipe");
        /* the plug is flat */
        assert_true(sl_flow_ref_velocity(&f, 0.5 * phi[j]) == sl_flow_ref_velocity(&f, 0.0));
        /* the closed-form flow rate against the integral of the profile */
        double q_int = sl_flow_ref_bin_mean(&f, 0.0, 1.0, 0) * M_PI;
        assert_true(fabs(q_int / sl_flow_ref_flow_rate(&f) - 1.0) < 1e-9);
        assert_true(fabs(sl_flow_ref_mean_velocity(&f) * M_PI - sl_flow_ref_flow_rate(&f)) < 1e-15);
    }
    /* HB with n = 1 is Bingham, with tau_y = 0 the power law */
    sl_flow_ref a = unit_ref(SL_FLOW_CHANNEL, SL_REF_HERSCHEL_BULKLEY, 1.0, 0.3);
    sl_flow_ref b = unit_ref(SL_FLOW_CHANNEL, SL_REF_BINGHAM, 1.0, 0.3);
    sl_flow_ref c = unit_ref(SL_FLOW_CHANNEL, SL_REF_HERSCHEL_BULKLEY, 0.6, 0.0);
    sl_flow_ref d = unit_ref(SL_FLOW_CHANNEL, SL_REF_POWER_LAW, 0.6, 0.0);
    for (double s = 0.0; s <= 1.0; s += 0.05) {
        assert_true(fabs(sl_flow_ref_velocity(&a, s) - sl_flow_ref_velocity(&b, s)) < 1e-15);
        assert_true(fabs(sl_flow_ref_velocity(&c, s) - sl_flow_ref_velocity(&d, s)) < 1e-15);
    }
    /* no reference: NAN; the flow runs backwards for G < 0 */
    sl_flow_ref none = unit_ref(SL_FLOW_PIPE, SL_REF_NONE, 1.0, 0.0);
    assert_true(isnan(sl_flow_ref_velocity(&none, 0.1)) && isnan(sl_flow_ref_flow_rate(&none)));
    sl_flow_ref back = unit_ref(SL_FLOW_PIPE, SL_REF_HERSCHEL_BULKLEY, 0.5, 0.2);
    back.G = -back.G;
    assert_true(fabs(sl_flow_ref_velocity(&back, 0.5) + 0.16167) < 1e-5);
    assert_true(sl_flow_ref_plug(&back) > 0.0 && sl_flow_ref_wall_stress(&back) < 0.0);
}

/* ---------------------------------------------------------------- regularised model */

static void test_hbp_stress(void **state)
{
    (void)state;
    sl_flow_ref f = unit_ref(SL_FLOW_PIPE, SL_REF_HERSCHEL_BULKLEY, 0.5, 3.0);
    f.k = 2.0;
    f.m = 10.0;
    f.mu_max = 50.0;
    /* mu_eff at gdot -> 0 is finite: tau / gdot -> min(cap, ...) */
    assert_true(sl_hbp_stress(&f, 0.0) == 0.0);
    assert_true(fabs(sl_hbp_stress(&f, 1e-9) / 1e-9 - 50.0) < 1e-9);
    /* above the cap's reach: the HBP formula */
    double g = 4.0, want = 2.0 * sqrt(g) + 3.0 * (1.0 - exp(-10.0 * g));
    assert_true(fabs(sl_hbp_stress(&f, g) - want) < 1e-13);
    assert_true(sl_hbp_stress(&f, -g) == -sl_hbp_stress(&f, g));
    /* monotone, and the inverse inverts it */
    double prev = 0.0;
    for (double x = 1e-6; x < 1e4; x *= 1.3) {
        double t = sl_hbp_stress(&f, x);
        assert_true(t >= prev);
        prev = t;
        assert_true(fabs(sl_hbp_shear_rate(&f, t) / x - 1.0) < 1e-12);
    }
    assert_true(sl_hbp_shear_rate(&f, 0.0) == 0.0);
    /* without regularisation and cap the fluid holds tau_y at rest */
    f.m = 0.0;
    f.mu_max = INFINITY;
    assert_true(sl_hbp_shear_rate(&f, 2.9) == 0.0);
    assert_true(fabs(sl_hbp_shear_rate(&f, 5.0) - 1.0) < 1e-12); /* (5 - 3)/2 = 1 */
    /* Newtonian */
    sl_flow_ref N = unit_ref(SL_FLOW_CHANNEL, SL_REF_NEWTONIAN, 1.0, 0.0);
    N.k = 0.7;
    assert_true(fabs(sl_hbp_stress(&N, 3.0) - 2.1) < 1e-15);
}

static void test_hbp_limits(void **state)
{
    (void)state;
    /* tau_y = 0, n = 1: exactly the Newtonian parabola, both geometries */
    for (int g = 0; g < 2; g++) {
        sl_flow_ref f = unit_ref(g ? SL_FLOW_CHANNEL : SL_FLOW_PIPE, SL_REF_NEWTONIAN, 1.0, 0.0);
        f.half_width = 0.01;
        f.G = 1000.0 * 2e-2;
        f.k = 1e-3;
        f.m = 50.0; /* irrelevant without a yield stress */
        double umax = sl_flow_ref_velocity(&f, 0.0);
        for (double s = 0.0; s <= 0.01; s += 0.0005)
            assert_true(fabs(sl_flow_hbp_velocity(&f, s) - sl_flow_ref_velocity(&f, s)) < 1e-11 * umax);
        assert_true(fabs(sl_flow_hbp_flow_rate(&f) / sl_flow_ref_flow_rate(&f) - 1.0) < 1e-10);
        /* a power law as well */
        f.kind = SL_REF_POWER_LAW;
        f.n = 0.4;
        f.k = 0.5;
        umax = sl_flow_ref_velocity(&f, 0.0);
        for (double s = 0.0; s <= 0.01; s += 0.0005)
            assert_true(fabs(sl_flow_hbp_velocity(&f, s) - sl_flow_ref_velocity(&f, s)) < 1e-9 * umax);
        assert_true(fabs(sl_flow_hbp_flow_rate(&f) / sl_flow_ref_flow_rate(&f) - 1.0) < 1e-9);
    }
    /* HB: the regularised profile tends to the closed form as m grows */
    for (int g = 0; g < 2; g++) {
        sl_flow_ref f = unit_ref(g ? SL_FLOW_CHANNEL : SL_FLOW_PIPE, SL_REF_HERSCHEL_BULKLEY, 0.5, 3.0);
        f.half_width = 0.02;
        f.G = g ? 500.0 : 1000.0; /* tau_w = 10 Pa */
        double umax = sl_flow_ref_velocity(&f, 0.0), last = INFINITY;
        static const double m[4] = { 1e1, 1e2, 1e3, 1e4 };
        for (int k = 0; k < 4; k++) {
            f.m = m[k];
            double worst = 0.0;
            for (double s = 0.0; s <= 0.02 + 1e-12; s += 0.0005)
                worst = fmax(worst, fabs(sl_flow_hbp_velocity(&f, s) - sl_flow_ref_velocity(&f, s)));
            printf("# HB %s, m = %g s: max |u_hbp - u_HB| / u_max = %.3e\n", g ? "channel" : "pipe", m[k],
                   worst / umax);
            assert_true(worst < last);
            last = worst;
        }
        assert_true(last < 0.005 * umax);
        assert_true(fabs(sl_flow_hbp_flow_rate(&f) / sl_flow_ref_flow_rate(&f) - 1.0) < 0.005);
        /* a cap well above the viscosities that occur changes nothing; a low one slows the flow */
        f.mu_max = 1e6;
        double u1 = sl_flow_hbp_velocity(&f, 0.0);
        f.mu_max = INFINITY;
        assert_true(fabs(u1 / sl_flow_hbp_velocity(&f, 0.0) - 1.0) < 1e-6);
        /* a cap below mu_eff at every shear rate that occurs: Newtonian flow with mu = mu_max
         * (the cap lowers the stress, so the flow is faster) */
        f.mu_max = 0.05;
        sl_flow_ref N = f;
        N.kind = SL_REF_NEWTONIAN;
        N.k = 0.05;
        for (double s = 0.0; s <= 0.02; s += 0.001)
            assert_true(fabs(sl_flow_hbp_velocity(&f, s) - sl_flow_ref_velocity(&N, s)) <
                        1e-9 * sl_flow_ref_velocity(&N, 0.0));
        assert_true(sl_flow_hbp_velocity(&f, 0.0) > 2.0 * u1);
        /* a capped Bingham-like fluid where the cap dominates: Newtonian with mu_max */
        f.tau_y = 0.0;
        f.n = 1.0;
        f.k = 0.5;
        f.mu_max = 0.5;
        f.m = 0.0;
        f.kind = SL_REF_NEWTONIAN;
        assert_true(fabs(sl_flow_hbp_velocity(&f, 0.01) / sl_flow_ref_velocity(&f, 0.01) - 1.0) < 1e-10);
    }
}

static void test_from_scene(void **state)
{
    (void)state;
    sl_scene s;
    sl_flow_ref f;
    char err[ERRLEN];
    channel_scene(&s, 0.1, 0.5);
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    assert_int_equal(f.geometry, SL_FLOW_CHANNEL);
    assert_int_equal(f.kind, SL_REF_NEWTONIAN);
    assert_true(fabs(f.half_width - 0.2) < 1e-15 && fabs(f.centre[1] - 0.3) < 1e-15);
    assert_true(f.G == 1000.0 && f.k == 1.0 && f.n == 1.0 && f.tau_y == 0.0 && isinf(f.mu_max));
    pipe_scene(&s, 0.2, -0.1, 0.05);
    set_rheology(&s, 0.3, 0.6, 2.0, 100.0, 1e3);
    s.reference = SL_REF_HERSCHEL_BULKLEY;
    s.body_force[0] = 0.5;
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    assert_int_equal(f.geometry, SL_FLOW_PIPE);
    assert_true(f.half_width == 0.05 && f.centre[1] == 0.2 && f.centre[2] == -0.1);
    assert_true(f.G == 500.0 && f.k == 0.3 && f.n == 0.6 && f.tau_y == 2.0 && f.m == 100.0 && f.mu_max == 1e3);
    assert_true(fabs(sl_flow_ref_plug(&f) - 2.0 * 2.0 / 500.0) < 1e-15);
    /* exactly one duct */
    s.n_pieces = 2;
    s.pieces[1] = s.pieces[0];
    assert_int_not_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    assert_non_null(strstr(err, "exactly one channel or pipe"));
    s.pieces[1].kind = SL_PIECE_FLUID_BLOCK; /* other pieces are fine */
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    s.n_pieces = 1;
    s.pieces[0].kind = SL_PIECE_BOX;
    assert_int_not_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    /* a reference needs a driven flow */
    pipe_scene(&s, 0.0, 0.0, 0.05);
    s.body_force[0] = 0.0;
    assert_int_not_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    assert_non_null(strstr(err, "body_force"));
    s.reference = SL_REF_NONE;
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
}

/* ---------------------------------------------------------------- the analysis */

static void test_profile_channel_hbp(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_analyze"), run[1024], err[ERRLEN];
    snprintf(run, sizeof run, "%s/run", tmp);
    sl_scene s;
    sl_flow_ref f;
    channel_scene(&s, -0.005, 0.035); /* h = 0.02, y_c = 0.015 */
    s.body_force[0] = 0.5;            /* G = 500 Pa/m, tau_w = 10 Pa */
    set_rheology(&s, 1.0, 0.5, 3.0, 100.0, 1e4);
    s.reference = SL_REF_HERSCHEL_BULKLEY;
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    static const double times[4] = { 0.0, 0.2, 0.5, 1.0 };
    write_run(run, &f, sl_flow_hbp_velocity, 0.04 / 400, 1, times, 4);

    sl_profile_result r;
    sl_profile_options o = quiet_options();
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    print_result("HBP channel", &r);
    assert_int_equal(r.n_snapshots, 2); /* t = 0.5 and 1 (average_from 0.4) */
    assert_true(r.t_first == 0.5 && r.t_last == 1.0);
    assert_int_equal(r.n_bins, 40);
    assert_int_equal(r.empty_bins, 0);
    assert_int_equal(r.samples, 2 * 4 * 400);
    assert_true(r.l2_hbp < 1e-3 && r.linf_hbp < 2e-3);
    assert_true(r.l2_ref < 0.02); /* the regularisation itself, m = 100 s */
    assert_true(fabs(r.q_sim / r.q_hbp - 1.0) < 0.01);
    assert_true(fabs(r.plug_sim - r.plug_ref) < 2.0 * 0.02 / 40);
    assert_true(fabs(r.plug_sim_side[0] - r.plug_sim_side[1]) < 1e-9);
    assert_true(fabs(r.tau_w - 10.0) < 1e-12);
    assert_true(fabs(r.tau_w_sim / r.tau_w - 1.0) < 0.05);
    assert_true(fabs(r.re_sim - 6.0 * 1000.0 * r.u_mean_sim * r.u_mean_sim / 10.0) < 1e-9 * r.re_sim);
    /* the bins: symmetric, edges across the full width */
    assert_true(fabs(r.bins[0].lo + 0.02) < 1e-15 && fabs(r.bins[39].hi - 0.02) < 1e-15);
    assert_true(fabs(r.bins[0].u_ref - r.bins[39].u_ref) < 1e-12 * r.bins[20].u_ref);
    /* the CSV */
    char path[4096];
    snprintf(path, sizeof path, "%s/profile.csv", run);
    char *csv = tu_slurp(path);
    assert_non_null(csv);
    assert_true(!strncmp(csv, "position_m,position_over_halfwidth,u_sim_m_s,u_ref_m_s,u_hbp_m_s,samples\n", 73));
    int lines = 0;
    for (char *p = csv; *p; p++) lines += *p == '\n';
    assert_int_equal(lines, 41);
    double y, yh, us, ur, uh;
    unsigned long ns;
    assert_int_equal(sscanf(strchr(csv, '\n') + 1, "%lf,%lf,%lf,%lf,%lf,%lu", &y, &yh, &us, &ur, &uh, &ns), 6);
    assert_true(fabs(y - (0.015 - 0.02 + 0.0005 / 1.0)) < 1e-12 && fabs(yh + 0.975) < 1e-12);
    assert_int_equal(ns, 2 * 4 * 10);
    free(csv);
    snprintf(path, sizeof path, "%s/profile_summary.txt", run);
    char *sum = tu_slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "L2_rel   vs regularised:"));
    assert_non_null(strstr(sum, "plug half-width y0"));
    free(sum);
    assert_false(file_exists(run, "profile.png"));
    sl_profile_result_free(&r);

    /* the window and the bins from the options */
    o.from = 0.0;
    o.to = 0.6;
    o.bins = 20;
    o.force = 1;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    assert_int_equal(r.n_snapshots, 3);
    assert_int_equal(r.n_bins, 20);
    assert_true(fabs(r.q_sim / r.q_hbp - 1.0 / 3.0) < 0.01); /* two of three snapshots at rest */
    sl_profile_result_free(&r);
    tu_rm_rf(tmp);
    free(tmp);
}

/* bins narrower than the particle spacing: the empty ones (near the axis) are filled by
 * interpolation in Q, which without it would lose their share of the flow */
static void test_profile_empty_bins(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_analyze"), run[1024], err[ERRLEN];
    snprintf(run, sizeof run, "%s/run", tmp);
    sl_scene s;
    sl_flow_ref f;
    pipe_scene(&s, 0.03, 0.02, 0.01);
    s.body_force[0] = 1.0;
    s.reference = SL_REF_NEWTONIAN;
    s.nu = 1e-3;
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    static const double times[1] = { 1.0 };
    write_run(run, &f, sl_flow_ref_velocity, 0.01 / 10, 0, times, 1);   /* 20 across, 40 bins */
    sl_profile_result r;
    sl_profile_options o = quiet_options();
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    double q_filled_only = 0.0;
    for (int i = 0; i < r.n_bins; i++)
        if (r.bins[i].samples) q_filled_only += r.bins[i].u_sim * r.bins[i].area;
    printf("# %d of %d bins empty: Q/Q_ref %.4f (filled bins only: %.4f)\n", r.empty_bins,
           r.n_bins, r.q_sim / r.q_ref, q_filled_only / r.q_ref);
    assert_true(r.empty_bins > 0);
    assert_true(fabs(r.q_sim / r.q_ref - 1.0) < 0.02);
    assert_true(q_filled_only / r.q_ref < 0.98);
    sl_profile_result_free(&r);
    tu_rm_rf(tmp);
    free(tmp);
}

/* without analysis.reference a Newtonian channel is compared with its own closed form, and an
 * HBP channel with its regularised profile only */
static void test_profile_own_model(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_analyze"), run[1024], err[ERRLEN], path[4096];
    snprintf(run, sizeof run, "%s/run", tmp);
    sl_scene s;
    sl_flow_ref f;
    channel_scene(&s, 0.0, 0.01);
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    static const double times[2] = { 0.5, 1.0 };
    write_run(run, &f, sl_flow_ref_velocity, 0.01 / 50, 1, times, 2);
    sl_profile_result with, r;
    sl_profile_options o = quiet_options();
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &with, err, sizeof err), 0);
    assert_int_equal(with.own_model, 0);
    s.reference = SL_REF_NONE;
    o.force = 1;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    printf("# no analysis.reference, Newtonian: Q/Q_ref %.6f, L2 %.2e (with the reference set: "
           "%.6f, %.2e)\n", r.q_sim / r.q_ref, r.l2_ref, with.q_sim / with.q_ref, with.l2_ref);
    assert_int_equal(r.own_model, 1);
    assert_int_equal(r.ref.kind, SL_REF_NEWTONIAN);
    assert_true(isfinite(r.q_ref) && r.q_ref > 0.0);
    assert_true(r.q_ref == with.q_ref && r.l2_ref == with.l2_ref && r.linf_ref == with.linf_ref);
    sl_profile_result_free(&with);
    snprintf(path, sizeof path, "%s/profile_summary.txt", run);
    char *text = tu_slurp(path);
    assert_non_null(text);
    assert_non_null(strstr(text, "reference: newtonian (closed form), the fluid's own model "
                                 "(analysis.reference is not set)"));
    free(text);
    sl_profile_result_free(&r);

    /* no driving force: nothing to compare with */
    s.body_force[0] = 0.0;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    assert_int_equal(r.own_model, 0);
    assert_true(isnan(r.q_ref));
    sl_profile_result_free(&r);

    /* HBP: the closed-form column stays empty, the regularised one is filled */
    channel_scene(&s, 0.0, 0.01);
    set_rheology(&s, 1.0, 0.6, 2.0, 1000.0, 1e3);
    s.reference = SL_REF_NONE;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    assert_int_equal(r.own_model, 0);
    assert_true(isnan(r.q_ref));
    assert_true(isfinite(r.q_hbp) && r.q_hbp > 0.0);
    sl_profile_result_free(&r);
    tu_rm_rf(tmp);
    free(tmp);
}

static void test_profile_pipe(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_analyze"), run[1024], err[ERRLEN];
    snprintf(run, sizeof run, "%s/run", tmp);
    sl_scene s;
    sl_flow_ref f;
    pipe_scene(&s, 0.03, 0.02, 0.01);
    s.body_force[0] = 1.0; /* G = 1000 Pa/m, tau_w = 5 Pa */
    set_rheology(&s, 0.5, 0.7, 1.5, 1e3, 1e5);
    s.reference = SL_REF_HERSCHEL_BULKLEY;
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    static const double times[3] = { 0.5, 0.75, 1.0 };
    write_run(run, &f, sl_flow_ref_velocity, 0.01 / 160, 0, times, 3); /* float32 snapshots */

    sl_profile_result r;
    sl_profile_options o = quiet_options();
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    print_result("HB pipe", &r);
    assert_int_equal(r.n_snapshots, 3);
    assert_int_equal(r.empty_bins, 0);
    assert_true(r.l2_ref < 1e-3);
    assert_true(r.l2_hbp < 1e-3); /* m = 1000 s: close to the ideal model */
    assert_true(fabs(r.q_sim / r.q_ref - 1.0) < 0.01);
    assert_true(fabs(r.plug_ref - 2.0 * 1.5 / 1000.0) < 1e-15);
    assert_true(fabs(r.plug_sim - r.plug_ref) < 0.01 / 40);
    assert_true(fabs(r.tau_w_sim / r.tau_w - 1.0) < 0.05);
    assert_true(fabs(r.re_sim - 8.0 * 1000.0 * r.u_mean_sim * r.u_mean_sim / 5.0) < 1e-9 * r.re_sim);
    /* annuli: width R/40, the flow rate of the bin means is the closed form */
    double q = 0.0;
    for (int i = 0; i < r.n_bins; i++) {
        assert_true(fabs(r.bins[i].hi - r.bins[i].lo - 0.01 / 40) < 1e-15);
        q += r.bins[i].u_ref * r.bins[i].area;
    }
    assert_true(fabs(q / r.q_ref - 1.0) < 1e-9);
    sl_profile_result_free(&r);

    /* equal-area semi-annuli above and below */
    o.semi = 1;
    o.force = 1;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    print_result("HB pipe, semi", &r);
    assert_int_equal(r.n_bins, 40);
    assert_true(r.bins[0].side == SL_SIDE_UPPER && r.bins[39].side == SL_SIDE_LOWER);
    assert_true(fabs(r.bins[0].area - r.bins[19].area) < 1e-12 * r.bins[0].area);
    assert_true(fabs(r.bins[19].hi - 0.01) < 1e-15 && fabs(r.bins[20].lo) < 1e-15);
    size_t up = 0, lo = 0;
    for (int i = 0; i < 20; i++) { up += r.bins[i].samples; lo += r.bins[20 + i].samples; }
    assert_true(up > 0 && up == lo); /* the lattice is symmetric about the axis */
    assert_true(r.l2_ref < 1e-3);
    assert_true(fabs(r.q_sim / r.q_ref - 1.0) < 0.01);
    for (int side = 0; side < 2; side++)
        assert_true(fabs(r.plug_sim_side[side] - r.plug_ref) <
                    width_of_bin_at(&r, r.plug_ref, side ? SL_SIDE_LOWER : SL_SIDE_UPPER));
    assert_true(fabs(r.tau_w_sim / r.tau_w - 1.0) < 0.05);
    char path[4096];
    snprintf(path, sizeof path, "%s/profile.csv", run);
    char *csv = tu_slurp(path);
    assert_non_null(csv);
    assert_non_null(strstr(csv, "samples,side\n"));
    assert_non_null(strstr(csv, ",upper\n") && strstr(csv, ",lower\n"));
    free(csv);
    sl_profile_result_free(&r);
    tu_rm_rf(tmp);
    free(tmp);
}

static void test_profile_errors(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_analyze"), run[1024], err[ERRLEN], path[4096];
    sl_scene s;
    sl_flow_ref f;
    sl_profile_result r;
    sl_profile_options o = quiet_options();
    channel_scene(&s, 0.0, 0.01);
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);

    /* no run folder */
    snprintf(run, sizeof run, "%s/nope", tmp);
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, run));
    assert_non_null(strstr(err, "no such run folder"));
    assert_int_equal(sl_analyze_profile(run, &o, &r, err, sizeof err), 2);
    /* a folder with no snapshots */
    snprintf(run, sizeof run, "%s/empty", tmp);
    assert_int_equal(mkdir(run, 0755), 0);
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 1);
    assert_non_null(strstr(err, "no snapshots"));
    assert_int_equal(sl_analyze_profile(run, &o, &r, err, sizeof err), 2); /* no scene.yaml */
    assert_non_null(strstr(err, "scene.yaml"));

    /* no snapshot in the window */
    snprintf(run, sizeof run, "%s/run", tmp);
    static const double times[2] = { 0.5, 1.0 };
    write_run(run, &f, sl_flow_ref_velocity, 0.01 / 50, 1, times, 2);
    o.from = 1.5;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 1);
    assert_non_null(strstr(err, "no snapshot with 1.5 <= time"));
    assert_false(file_exists(run, "profile.csv"));
    o.from = 0.7;
    o.to = 0.6;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 2);
    o.from = o.to = NAN;
    /* options that do not fit the scene */
    o.semi = 1;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "--semi needs a pipe"));
    o.semi = 0;
    o.bins = 1;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 2);
    o.bins = 0;

    /* an earlier analysis is never overwritten without force */
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    sl_profile_result_free(&r);
    snprintf(path, sizeof path, "%s/profile.csv", run);
    spit(path, "earlier\n");
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, path));
    assert_non_null(strstr(err, "--force"));
    char *c = tu_slurp(path);
    assert_string_equal(c, "earlier\n");
    free(c);
    o.force = 1;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    sl_profile_result_free(&r);
    c = tu_slurp(path);
    assert_true(!strncmp(c, "position_m,", 11));
    free(c);

    /* a stale snapshot of an earlier, longer run (not in sluice.xdmf) is not used */
    char stale[4096], src[4096];
    snprintf(src, sizeof src, "%s/snap_00001.h5", run);
    snprintf(stale, sizeof stale, "%s/snap_00002.h5", run);
    assert_int_equal(sl_output_copy_file(src, stale, err, sizeof err), 0);
    o.from = 0.0;
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 0);
    assert_int_equal(r.n_snapshots, 2);
    sl_profile_result_free(&r);
    /* an unreadable snapshot */
    snprintf(path, sizeof path, "%s/snap_00001.h5", run);
    spit(path, "not hdf5");
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 1);
    assert_non_null(strstr(err, path));

    /* the command line */
    char *bad1[] = { "analyze", "profile", run, "--bins", "x", NULL };
    char *bad2[] = { "analyze", "profile", "--frobnicate", run, NULL };
    char *bad3[] = { "analyze", "profile", NULL };
    char *bad4[] = { "analyze", "histogram", run, NULL };
    char *bad5[] = { "analyze", "profile", "--from", NULL };
    assert_int_equal(sl_analyze_main(5, bad1), 2);
    assert_int_equal(sl_analyze_main(4, bad2), 2);
    assert_int_equal(sl_analyze_main(2, bad3), 2);
    assert_int_equal(sl_analyze_main(3, bad4), 2);
    assert_int_equal(sl_analyze_main(3, bad5), 2);
    snprintf(path, sizeof path, "%s/nope", tmp);
    char *miss[] = { "analyze", "profile", path, NULL };
    assert_int_equal(sl_analyze_main(3, miss), 2);
    tu_rm_rf(tmp);
    free(tmp);
}

/* RUN/scene.yaml (with the new keys) and RUN/overrides.txt, through the scene loader */
static void test_profile_scene_file(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_analyze"), run[1024], err[ERRLEN], path[4096];
    snprintf(run, sizeof run, "%s/run", tmp);
    static const char *scene =
        "name: hb_pipe\n"
        "dimensions: 3\n"
        "domain: {min: [0.0, -0.012, -0.012], max: [0.004, 0.012, 0.012], periodic: [true, false, false]}\n"
        "fluid:\n"
        "  density: 1000.0\n"
        "  sound_speed: 1.0\n"
        "  rheology: {consistency: 0.5, flow_index: 0.7, yield_stress: 1.5, papanastasiou: 1000.0,\n"
        "             max_viscosity: 100000.0}\n"
        "forces: {gravity: [0.0, 0.0, 0.0], body_force: [1.0, 0.0, 0.0]}\n"
        "numerics: {dp: 0.0005, h_over_dp: 1.3, walls: mdbc}\n"
        "run: {end_time: 1.0, output_interval: 0.25}\n"
        "analysis: {reference: herschel_bulkley, average_from: 0.0, bins: 40}\n"
        "geometry:\n"
        "  - pipe: {centre: [0.0, 0.0], diameter: 0.02, layers: 3, fill: true}\n";
    sl_scene s;
    sl_flow_ref f;
    pipe_scene(&s, 0.0, 0.0, 0.01);
    s.body_force[0] = 1.0;
    set_rheology(&s, 0.5, 0.7, 1.5, 1e3, 1e5);
    s.reference = SL_REF_HERSCHEL_BULKLEY;
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    static const double times[2] = { 0.5, 1.0 };
    write_run(run, &f, sl_flow_ref_velocity, 0.01 / 80, 0, times, 2);
    snprintf(path, sizeof path, "%s/scene.yaml", run);
    spit(path, scene);
    snprintf(path, sizeof path, "%s/overrides.txt", run);
    spit(path, "# overrides of the run\n\nanalysis.bins=20\r\n  analysis.average_from=0.6  \n");

    sl_profile_result r;
    sl_profile_options o = quiet_options();
    int rc = sl_analyze_profile(run, &o, &r, err, sizeof err);
    if (rc != 0) printf("# %s\n", err);
    assert_int_equal(rc, 0);
    assert_int_equal(r.ref.kind, SL_REF_HERSCHEL_BULKLEY);
    assert_int_equal(r.ref.geometry, SL_FLOW_PIPE);
    assert_int_equal(r.n_bins, 20);      /* from overrides.txt */
    assert_int_equal(r.n_snapshots, 1);  /* average_from 0.6 from overrides.txt */
    assert_true(r.l2_ref < 1e-3);
    sl_profile_result_free(&r);

    /* a broken override is a scene error */
    spit(path, "analysis.bins\n");
    o.force = 1;
    assert_int_equal(sl_analyze_profile(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "overrides.txt:1"));
    spit(path, "analysis.bins=1\n");
    assert_int_equal(sl_analyze_profile(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "analysis.bins"));
    tu_rm_rf(tmp);
    free(tmp);
}

static int have_matplotlib(void)
{
    return access("/usr/bin/python3", X_OK) == 0 &&
           system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

static void test_profile_plot(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_analyze"), run[1024], err[ERRLEN];
    snprintf(run, sizeof run, "%s/run", tmp);
    sl_scene s;
    sl_flow_ref f;
    sl_profile_result r;
    sl_profile_options o = quiet_options();
    channel_scene(&s, 0.0, 0.01);
    assert_int_equal(sl_flow_ref_from_scene(&s, &f, err, sizeof err), 0);
    static const double times[1] = { 1.0 };
    write_run(run, &f, sl_flow_ref_velocity, 0.01 / 50, 1, times, 1);
    o.no_plot = 0;

    /* a plot that fails: the reason is given, the CSV stays, the status is 1 */
    setenv("SLUICE_PYTHON", "/bin/false", 1);
    assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 1);
    unsetenv("SLUICE_PYTHON");
    assert_non_null(strstr(err, "plot failed"));
    assert_non_null(strstr(err, "profile.png"));
    assert_true(file_exists(run, "profile.csv"));
    assert_false(file_exists(run, "profile.png"));
    sl_profile_result_free(&r);

    if (!have_matplotlib()) {
        printf("# /usr/bin/python3 without matplotlib: the PNG is not checked\n");
    } else {
        o.force = 1;
        int rc = sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err);
        if (rc) printf("# %s\n", err);
        assert_int_equal(rc, 0);
        assert_true(file_exists(run, "profile.png"));
        assert_false(file_exists(run, ".profile.png.tmp"));
        sl_profile_result_free(&r);
        /* profile.png alone also blocks a new analysis */
        char path[4096];
        snprintf(path, sizeof path, "%s/profile.csv", run);
        unlink(path);
        snprintf(path, sizeof path, "%s/profile_summary.txt", run);
        unlink(path);
        o.force = 0;
        assert_int_equal(sl_analyze_profile_scene(run, &s, &o, &r, err, sizeof err), 2);
        assert_non_null(strstr(err, "profile.png"));
    }
    tu_rm_rf(tmp);
    free(tmp);
}

/* ---------------------------------------------------------------- analyze trajectory */

/* the synthetic run: a channel 0 <= y <= 0.01 m (R = 0.005 m, y_c = 0.005 m, D = 0.01 m),
 * Newtonian, G = rho0 f = 1000 Pa/m, mu = 1 Pa s, and two bodies approaching r/R = +-0.3
 * exponentially: r/R(t) = eq + (r0 - eq) exp(-t / tau), rows every 0.01 s for 0 <= t <= 1 s */
#define TJ_R 0.005
#define TJ_YC 0.005
#define TJ_G 1000.0
#define TJ_MU 1.0
#define TJ_ROWS 101

typedef struct tj_body { double r0, eq, tau, x0, U, slip, spin; } tj_body;
static const tj_body tj_bodies[2] = {
    { 0.1, 0.3, 0.05, 0.005, 0.04, -0.002, 0.8 },
    { -0.5, -0.3, 0.08, 0.015, 0.03, 0.001, 1.2 },
};

static const char *tj_scene_text(int solids)
{
    static char buf[2048];
    snprintf(buf, sizeof buf,
             "name: traj\n"
             "dimensions: 2\n"
             "domain: {min: [0.0, -0.002], max: [0.02, 0.012], periodic: [true, false]}\n"
             "fluid: {density: 1000.0, viscosity: 1.0e-3, sound_speed: 1.0}\n"
             "forces: {gravity: [0.0, 0.0], body_force: [1.0, 0.0]}\n"
             "numerics: {dp: 0.0005}\n"
             "run: {end_time: 1.0, output_interval: 0.1, body_interval: 0.01}\n"
             "analysis: {reference: newtonian}\n"
             "geometry:\n"
             "  - channel: {y_min: 0.0, y_max: 0.01, layers: 3, fill: true}\n"
             "%s",
             solids ? "solids:\n"
                      "  - {shape: circle, centre: [0.005, 0.0055], diameter: 0.002, density: 1000.0}\n"
                      "  - {shape: circle, centre: [0.015, 0.0025], diameter: 0.002, density: 1000.0}\n"
                    : "");
    return buf;
}

static double tj_u(double s) { return TJ_G * (TJ_R * TJ_R - s * s) / (2.0 * TJ_MU); }

static double tj_rr(const tj_body *b, double t) { return b->eq + (b->r0 - b->eq) * exp(-t / b->tau); }

/* RUN/scene.yaml and RUN/bodies.csv of the synthetic run */
static void tj_write_run(const char *run, int solids)
{
    char path[4096];
    mkdir(run, 0755);
    snprintf(path, sizeof path, "%s/scene.yaml", run);
    spit(path, tj_scene_text(solids));
    snprintf(path, sizeof path, "%s/bodies.csv", run);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs("t_s,step,body,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,q0,q1,q2,q3,"
          "fx_N,fy_N,fz_N,tx_N_m,ty_N_m,tz_N_m\n", f);
    for (int i = 0; i < TJ_ROWS; i++) {
        double t = i / 100.0;
        for (int k = 0; k < 2; k++) {
            const tj_body *b = &tj_bodies[k];
            double rr = tj_rr(b, t), s = fabs(rr) * TJ_R;
            double vy = -(b->r0 - b->eq) / b->tau * exp(-t / b->tau) * TJ_R;
            double half = 0.5 * TJ_G * s / TJ_MU * (rr > 0 ? 1.0 : -1.0); /* -du/dy / 2 */
            double th = 0.3 * t;
            fprintf(f, "%.17g,%d,%d,%.17g,%.17g,0,%.17g,%.17g,0,0,0,%.17g,%.17g,0,0,%.17g,0,0,0,0,0,0\n", t,
                    10 * i, k, b->x0 + b->U * t, TJ_YC + rr * TJ_R, tj_u(s) + b->slip, vy, b->spin * half,
                    cos(0.5 * th), sin(0.5 * th));
        }
    }
    fclose(f);
}

static sl_trajectory_options tj_quiet(void)
{
    sl_trajectory_options o = { NAN, 0.0, 0, 1, 1 };
    return o;
}

/* field i (0-based) of CSV line `line` (0 = the header) of text */
static double csv_field(const char *text, int line, int field)
{
    const char *p = text;
    for (int l = 0; l < line && p; l++) {
        p = strchr(p, '\n');
        if (p) p++;
    }
    assert_non_null(p);
    for (int i = 0; i < field; i++) {
        p = strchr(p, ',');
        assert_non_null(p);
        p++;
    }
    return strtod(p, NULL);
}

static void test_trajectory_channel(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_traj"), run[1024], err[ERRLEN], path[4096];
    snprintf(run, sizeof run, "%s/run", tmp);
    tj_write_run(run, 1);
    sl_trajectory_options o = tj_quiet();
    sl_trajectory_result r;
    int rc = sl_analyze_trajectory(run, &o, &r, err, sizeof err);
    if (rc) printf("# %s\n", err);
    assert_int_equal(rc, 0);
    assert_true(r.radial);
    assert_int_equal(r.ref.geometry, SL_FLOW_CHANNEL);
    assert_int_equal(r.regularised, 0);
    assert_int_equal(r.rows, 2 * TJ_ROWS);
    assert_int_equal(r.n_bodies, 2);
    assert_true(r.t_first == 0.0 && r.t_last == 1.0);
    assert_true(fabs(r.from - 0.75) < 1e-15 && !r.from_given); /* the last 25 % */
    assert_true(r.band == SL_TRAJECTORY_BAND);
    for (int k = 0; k < 2; k++) {
        const tj_body *b = &tj_bodies[k];
        const sl_trajectory_body *B = &r.bodies[k];
        /* settling designed: |r/R - eq| = |r0 - eq| exp(-t/tau) reaches the band at t* */
        double t_star = b->tau * log(fabs(b->r0 - b->eq) / SL_TRAJECTORY_BAND);
        printf("# body %d: r/R %.4f -> %.6f, eq %.7f (std %.2e, %zu rows), settled %.3f s (designed %.4f s), "
               "x/D %.3f, slip %.6f, spin %.6f\n", k, B->r_first, B->r_last, B->r_eq, B->r_std, B->window_rows,
               B->t_settle, t_star, B->xd_settle, B->slip, B->spin);
        assert_int_equal(B->body, k);
        assert_int_equal(B->rows, TJ_ROWS);
        assert_int_equal(B->window_rows, 26);
        assert_true(fabs(B->r_first - b->r0) < 1e-12);
        assert_true(fabs(B->r_eq - b->eq) < 1e-3);
        assert_true(B->r_std < 1e-3);
        assert_true(B->t_settle >= t_star && B->t_settle - t_star <= 0.01 + 1e-12);
        assert_true(fabs(B->xd_settle - b->U * B->t_settle / (2.0 * TJ_R)) < 1e-12);
        assert_true(fabs(B->xd_last - b->U / (2.0 * TJ_R)) < 1e-12);
        assert_true(fabs(B->slip - b->slip) < 1e-12);
        assert_true(fabs(B->spin - b->spin) < 1e-9);
    }
    assert_int_equal(r.eq_bodies, 2);
    assert_true(fabs(r.eq_abs_mean - 0.3) < 1e-3);
    assert_true(r.eq_spread < 1e-3);
    assert_true(fabs(r.eq_spread_dp - r.eq_spread * TJ_R / 0.0005) < 1e-12);
    sl_trajectory_result_free(&r);

    /* the CSV: one row per body per time, in the order of bodies.csv */
    snprintf(path, sizeof path, "%s/trajectory.csv", run);
    char *csv = tu_slurp(path);
    assert_non_null(csv);
    static const char *traj_header = "t_s,body,x_m,y_m,z_m,x_over_D,r_over_R,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,"
                                     "wy_rad_s,wz_rad_s,q0,q1,q2,q3,u_fluid_m_s,slip_m_s,spin_ratio\n";
    assert_true(!strncmp(csv, traj_header, strlen(traj_header)));
    int lines = 0;
    for (char *p = csv; *p; p++) lines += *p == '\n';
    assert_int_equal(lines, 1 + 2 * TJ_ROWS);
    static const int at[3] = { 0, 5, 50 }; /* t = 0, 0.05, 0.5 */
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 2; k++) {
            const tj_body *b = &tj_bodies[k];
            int line = 1 + 2 * at[j] + k;
            double t = at[j] / 100.0, rr = tj_rr(b, t), u = tj_u(fabs(rr) * TJ_R);
            assert_true(fabs(csv_field(csv, line, 0) - t) < 1e-12);
            assert_int_equal((int)csv_field(csv, line, 1), k);
            assert_true(fabs(csv_field(csv, line, 5) - b->U * t / (2.0 * TJ_R)) < 1e-7);
            assert_true(fabs(csv_field(csv, line, 6) - rr) < 1e-7);
            assert_true(fabs(csv_field(csv, line, 17) - u) < 1e-8 * u); /* %.9g */
            assert_true(fabs(csv_field(csv, line, 18) - b->slip) < 1e-9);
            assert_true(fabs(csv_field(csv, line, 19) - b->spin) < 1e-7);
        }
    free(csv);
    snprintf(path, sizeof path, "%s/trajectory_summary.txt", run);
    char *sum = tu_slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "geometry: channel, half-width R = 0.005 m (D = 0.01 m)"));
    assert_non_null(strstr(sum, "undisturbed fluid: the newtonian closed form"));
    assert_non_null(strstr(sum, "window: t >= 0.75 s (the last 25 % of the record)"));
    assert_non_null(strstr(sum, "body 0: r/R initial 0.1, "));
    assert_non_null(strstr(sum, "settled at t = 0.12 s (x/D = 0.48)"));
    assert_non_null(strstr(sum, "body 1: r/R initial -0.5, "));
    assert_non_null(strstr(sum, "settled at t = 0.19 s"));
    assert_non_null(strstr(sum, "under one particle spacing"));
    assert_non_null(strstr(sum, "Segre & Silberberg"));
    assert_non_null(strstr(sum, "r/R ~ 0.6"));
    free(sum);
    assert_false(file_exists(run, "trajectory.png"));

    /* a band too narrow for the tail, and a window from the options */
    o.force = 1;
    o.band = 1e-9;
    o.from = 0.5;
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 0);
    assert_true(r.from_given && r.from == 0.5);
    assert_int_equal(r.bodies[0].window_rows, 51);
    assert_true(isnan(r.bodies[0].t_settle) && isnan(r.bodies[1].t_settle));
    sl_trajectory_result_free(&r);
    sum = tu_slurp(path);
    assert_non_null(strstr(sum, "not settled"));
    assert_non_null(strstr(sum, "window: t >= 0.5 s (--from)"));
    free(sum);

    /* the command line */
    char *ok[] = { "analyze", "trajectory", run, "--from", "0.6", "--band", "0.05", "--force", "--no-plot",
                   "--quiet", NULL };
    assert_int_equal(sl_analyze_main(10, ok), 0);
    tu_rm_rf(tmp);
    free(tmp);
}

/* a pipe (r/R unsigned, spin about e_theta) and a scene without a channel or pipe (positions only),
 * on scenes filled in C */
static void test_trajectory_pipe_and_no_duct(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_traj"), run[1024], err[ERRLEN], path[4096];
    snprintf(run, sizeof run, "%s/run", tmp);
    assert_int_equal(mkdir(run, 0755), 0);
    sl_scene *s = malloc(sizeof(*s));
    assert_non_null(s);
    pipe_scene(s, 0.0, 0.0, 0.01); /* R = 0.01, G = 1000 Pa/m, mu = 1 Pa s */
    s->n_solids = 1;
    /* r = 0.005 (r/R 0.5) with e_r = (0, 0.6, -0.8), e_theta = (0, 0.8, 0.6); half the vorticity
     * -du/dr / 2 = G r / (4 mu) = 1.25 1/s; the spin 0.7 of it about e_theta plus 3 rad/s about e_r
     * (not counted); then a row on the axis, where the shear vanishes */
    double u = 1000.0 * (1e-4 - 0.25e-4) / 4.0, h = 1.25;
    char body[2048];
    snprintf(body, sizeof body,
             "t_s,step,body,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,q0,q1,q2,q3,"
             "fx_N,fy_N,fz_N,tx_N_m,ty_N_m,tz_N_m\n"
             "0,0,0,0.001,0.003,-0.004,%.17g,0,0,0.1,%.17g,%.17g,1,0,0,0,0,0,0,0,0,0\r\n"
             "\n"
             "1,10,0,0.041,0,0,0.02,0,0,0,0,5,1,0,0,0,nan,0,0,0,0,0\n",
             u + 0.003, 0.7 * h * 0.8 + 3.0 * 0.6, 0.7 * h * 0.6 - 3.0 * 0.8);
    snprintf(path, sizeof path, "%s/bodies.csv", run);
    spit(path, body);
    sl_trajectory_options o = tj_quiet();
    sl_trajectory_result r;
    int rc = sl_analyze_trajectory_scene(run, s, &o, &r, err, sizeof err);
    if (rc) printf("# %s\n", err);
    assert_int_equal(rc, 0);
    assert_int_equal(r.ref.geometry, SL_FLOW_PIPE);
    assert_int_equal(r.n_bodies, 1);
    assert_true(fabs(r.bodies[0].r_first - 0.5) < 1e-12 && r.bodies[0].r_last == 0.0);
    assert_true(fabs(r.bodies[0].xd_last - 0.04 / 0.02) < 1e-12);
    assert_true(isnan(r.bodies[0].spin)); /* the window (t >= 0.75) has only the axis row */
    sl_trajectory_result_free(&r);
    snprintf(path, sizeof path, "%s/trajectory.csv", run);
    char *csv = tu_slurp(path);
    assert_true(fabs(csv_field(csv, 1, 6) - 0.5) < 1e-12);
    assert_true(fabs(csv_field(csv, 1, 17) - u) < 1e-12);
    assert_true(fabs(csv_field(csv, 1, 18) - 0.003) < 1e-12);
    assert_true(fabs(csv_field(csv, 1, 19) - 0.7) < 1e-9);
    assert_non_null(strstr(csv, ",nan\n")); /* the spin ratio on the axis */
    free(csv);

    /* the steady profile of the fluid's own model when analysis.reference is none */
    s->reference = SL_REF_NONE;
    set_rheology(s, 1.0, 1.0, 0.0, 0.0, 0.0); /* HBP reduced to Newtonian mu = 1: the same numbers */
    o.force = 1;
    assert_int_equal(sl_analyze_trajectory_scene(run, s, &o, &r, err, sizeof err), 0);
    assert_int_equal(r.regularised, 1);
    sl_trajectory_result_free(&r);
    csv = tu_slurp(path);
    assert_true(fabs(csv_field(csv, 1, 17) - u) < 1e-9 * u);
    assert_true(fabs(csv_field(csv, 1, 19) - 0.7) < 1e-6);
    free(csv);
    snprintf(path, sizeof path, "%s/trajectory_summary.txt", run);
    char *sum = tu_slurp(path);
    assert_non_null(strstr(sum, "analysis.reference is none: slip and spin ratio are against the steady laminar profile"));
    free(sum);

    /* no channel or pipe: positions and velocities only */
    s->pieces[0].kind = SL_PIECE_BOX;
    assert_int_equal(sl_analyze_trajectory_scene(run, s, &o, &r, err, sizeof err), 0);
    assert_false(r.radial);
    assert_true(isnan(r.bodies[0].r_eq) && isnan(r.eq_abs_mean));
    assert_true(r.bodies[0].x_last[0] == 0.041 && r.bodies[0].v_mean[0] == 0.02);
    sl_trajectory_result_free(&r);
    sum = tu_slurp(path);
    assert_non_null(strstr(sum, "r/R, x/D, slip and spin ratio need exactly one"));
    assert_null(strstr(sum, "Segre"));
    free(sum);
    snprintf(path, sizeof path, "%s/trajectory.csv", run);
    csv = tu_slurp(path);
    assert_true(isnan(csv_field(csv, 1, 6)));
    free(csv);
    free(s);
    tu_rm_rf(tmp);
    free(tmp);
}

static void test_trajectory_refusals(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_traj"), run[1024], err[ERRLEN], path[4096], bodies[4096];
    snprintf(run, sizeof run, "%s/run", tmp);
    sl_trajectory_options o = tj_quiet();
    sl_trajectory_result r;
    static const char *header = "t_s,step,body,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,"
                                "q0,q1,q2,q3,fx_N,fy_N,fz_N,tx_N_m,ty_N_m,tz_N_m\n";
    static const char *good = "0,0,0,0.005,0.0055,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n";
    char text[4096];

    /* no run folder, no scene copy */
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "no such run folder"));
    assert_int_equal(mkdir(run, 0755), 0);
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "scene.yaml"));

    /* a scene without solids */
    snprintf(path, sizeof path, "%s/scene.yaml", run);
    spit(path, tj_scene_text(0));
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "scene.yaml: the scene has no solids"));

    /* bodies.csv missing, empty, with a wrong header, with malformed rows */
    spit(path, tj_scene_text(1));
    snprintf(bodies, sizeof bodies, "%s/bodies.csv", run);
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, bodies));
    assert_non_null(strstr(err, "missing"));
    spit(bodies, "");
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "bodies.csv:1: wrong header"));
    spit(bodies, "t_s,step,body,x_m,y_m,z_m\n0,0,0,0,0,0\n");
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, "bodies.csv:1: wrong header: expected 't_s,step,body,x_m,"));
    struct { const char *row; const char *msg; } bad[] = {
        { "0.01,1,0,abc,0.0055,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n", "bodies.csv:4: malformed row: x_m = 'abc' is not a number" },
        { "0.01,1,0,0.005,0.0055,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0\n", "bodies.csv:4: malformed row: 21 fields, expected 22" },
        { "0.01,1,0,0.005,nan,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n", "bodies.csv:4: malformed row: y_m = 'nan' is not finite" },
        { "0.01,1,-1,0.005,0.0055,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n", "bodies.csv:4: malformed row: body = -1" },
        { "0.01,1.5,0,0.005,0.0055,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n", "bodies.csv:4: malformed row: step = 1.5" },
        { "0,1,0,0.005,0.0055,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n", "bodies.csv:4: malformed row: body 0 at t = 0 s is not after" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        /* line 2: a good row of body 0, line 3: body 1, line 4: the bad row */
        snprintf(text, sizeof text, "%s%s0,0,1,0.015,0.0025,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n%s", header, good,
                 bad[i].row);
        spit(bodies, text);
        assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
        if (!strstr(err, bad[i].msg)) printf("# got '%s', expected '%s'\n", err, bad[i].msg);
        assert_non_null(strstr(err, bad[i].msg));
        assert_false(file_exists(run, "trajectory.csv"));
    }
    /* a header and no rows; a window past the end */
    spit(bodies, header);
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 1);
    assert_non_null(strstr(err, "no rows"));
    snprintf(text, sizeof text, "%s%s", header, good);
    spit(bodies, text);
    o.from = 5.0;
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 1);
    assert_non_null(strstr(err, "no row with t >= 5 s"));
    o.from = NAN;

    /* an earlier analysis is never overwritten without force */
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 0);
    sl_trajectory_result_free(&r);
    snprintf(path, sizeof path, "%s/trajectory.csv", run);
    spit(path, "earlier\n");
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, path));
    assert_non_null(strstr(err, "exists (an earlier analysis; use --force to overwrite)"));
    char *c = tu_slurp(path);
    assert_string_equal(c, "earlier\n");
    free(c);
    unlink(path);
    snprintf(path, sizeof path, "%s/trajectory_summary.txt", run);
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
    assert_non_null(strstr(err, path));
    o.force = 1;
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 0);
    sl_trajectory_result_free(&r);
    c = tu_slurp(path);
    assert_true(!strncmp(c, "sluice analyze trajectory ", 26));
    free(c);

    /* the command line */
    char *bad1[] = { "analyze", "trajectory", run, "--band", "0", NULL };
    char *bad2[] = { "analyze", "trajectory", run, "--bins", "4", NULL };
    char *bad3[] = { "analyze", "trajectory", NULL };
    char *bad4[] = { "analyze", "trajectory", run, "--from", NULL };
    char *bad5[] = { "analyze", "trajectory", run, "--from", "inf", NULL };
    char *bad6[] = { "analyze", "trajectory", run, run, NULL };
    char *bad7[] = { "analyze", "trajectory", run, "--quiet", "--no-plot", NULL }; /* exists, no --force */
    assert_int_equal(sl_analyze_main(5, bad1), 2);
    assert_int_equal(sl_analyze_main(5, bad2), 2);
    assert_int_equal(sl_analyze_main(2, bad3), 2);
    assert_int_equal(sl_analyze_main(4, bad4), 2);
    assert_int_equal(sl_analyze_main(5, bad5), 2);
    assert_int_equal(sl_analyze_main(4, bad6), 2);
    assert_int_equal(sl_analyze_main(5, bad7), 2);
    tu_rm_rf(tmp);
    free(tmp);
}

static void test_trajectory_plot(void **state)
{
    (void)state;
    char *tmp = tu_make_tmpdir("sluice_test_traj"), run[1024], err[ERRLEN];
    snprintf(run, sizeof run, "%s/run", tmp);
    tj_write_run(run, 1);
    sl_trajectory_options o = tj_quiet();
    sl_trajectory_result r;
    o.no_plot = 0;
    /* a plot that fails: the reason is given, the CSV and the summary stay, the status is 1 */
    setenv("SLUICE_PYTHON", "/bin/false", 1);
    assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 1);
    unsetenv("SLUICE_PYTHON");
    sl_trajectory_result_free(&r);
    assert_non_null(strstr(err, "plot failed"));
    assert_non_null(strstr(err, "trajectory.png"));
    assert_true(file_exists(run, "trajectory.csv") && file_exists(run, "trajectory_summary.txt"));
    assert_false(file_exists(run, "trajectory.png"));
    if (!have_matplotlib()) {
        printf("# /usr/bin/python3 without matplotlib: the PNG is not checked\n");
    } else {
        o.force = 1;
        int rc = sl_analyze_trajectory(run, &o, &r, err, sizeof err);
        if (rc) printf("# %s\n", err);
        assert_int_equal(rc, 0);
        sl_trajectory_result_free(&r);
        assert_true(file_exists(run, "trajectory.png"));
        assert_false(file_exists(run, ".trajectory.png.tmp"));
        /* trajectory.png alone blocks a new analysis, unless --no-plot */
        char path[4096];
        snprintf(path, sizeof path, "%s/trajectory.csv", run);
        unlink(path);
        snprintf(path, sizeof path, "%s/trajectory_summary.txt", run);
        unlink(path);
        o.force = 0;
        assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 2);
        assert_non_null(strstr(err, "trajectory.png"));
        o.no_plot = 1;
        assert_int_equal(sl_analyze_trajectory(run, &o, &r, err, sizeof err), 0);
        sl_trajectory_result_free(&r);
    }
    tu_rm_rf(tmp);
    free(tmp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_power_law_tables),
        cmocka_unit_test(test_bingham_tables),
        cmocka_unit_test(test_herschel_bulkley_table),
        cmocka_unit_test(test_hbp_stress),
        cmocka_unit_test(test_hbp_limits),
        cmocka_unit_test(test_from_scene),
        cmocka_unit_test(test_profile_channel_hbp),
        cmocka_unit_test(test_profile_own_model),
        cmocka_unit_test(test_profile_pipe),
        cmocka_unit_test(test_profile_empty_bins),
        cmocka_unit_test(test_profile_errors),
        cmocka_unit_test(test_profile_scene_file),
        cmocka_unit_test(test_profile_plot),
        cmocka_unit_test(test_trajectory_channel),
        cmocka_unit_test(test_trajectory_pipe_and_no_duct),
        cmocka_unit_test(test_trajectory_refusals),
        cmocka_unit_test(test_trajectory_plot),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
