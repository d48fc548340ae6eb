/* test_validation.c: error norms against analytic solutions (shared/reference/validation.md).
 *  - 2D Poiseuille start-up against the Morris, Fox & Zhu (1997) series at tau = 0.1 and 0.5,
 *    at three resolutions (error must fall with dp); the same error with a Verlet list;
 *  - hydrostatic tank: pressure against rho0 g depth, and spurious velocities over a long run;
 *  - 2D dam break: the shipped scene runs to its end time without a health-check failure;
 *  - the Re-350 channel of the migration study holds its flow rate with particle shifting. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include "test_util.h"
#include "test_run.h"
#include "sluice/analytic.h"
#include "sluice/sim.h"

/* loads SL_TEST_SOURCE_DIR/rel_path (cases/..., tests/scenes/...) with overrides */
static void load_scene(const char *rel_path, const char *const *ov, int nov, sl_scene *sc)
{
    char path[1024], err[2048];
    snprintf(path, sizeof(path), "%s/%s", SL_TEST_SOURCE_DIR, rel_path);
    if (sl_scene_load(path, ov, nov, sc, err, sizeof(err)) != 0) fail_msg("%s", err);
}

static void load_case(const char *name, const char *const *ov, int nov, sl_scene *sc)
{
    char rel[512];
    snprintf(rel, sizeof(rel), "cases/%s", name);
    load_scene(rel, ov, nov, sc);
}

static void start(sl_sim *s, const sl_scene *sc)
{
    char err[2048];
    sl_backend_request req = {SL_BACKEND_C, -1, -1};
    if (sl_sim_create(s, sc, &req, err, sizeof(err)) != 0) fail_msg("%s", err);
}

/* steps until exactly t_target (the last dt is capped), then downloads */
static void run_to(sl_sim *s, double t_target)
{
    char err[2048];
    while (s->t < t_target * (1.0 - 1e-12)) {
        int rc = sl_sim_step(s, t_target - s->t, err, sizeof(err));
        if (rc != SL_STEP_OK) fail_msg("%s", err);
    }
    if (sl_sim_download(s, err, sizeof(err)) != 0) fail_msg("%s", err);
}

/* Morris et al. (1997) eq. for start-up channel flow, plates at y = 0 and y = L */
static double morris_u(double y, double t, double F, double nu, double L)
{
    const double pi = 3.14159265358979323846;
    double u = F / (2.0 * nu) * y * (L - y);
    for (int n = 0; n < 400; n++) {
        double k = 2.0 * n + 1.0;
        u -= 4.0 * F * L * L / (nu * pi * pi * pi * k * k * k) * sin(k * pi * y / L) *
             exp(-k * k * pi * pi * nu * t / (L * L));
    }
    return u;
}

static double poiseuille_l2(const sl_sim *s, double L)
{
    double num = 0.0, den = 0.0;
    const sl_particles *p = &s->host;
    for (size_t i = 0; i < p->n; i++) {
        if (p->kind[i] != SL_KIND_FLUID) continue;
        double ue = morris_u(p->y[i], s->t, s->scene.body_force[0], s->scene.nu, L);
        num += (p->vx[i] - ue) * (p->vx[i] - ue);
        den += ue * ue;
    }
    return sqrt(num / den);
}

static void test_poiseuille_morris(void **state)
{
    const double L = 1e-3, nu = 1e-6, times[2] = {0.1, 0.5};   /* tau = nu t / L^2 */
    const int cells[3] = {10, 20, 40};
    double err[3][2];
    for (int r = 0; r < 3; r++) {
        char dp[64];
        snprintf(dp, sizeof(dp), "numerics.dp=%.10g", L / cells[r]);
        const char *ov[] = {dp, "domain.min=[0,-0.0004]", "domain.max=[0.0008,0.0014]"};
        sl_scene sc;
        sl_sim s;
        load_case("poiseuille_2d.yaml", ov, 3, &sc);
        start(&s, &sc);
        for (int k = 0; k < 2; k++) {
            run_to(&s, times[k] * L * L / nu);
            err[r][k] = poiseuille_l2(&s, L);
        }
        printf("# Poiseuille L/dp = %d (%zu particles, %ld steps): L2_rel(tau=0.1) = %.4f, "
               "L2_rel(tau=0.5) = %.4f\n", cells[r], s.model.n, s.step, err[r][0], err[r][1]);
        sl_sim_destroy(&s);
    }
    for (int k = 0; k < 2; k++) {
        printf("# tau = %.1f: observed order %.2f (10->20), %.2f (20->40)\n", times[k],
               log(err[0][k] / err[1][k]) / log(2.0), log(err[1][k] / err[2][k]) / log(2.0));
        assert_true(err[1][k] < 0.20);          /* shipped resolution, DBC walls */
        assert_true(err[2][k] < err[1][k] && err[1][k] < err[0][k]);
    }
}

/* the shipped Poiseuille resolution (L/dp = 20) with the overrides ov: L2_rel at tau = 0.5, and
 * the Verlet list's builds */
static double poiseuille_tau05(const char *const *ov, int nov, long *builds)
{
    const double L = 1e-3, nu = 1e-6;
    sl_scene sc;
    sl_sim s;
    load_case("poiseuille_2d.yaml", ov, nov, &sc);
    start(&s, &sc);
    run_to(&s, 0.5 * L * L / nu);
    double e = poiseuille_l2(&s, L);
    *builds = s.list_builds;
    sl_sim_destroy(&s);
    return e;
}

/* the other kernel on the shipped Poiseuille resolution */
static void test_poiseuille_cubic_spline(void **state)
{
    const char *ov[] = {"numerics.kernel=cubic_spline"};
    long builds;
    double e = poiseuille_tau05(ov, 1, &builds);
    printf("# Poiseuille L/dp = 20, cubic spline: L2_rel(tau=0.5) = %.4f\n", e);
    assert_true(e < 0.20);
}

/* The Verlet list (numerics.neighbour_list: verlet) finds the pairs the cell search finds, in
 * another order: the Poiseuille error is the same but for round-off, with DBC walls and with
 * mDBC (whose wall ghosts keep lists of their own), the flow crossing the periodic ends */
static void test_verlet_list_poiseuille(void **state)
{
    const char *walls[2] = {"numerics.walls=dbc", "numerics.walls=mdbc"};
    for (int w = 0; w < 2; w++) {
        long b0, b1;
        const char *cells[2] = {walls[w], "numerics.neighbour_list=cells"};
        const char *verlet[2] = {walls[w], "numerics.neighbour_list=verlet"};
        double ec = poiseuille_tau05(cells, 2, &b0);
        double ev = poiseuille_tau05(verlet, 2, &b1);
        printf("# Poiseuille L/dp = 20, %s: L2_rel(tau=0.5) cells %.6f, Verlet list %.6f (%ld "
               "builds)\n", walls[w], ec, ev, b1);
        assert_true(b0 == 0 && b1 >= 1);
        assert_true(fabs(ev - ec) < 1e-3 * ec);
        assert_true(ev < 0.20);
    }
}

/* Verlet (3.21-3.23) against symplectic on a Courant-limited flow: the dam-break surge front.
 * (Verlet's leapfrog is unstable for viscosity-dominated flows such as Poiseuille at the
 * viscous time-step limit: docs/physics.md.) */
static double dam_break_front(const char *integrator, double t)
{
    const char *ov[] = {integrator};
    sl_scene sc;
    sl_sim s;
    load_case("dam_break_2d.yaml", ov, 1, &sc);
    start(&s, &sc);
    run_to(&s, t);
    double front = 0.0;
    for (size_t i = 0; i < s.host.n; i++)
        if (s.host.kind[i] == SL_KIND_FLUID && s.host.x[i] > front) front = s.host.x[i];
    sl_sim_destroy(&s);
    return front;
}

static void test_verlet_against_symplectic(void **state)
{
    double fs = dam_break_front("numerics.integrator=symplectic", 0.25);
    double fv = dam_break_front("numerics.integrator=verlet", 0.25);
    printf("# dam break front at t = 0.25 s: symplectic %.4f m, Verlet %.4f m\n", fs, fv);
    assert_true(fs > 0.8);                      /* the surge has left the column (x = 0.4 m) */
    assert_true(fabs(fv - fs) < 0.02 * fs);
}

/* sum_b V_b (-F_ab) x_ab^2 over a regular lattice around a node: the factor by which the SPH
 * pressure gradient of a linear field falls short at this h/dp (1 in the continuum limit) */
static double lattice_first_moment(const sl_sim *s)
{
    sl_params P;
    memset(&P, 0, sizeof(P));
    P.h = (float)s->model.h;
    P.kernel_kind = s->model.kernel;
    P.dim = s->model.dim;
    P.grad_norm = (float)(s->model.kernel_norm / (s->model.h * s->model.h));
    double dp = s->scene.dp, m1 = 0.0;
    for (int j = -4; j <= 4; j++)
        for (int i = -4; i <= 4; i++) {
            double x = i * dp, y = j * dp, q = sqrt(x * x + y * y) / s->model.h;
            if (i || j) m1 += -sl_kernel_f(&P, (float)q) * x * x * dp * dp;
        }
    return m1;
}

typedef struct hydro_metrics {
    double l2, slope, moment, vmax, vrms;   /* pressure error, dp/dy / (rho0 g), |u| / sqrt(gH) */
    double gap;                             /* lowest fluid row above the bed minus dp/2 [dp] */
    double bed_p;                           /* first wall row: mean p / (rho0 g (H + dp/2)) */
} hydro_metrics;

static hydro_metrics hydrostatic_run(const char *walls, sl_sim *s)
{
    sl_scene sc;
    const char *ov[] = {walls};
    load_case("hydrostatic_2d.yaml", ov, 1, &sc);
    start(s, &sc);
    /* water depth from the mass (the fluid block): the weight above a particle does not depend
     * on how much the column compressed */
    const double g = 9.81, H = 0.5, rho0 = sc.rho0, ug = sqrt(g * H), dp = sc.dp;
    run_to(s, sc.t_end);
    const sl_particles *p = &s->host;
    double num = 0, den = 0, vmax = 0, v2sum = 0, sy = 0, sp = 0, syy = 0, syp = 0;
    double low = 0, bed = 0;
    int nf = 0, nfit = 0, nlow = 0, nbed = 0;
    for (size_t i = 0; i < p->n; i++) {
        int mid = p->x[i] > 0.2 && p->x[i] < 0.8;
        if (p->kind[i] != SL_KIND_FLUID) {
            if (mid && p->y[i] < 0.0 && p->y[i] > -dp) {
                bed += p->p[i];
                nbed++;
            }
            continue;
        }
        double pe = rho0 * g * (H - p->y[i]);
        num += (p->p[i] - pe) * (p->p[i] - pe);
        den += pe * pe;
        double v = sqrt(p->vx[i] * p->vx[i] + p->vy[i] * p->vy[i]);
        if (v > vmax) vmax = v;
        v2sum += v * v;
        nf++;
        if (mid && p->y[i] < H - 2.0 * s->model.support) {
            sy += p->y[i]; sp += p->p[i]; syy += p->y[i] * p->y[i]; syp += p->y[i] * p->p[i];
            nfit++;
        }
        if (mid && p->y[i] < dp) {
            low += p->y[i];
            nlow++;
        }
    }
    hydro_metrics m;
    m.l2 = sqrt(num / den);
    m.vrms = sqrt(v2sum / nf) / ug;
    m.vmax = vmax / ug;
    m.slope = -(nfit * syp - sy * sp) / (nfit * syy - sy * sy) / (rho0 * g);
    m.moment = lattice_first_moment(s);
    m.gap = nlow ? (low / nlow - 0.5 * dp) / dp : NAN;
    m.bed_p = nbed ? bed / nbed / (rho0 * g * (H + 0.5 * dp)) : NAN;
    printf("# hydrostatic, %s, t sqrt(g/H) = %.1f (%ld steps): pressure L2_rel = %.4f, dp/dy = %.4f "
           "rho0 g (lattice moment %.4f: product %.4f), max|u|/sqrt(gH) = %.2e, "
           "rms|u|/sqrt(gH) = %.2e, lowest fluid row %.3f dp above dp/2, first wall row p = "
           "%.4f rho0 g (H + dp/2)\n", walls, s->t * sqrt(g / H), s->step, m.l2, m.slope,
           m.moment, m.slope * m.moment, m.vmax, m.vrms, m.gap, m.bed_p);
    return m;
}

/* the tank with DBC, then with mDBC: with mDBC the pressure holds as well, and the fluid sits on
 * the wall interface instead of a DBC gap above it (validation.md 5, English et al. 2022) */
static void test_hydrostatic_tank(void **state)
{
    sl_sim s, t;
    hydro_metrics d = hydrostatic_run("numerics.walls=dbc", &s);
    hydro_metrics m = hydrostatic_run("numerics.walls=mdbc", &t);
    /* 5 % (validation.md 5: DBC pressures are the noisy ones; Adami / mDBC walls reach a few %).
     * At h/dp = 1.3 the symmetric pressure gradient is short by the lattice moment m1, so the
     * pressure needed to hold the column up is about 1/m1 = 2.7 % above rho0 g depth; that part
     * does not shrink with dp at fixed h/dp (Quinlan et al. 2006). */
    for (int k = 0; k < 2; k++) {
        const hydro_metrics *h = k ? &m : &d;
        assert_true(h->l2 < 0.05);
        assert_true(fabs(h->slope - 1.0) < 0.05);
        assert_true(h->slope * h->moment > 0.98 && h->slope * h->moment < 1.05);
        /* DBC level (validation.md 5): DBC keeps a rearranging, non-growing noise of a few 1e-3
         * rms with single particles up to a few 1e-2 */
        assert_true(h->vrms < 5e-3);
        assert_true(h->vmax < 5e-2);
    }
    /* no gap: the lowest fluid row sits half a spacing above the bed (the wall interface) with
     * both, because the walls start at the hydrostatic density (setup.c) so DBC does not push
     * the fluid off; mDBC then holds the wall pressure closer to hydrostatic and halves the
     * spurious currents (measured: wall row 1.031 vs 1.044 rho0 g (H + dp/2), max|u| 6.9e-3 vs
     * 1.3e-2 sqrt(gH)) */
    assert_true(fabs(m.gap) < 0.1 && fabs(d.gap) < 0.1);
    assert_true(fabs(m.bed_p - 1.0) < 0.05);
    assert_true(fabs(m.bed_p - 1.0) < fabs(d.bed_p - 1.0));
    assert_true(m.vmax < d.vmax);
    sl_sim_destroy(&s);
    sl_sim_destroy(&t);
}

static void test_dam_break_to_end(void **state)
{
    sl_scene sc;
    sl_sim s;
    load_case("dam_break_2d.yaml", NULL, 0, &sc);
    start(&s, &sc);
    size_t nfluid = sl_particles_count_kind(&s.host, SL_KIND_FLUID);
    run_to(&s, sc.t_end);
    double front = 0;
    for (size_t i = 0; i < s.host.n; i++)
        if (s.host.kind[i] == SL_KIND_FLUID && s.host.x[i] > front) front = s.host.x[i];
    printf("# dam break 2D: %ld steps to t = %.3f s, max |rho/rho0-1| = %.4f, fluid front at x = %.3f m\n",
           s.step, s.t, s.max_rho_dev, front);
    assert_true(s.t >= sc.t_end * (1 - 1e-12));
    assert_int_equal(sl_particles_count_kind(&s.host, SL_KIND_FLUID), nfluid);
    assert_true(front > 1.5);     /* the surge reached the far wall (at x = 1.6 m) */
    assert_true(s.max_rho_dev < sc.rho_tol);
    sl_sim_destroy(&s);
}

/* Particle shifting holds the Re-350 channel's flow rate (the base flow of the migration study,
 * tests/scenes/base_flow_shifting_2d.yaml, dp = 2 mm): Q / Q_ref from the mean fluid velocity,
 * averaged over t = 9, 10, 11, 12 s, against plane Poiseuille's mean velocity. Unshifted,
 * the same scene gives 0.913 (0.936 at 9 s, 0.895 at 12 s). Shifting without its density change
 * passes here (1.004) and fails only after ~15 s at dp = 1 mm, too long for a test: the density
 * change is checked against the summation density in test_kernels (test_shifting_lattice). */
static void test_shifting_base_flow(void **state)
{
    char err[2048];
    sl_scene sc;
    sl_sim s;
    sl_flow_ref ref;
    load_scene("tests/scenes/base_flow_shifting_2d.yaml", NULL, 0, &sc);
    if (sl_flow_ref_from_scene(&sc, &ref, err, sizeof(err)) != 0) fail_msg("%s", err);
    const double u_ref = sl_flow_ref_mean_velocity(&ref);
    assert_true(isfinite(u_ref) && u_ref > 0.0);
    start(&s, &sc);
    double q = 0.0, q_min = 1e9, q_max = -1e9;
    for (int t = 9; t <= 12; t++) {
        run_to(&s, (double)t);
        double sum = 0.0;
        size_t nf = 0;
        for (size_t i = 0; i < s.host.n; i++)
            if (s.host.kind[i] == SL_KIND_FLUID) {
                sum += s.host.vx[i];
                nf++;
            }
        double r = sum / (double)nf / u_ref;
        q += r / 4.0;
        q_min = fmin(q_min, r);
        q_max = fmax(q_max, r);
    }
    printf("# Re-350 channel with shifting (A = 2, dp = 2 mm): Q/Q_ref = %.4f over 9-12 s (%.4f - "
           "%.4f), max |rho/rho0 - 1| = %.2e, %ld steps\n", q, q_min, q_max, s.max_rho_dev, s.step);
    assert_true(fabs(q - 1.0) < 0.01);
    sl_sim_destroy(&s);
}

int main(void)
{
    struct CMUnitTest tests[] = {
        cmocka_unit_test(test_poiseuille_morris),
        cmocka_unit_test(test_poiseuille_cubic_spline),
        cmocka_unit_test(test_verlet_list_poiseuille),
        cmocka_unit_test(test_verlet_against_symplectic),
        cmocka_unit_test(test_hydrostatic_tank),
        cmocka_unit_test(test_dam_break_to_end),
        cmocka_unit_test(test_shifting_base_flow),
    };
    return tu_run_group("validation", tests, sizeof(tests) / sizeof(tests[0]), NULL, NULL);
}
