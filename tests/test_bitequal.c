/* test_bitequal.c: the C backend and a device backend give byte-identical results.
 *   test_bitequal [opencl|cuda]   (default opencl; PoCL in CI)
 * Every stage kernel on random valid input, in several model flavours (2D/3D, both kernels,
 * both viscosities, periodic axes, float32/float64, HBP rheology, mDBC walls); then 200 steps
 * of shipped scenes (a fixed set; every scene in cases/ for CUDA, or with
 * SLUICE_BITEQUAL_ALL_SCENES=1); rigid bodies on random input and in a flowing scene; then
 * two runs on the same backend.
 * Without a device for the chosen backend: OpenCL skips each test with the reason, CUDA exits
 * 77 (ctest: skipped) after printing why. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include "test_util.h"
#include "test_run.h"
#include <dirent.h>
#include "sluice/sim.h"

static int have_cl;                         /* a device for the candidate backend exists */
static int candidate = SL_BACKEND_OPENCL;   /* the backend compared with C */
static const char *cand_name = "OpenCL";

typedef struct pair { sl_model m; sl_backend *b[2]; } pair;

static void fill_random_field(pair *p, sl_field f, double scale, double offset, uint64_t seed)
{
    size_t n = p->m.n, rs = p->m.float64 ? 8 : 4;
    unsigned char *buf = malloc(n * rs);
    uint64_t s = seed;
    for (size_t i = 0; i < n; i++) {
        double v = offset + scale * (tu_rand(&s) - 0.5);
        if (rs == 8) ((double *)buf)[i] = v;
        else ((float *)buf)[i] = (float)v;
    }
    char err[512];
    for (int k = 0; k < 2; k++) assert_int_equal(p->b[k]->ops->write_field(p->b[k], f, buf, err, sizeof(err)), 0);
    free(buf);
}

static void make_pair(pair *p, const sl_model *m, uint64_t seed)
{
    char err[2048];
    sl_particles pt;
    p->m = *m;
    tu_random_particles(m, &pt, seed);
    sl_backend_request req = {candidate, -1, -1};
    assert_int_equal(sl_backend_c_create(m, &p->b[0], err, sizeof(err)), 0);
    if (sl_backend_create(&req, m, &p->b[1], err, sizeof(err)) != 0) fail_msg("%s", err);
    for (int k = 0; k < 2; k++) assert_int_equal(p->b[k]->ops->upload(p->b[k], &pt, err, sizeof(err)), 0);
    sl_particles_free(&pt);
    /* the stage inputs that upload does not set */
    const sl_field f[] = {SL_F_VX0, SL_F_VY0, SL_F_VZ0, SL_F_RHO0, SL_F_AX, SL_F_AY, SL_F_AZ,
                          SL_F_DRHO, SL_F_P, SL_F_DTP};
    const double scale[] = {1, 1, 1, 20, 20, 20, 20, 200, 1e4, 1e-4};
    const double offset[] = {0, 0, 0, 1000, 0, 0, 0, 0, 0, 1e-3};
    for (int i = 0; i < 10; i++)
        if (sl_field_present(m, f[i])) fill_random_field(p, f[i], scale[i], offset[i], seed + 11 * i);
}

static void free_pair(pair *p)
{
    for (int k = 0; k < 2; k++) p->b[k]->ops->destroy(p->b[k]);
}

static void assert_same_bytes(pair *p, const char *after)
{
    size_t n = p->m.n, rs = p->m.float64 ? 8 : 4;
    unsigned char *a = malloc(n * rs), *b = malloc(n * rs);
    char err[512];
    for (int f = 0; f < SL_F_COUNT; f++) {
        if (!sl_field_present(&p->m, (sl_field)f)) continue;
        assert_int_equal(p->b[0]->ops->read_field(p->b[0], (sl_field)f, a, err, sizeof(err)), 0);
        assert_int_equal(p->b[1]->ops->read_field(p->b[1], (sl_field)f, b, err, sizeof(err)), 0);
        if (memcmp(a, b, n * rs) != 0) {
            size_t i = 0;
            while (memcmp(a + i * rs, b + i * rs, rs) == 0) i++;
            double va = rs == 8 ? ((double *)a)[i] : ((float *)a)[i];
            double vb = rs == 8 ? ((double *)b)[i] : ((float *)b)[i];
            fail_msg("after %s: field %s differs first at index %zu (C %.17g, %s %.17g)", after,
                     sl_field_name((sl_field)f), i, va, cand_name, vb);
        }
    }
    for (int u = 0; u < SL_U_COUNT; u++) {
        assert_int_equal(p->b[0]->ops->read_ufield(p->b[0], (sl_ufield)u, (uint32_t *)a, err, sizeof(err)), 0);
        assert_int_equal(p->b[1]->ops->read_ufield(p->b[1], (sl_ufield)u, (uint32_t *)b, err, sizeof(err)), 0);
        if (memcmp(a, b, n * 4) != 0) fail_msg("after %s: %s differs", after, u ? "kind" : "id");
    }
    free(a);
    free(b);
}

#define BOTH(call) for (int k_ = 0; k_ < 2; k_++) { sl_backend *b_ = p.b[k_]; \
    assert_int_equal(b_->ops->call, 0); }

enum { MOD_NONE = 0, MOD_HBP = 1, MOD_MDBC = 2, MOD_CELLS_H = 4, MOD_CORR = 8, MOD_STEEP = 16, MOD_WIDE = 32, MOD_MID = 64,
       MOD_VLIST = 128, MOD_VLIST_GROW = 256, MOD_SHIFT = 512, MOD_PAIR = 1024 };

static void add_modules(sl_model *m, int modules)
{
    if (modules & MOD_HBP) tu_hbp_fluid(m);
    if (modules & MOD_MDBC) {
        m->walls = SL_WALLS_MDBC;
        m->mdbc_det_min = 1e-3;
    }
    if (modules & MOD_CELLS_H) tu_cells(m, 2);   /* the 5^dim stencil of cells of h */
    if (modules & MOD_CORR) m->kernel_corr = SL_KC_PARTICLE;
    if (modules & MOD_PAIR) m->kernel_corr = SL_KC_PAIR;   /* the factor pass, then the forces */
    /* gravity 10 g: hydrostatic density differences beyond sl_root7m1's series (|x| > 0.05 from
     * about 1.2 dp apart), the case the C backend's vectorised force loop hands back */
    if (modules & MOD_STEEP) m->gravity[m->dim - 1] *= 10.0;
    if (modules & (MOD_WIDE | MOD_MID)) {
        /* h = 3.25 dp: in 3D over a thousand neighbours, more than the C backend's vectorised
         * loops hold (SL_HIT_MAX), so they take the pair loop (and record no list); h = 2 dp:
         * about 270, three chunks of the vectorised loops, recorded and replayed */
        m->h *= modules & MOD_WIDE ? 2.5 : 2.0 / 1.3;
        m->support = 2.0 * m->h;
        m->kernel_norm = sl_kernel_norm_host(m->kernel, m->dim, m->h);
        m->eta2 = 0.01 * m->h * m->h;
        tu_cells(m, 1);
    }
    if (modules & (MOD_VLIST | MOD_VLIST_GROW)) {
        /* a Verlet list with a skin of 0.3 h; _GROW starts it at 8 entries, so that every
         * backend grows it on the first build */
        m->verlet_list = 1;
        m->list_skin = 0.3 * m->h;
        m->list_stride = modules & MOD_VLIST_GROW ? 8 : 0;
        tu_cells(m, m->cell_reach == 2 ? 2 : 1);
    }
    if (modules & MOD_SHIFT) {
        m->shifting = 1;
        m->shift_coef = 2.0;
        m->shift_free_surface = m->dim == 3 ? 2.75 : 1.5;
    }
}

/* shifting as sim.c runs it after the mid-step rates: the shifts and their density changes,
 * then (after the corrector) both applied; random particles give both shifted and free-surface
 * (unshifted) fluid particles */
static void check_shifting(pair *pp)
{
    pair p = *pp;
    char err[512];
    size_t n = p.m.n, rs = p.m.float64 ? 8 : 4, moved = 0, still = 0;
    BOTH(shift_prepare(b_, 1e-3, err, sizeof(err)));
    assert_same_bytes(&p, "shift_prepare (grad C, shift, density change)");
    unsigned char *g = malloc(n * rs);
    uint32_t *kind = malloc(n * 4);
    assert_int_equal(p.b[0]->ops->read_field(p.b[0], SL_F_GCX, g, err, sizeof(err)), 0);
    assert_int_equal(p.b[0]->ops->read_ufield(p.b[0], SL_U_KIND, kind, err, sizeof(err)), 0);
    for (size_t i = 0; i < n; i++) {
        if (kind[i] != SL_KIND_FLUID) continue;
        double v = rs == 8 ? ((double *)g)[i] : ((float *)g)[i];
        if (v != 0.0) moved++;
        else still++;
    }
    free(g);
    free(kind);
    assert_true(moved > 0 && still > 0);
    BOTH(sym_correct(b_, 1e-3, err, sizeof(err)));
    BOTH(shift_apply(b_, err, sizeof(err)));
    assert_same_bytes(&p, "shift_apply");
    printf("#   shifting: shifts, density changes and their application byte-identical (%zu fluid "
           "particles shifted, %zu at a free surface)\n", moved, still);
}

/* the neighbour search of sim.c: with a Verlet list, a new sort and list only once a particle
 * has moved half the skin (both backends must see the same displacement) */
static void neighbours_both(pair *pp, int *rebuilt)
{
    pair p = *pp;
    char err[512];
    *rebuilt = 1;
    if (!p.m.verlet_list) {
        BOTH(sort(b_, err, sizeof(err)));
        return;
    }
    double d2[2], half = 0.5 * p.m.list_skin * (1.0 - 1e-5);   /* as src/sim.c */
    for (int k = 0; k < 2; k++) assert_int_equal(p.b[k]->ops->list_drift(p.b[k], &d2[k], err, sizeof(err)), 0);
    assert_memory_equal(&d2[0], &d2[1], sizeof(double));
    if (d2[0] <= half * half) {
        *rebuilt = 0;
        return;
    }
    BOTH(sort(b_, err, sizeof(err)));
    BOTH(list_build(b_, err, sizeof(err)));
}

/* the rates as sim.c evaluates them; returns whether the neighbours were searched anew */
static int rates_both(pair *pp, int modules)
{
    pair p = *pp;
    char err[512];
    int rebuilt;
    neighbours_both(&p, &rebuilt);
    if (modules & MOD_MDBC) BOTH(walls(b_, err, sizeof(err)));
    BOTH(eos(b_, err, sizeof(err)));
    if (modules & MOD_HBP) BOTH(rheology(b_, err, sizeof(err)));
    BOTH(forces(b_, err, sizeof(err)));
    return rebuilt;
}

/* the flow-rate drive's two backend calls: the fluid sum of each velocity component (the same
 * double; against a sum in double on the host within the working precision's rounding), and
 * the forces under a new body force */
static void check_fluid_sum_and_force(pair *pp)
{
    char err[512];
    pair p = *pp;
    const size_t n = p.m.n, rs = p.m.float64 ? 8 : 4;
    uint32_t *kind = malloc(n * 4);
    unsigned char *v = malloc(n * rs);
    assert_int_equal(p.b[0]->ops->read_ufield(p.b[0], SL_U_KIND, kind, err, sizeof(err)), 0);
    for (int a = 0; a < p.m.dim; a++) {
        const sl_field f = (sl_field)(SL_F_VX + a);
        double sum[2], host = 0.0, mag = 0.0;
        for (int k = 0; k < 2; k++)
            assert_int_equal(p.b[k]->ops->fluid_sum(p.b[k], f, &sum[k], err, sizeof(err)), 0);
        assert_memory_equal(&sum[0], &sum[1], sizeof(double));
        assert_int_equal(p.b[0]->ops->read_field(p.b[0], f, v, err, sizeof(err)), 0);
        for (size_t i = 0; i < n; i++) {
            if (kind[i] != SL_KIND_FLUID) continue;
            double x = rs == 8 ? ((double *)v)[i] : (double)((float)((float *)v)[i]);
            host += x;
            mag += fabs(x);
        }
        assert_true(fabs(sum[0] - host) <= (rs == 8 ? 1e-13 : 1e-5) * mag + 1e-300);
    }
    free(kind);
    free(v);
    const double force[3] = {0.37, -0.11, p.m.dim == 3 ? 0.23 : 0.0};
    BOTH(set_body_force(b_, force, err, sizeof(err)));
    BOTH(forces(b_, err, sizeof(err)));
    assert_same_bytes(&p, "forces under a new body force");
}

static void check_flavour_with(const char *name, int dim, const int periodic[3], int kernel,
                               int visc, int float64, int modules)
{
    if (!have_cl) skip();
    double dp = dim == 2 ? 1.0 / 40 : 1.0 / 12;
    size_t n = dim == 2 ? 1500 : 1800;
    sl_model m = tu_model(dim, periodic, 1.0, dp, n, kernel, visc, float64);
    add_modules(&m, modules);
    pair p;
    char err[512];
    make_pair(&p, &m, 42 + (uint64_t)dim);
    if (modules & MOD_MDBC) {
        /* ghost offsets up to 3 dp in each direction (a valid ghost lies within a few layers) */
        const sl_field g[3] = {SL_F_GOX, SL_F_GOY, SL_F_GOZ};
        for (int a = 0; a < dim; a++) fill_random_field(&p, g[a], 6 * dp, 0.0, 77 + (uint64_t)a);
    }
    int rebuilt;
    neighbours_both(&p, &rebuilt);
    assert_true(rebuilt);
    assert_same_bytes(&p, "sort");
    if (modules & MOD_MDBC) {
        BOTH(walls(b_, err, sizeof(err)));
        assert_same_bytes(&p, "walls (mDBC)");
    }
    BOTH(eos(b_, err, sizeof(err)));
    assert_same_bytes(&p, "eos");
    if (modules & MOD_HBP) {
        BOTH(rheology(b_, err, sizeof(err)));
        assert_same_bytes(&p, "rheology (strain rate, HBP viscosity)");
    }
    BOTH(forces(b_, err, sizeof(err)));
    assert_same_bytes(&p, "forces");
    double dt[2];
    for (int k = 0; k < 2; k++) assert_int_equal(p.b[k]->ops->min_dtp(p.b[k], &dt[k], err, sizeof(err)), 0);
    assert_true(dt[0] == dt[1] && dt[0] > 0);
    BOTH(sym_predict(b_, 1e-3, err, sizeof(err)));
    assert_same_bytes(&p, "sym_predict");
    /* a Verlet list is kept: the moved particles are found in the list and cells of the sort */
    assert_true(rates_both(&p, modules) == !m.verlet_list);
    if (modules & MOD_SHIFT) check_shifting(&p);
    BOTH(sym_correct(b_, 1e-3, err, sizeof(err)));
    assert_same_bytes(&p, "sym_correct");
    BOTH(verlet(b_, 1e-3, 0, err, sizeof(err)));
    assert_same_bytes(&p, "verlet");
    BOTH(verlet(b_, 1e-3, 1, err, sizeof(err)));
    assert_same_bytes(&p, "verlet (Euler step)");
    sl_health h[2];
    for (int k = 0; k < 2; k++) assert_int_equal(p.b[k]->ops->health(p.b[k], &h[k], err, sizeof(err)), 0);
    assert_true(h[0].first_bad == h[1].first_bad && h[0].code == h[1].code &&
                h[0].max_rho_dev == h[1].max_rho_dev);
    check_fluid_sum_and_force(&p);
    uint32_t *c[2][3];
    for (int k = 0; k < 2; k++) {
        for (int j = 0; j < 3; j++) c[k][j] = calloc(n, 4);
        assert_int_equal(p.b[k]->ops->count_neighbours(p.b[k], c[k][0], c[k][1], c[k][2], err, sizeof(err)), 0);
    }
    for (int j = 0; j < 3; j++) {
        assert_memory_equal(c[0][j], c[1][j], n * 4);
        free(c[0][j]);
        free(c[1][j]);
    }
    printf("# %s: every stage byte-identical on C and %s (%zu particles, dt %.6g s)\n", name,
           cand_name, n, dt[0]);
    free_pair(&p);
}

static void check_flavour(const char *name, int dim, const int periodic[3], int kernel, int visc,
                          int float64)
{
    check_flavour_with(name, dim, periodic, kernel, visc, float64, MOD_NONE);
}

static void test_2d_wendland_artificial_f32(void **s) { check_flavour("2D Wendland artificial float32", 2, (int[3]){0, 0, 0}, 0, 0, 0); }
static void test_2d_cubic_laminar_periodic_f32(void **s) { check_flavour("2D cubic laminar periodic-x float32", 2, (int[3]){1, 0, 0}, 1, 1, 0); }
static void test_3d_cubic_laminar_periodic_f32(void **s) { check_flavour("3D cubic laminar periodic-xz float32", 3, (int[3]){1, 0, 1}, 1, 1, 0); }
static void test_3d_wendland_artificial_f32(void **s) { check_flavour("3D Wendland artificial float32", 3, (int[3]){0, 0, 0}, 0, 0, 0); }
static void test_2d_wendland_laminar_f64(void **s) { check_flavour("2D Wendland laminar periodic-xy float64", 2, (int[3]){1, 1, 0}, 0, 1, 1); }
static void test_3d_wendland_artificial_f64(void **s) { check_flavour("3D Wendland artificial float64", 3, (int[3]){0, 0, 0}, 0, 0, 1); }

static void test_2d_hbp_f32(void **s) { check_flavour_with("2D Wendland HBP periodic-x float32", 2, (int[3]){1, 0, 0}, 0, 1, 0, MOD_HBP); }
static void test_2d_mdbc_laminar_f32(void **s) { check_flavour_with("2D Wendland laminar mDBC float32", 2, (int[3]){0, 0, 0}, 0, 1, 0, MOD_MDBC); }
static void test_2d_hbp_mdbc_f64(void **s) { check_flavour_with("2D cubic HBP mDBC periodic-x float64", 2, (int[3]){1, 0, 0}, 1, 1, 1, MOD_HBP | MOD_MDBC); }
static void test_3d_hbp_mdbc_f32(void **s) { check_flavour_with("3D Wendland HBP mDBC periodic-x float32", 3, (int[3]){1, 0, 0}, 0, 1, 0, MOD_HBP | MOD_MDBC); }
static void test_2d_cells_h_laminar_periodic_f32(void **s) { check_flavour_with("2D cubic laminar periodic-x cells of h float32", 2, (int[3]){1, 0, 0}, 1, 1, 0, MOD_CELLS_H); }
static void test_3d_cells_h_hbp_mdbc_f32(void **s) { check_flavour_with("3D Wendland HBP mDBC periodic-x cells of h float32", 3, (int[3]){1, 0, 0}, 0, 1, 0, MOD_HBP | MOD_MDBC | MOD_CELLS_H); }
static void test_3d_cells_h_artificial_periodic_f64(void **s) { check_flavour_with("3D cubic artificial periodic-xz cells of h float64", 3, (int[3]){1, 0, 1}, 1, 0, 1, MOD_CELLS_H); }
static void test_3d_mdbc_artificial_f64(void **s) { check_flavour_with("3D Wendland artificial mDBC float64", 3, (int[3]){0, 0, 0}, 0, 0, 1, MOD_MDBC); }
static void test_2d_corr_steep_f32(void **s) { check_flavour_with("2D Wendland laminar kernel correction 10 g float32", 2, (int[3]){0, 0, 0}, 0, 1, 0, MOD_CORR | MOD_STEEP); }
static void test_3d_steep_f64(void **s) { check_flavour_with("3D cubic artificial 10 g float64", 3, (int[3]){0, 0, 0}, 1, 0, 1, MOD_STEEP); }
static void test_3d_wide_laminar_f32(void **s) { check_flavour_with("3D Wendland laminar h = 3.25 dp float32", 3, (int[3]){0, 0, 0}, 0, 1, 0, MOD_WIDE); }
static void test_3d_mid_hbp_periodic_f32(void **s) { check_flavour_with("3D Wendland HBP periodic-x h = 2 dp float32", 3, (int[3]){1, 0, 0}, 0, 1, 0, MOD_HBP | MOD_MID); }
static void test_3d_wide_hbp_f64(void **s) { check_flavour_with("3D cubic HBP h = 3.25 dp float64", 3, (int[3]){0, 0, 0}, 1, 1, 1, MOD_HBP | MOD_WIDE); }
static void test_2d_vlist_artificial_f32(void **s) { check_flavour_with("2D Wendland artificial Verlet list float32", 2, (int[3]){0, 0, 0}, 0, 0, 0, MOD_VLIST); }
static void test_2d_vlist_hbp_mdbc_periodic_f64(void **s) { check_flavour_with("2D cubic HBP mDBC periodic-x Verlet list float64", 2, (int[3]){1, 0, 0}, 1, 1, 1, MOD_HBP | MOD_MDBC | MOD_VLIST); }
static void test_3d_vlist_laminar_periodic_grow_f32(void **s) { check_flavour_with("3D cubic laminar periodic-xz Verlet list grown from 8 float32", 3, (int[3]){1, 0, 1}, 1, 1, 0, MOD_VLIST_GROW); }
static void test_3d_vlist_hbp_mdbc_cells_h_f32(void **s) { check_flavour_with("3D Wendland HBP mDBC periodic-x cells of h Verlet list float32", 3, (int[3]){1, 0, 0}, 0, 1, 0, MOD_HBP | MOD_MDBC | MOD_CELLS_H | MOD_VLIST); }
static void test_3d_vlist_wide_f64(void **s) { check_flavour_with("3D Wendland artificial h = 3.25 dp Verlet list float64", 3, (int[3]){0, 0, 0}, 0, 0, 1, MOD_WIDE | MOD_VLIST); }
static void test_2d_shift_mdbc_laminar_f32(void **s) { check_flavour_with("2D Wendland laminar mDBC shifting float32", 2, (int[3]){1, 0, 0}, 0, 1, 0, MOD_MDBC | MOD_SHIFT); }
static void test_3d_shift_vlist_artificial_f64(void **s) { check_flavour_with("3D cubic artificial periodic-xz Verlet list shifting float64", 3, (int[3]){1, 0, 1}, 1, 0, 1, MOD_VLIST | MOD_SHIFT); }
static void test_2d_pair_mdbc_periodic_f32(void **s) { check_flavour_with("2D Wendland laminar mDBC periodic-x pair kernel correction float32", 2, (int[3]){1, 0, 0}, 0, 1, 0, MOD_MDBC | MOD_PAIR); }
static void test_3d_pair_hbp_mdbc_f64(void **s) { check_flavour_with("3D cubic HBP mDBC pair kernel correction float64", 3, (int[3]){0, 0, 0}, 1, 1, 1, MOD_HBP | MOD_MDBC | MOD_PAIR); }
static void test_3d_pair_vlist_periodic_f32(void **s) { check_flavour_with("3D Wendland laminar periodic-xz Verlet list pair kernel correction float32", 3, (int[3]){1, 0, 1}, 0, 1, 0, MOD_VLIST | MOD_PAIR); }
static void test_3d_pair_mid_f32(void **s) { check_flavour_with("3D Wendland laminar h = 2 dp pair kernel correction float32", 3, (int[3]){0, 0, 0}, 0, 1, 0, MOD_MID | MOD_PAIR); }
static void test_3d_hbp_corr_mdbc_f32(void **s) { check_flavour_with("3D cubic HBP mDBC kernel correction float32", 3, (int[3]){0, 0, 0}, 1, 1, 0, MOD_HBP | MOD_MDBC | MOD_CORR); }

/* Rigid bodies on random input: 3 bodies own the particles of the 150 highest ids (kinds set
 * before upload), random body-frame offsets and states; body_place, the forces on body
 * particles and body_sums must give the same bytes on both backends. */
static void check_bodies(const char *name, int dim, const int periodic[3], int visc, int float64,
                         int modules)
{
    if (!have_cl) skip();
    double dp = dim == 2 ? 1.0 / 40 : 1.0 / 12;
    size_t n = dim == 2 ? 1500 : 1800, np = 150;
    const int nb = 3;
    sl_model m = tu_model(dim, periodic, 1.0, dp, n, 0, visc, float64);
    add_modules(&m, modules);
    m.nbodies = nb;
    m.nbody_particles = np;
    m.body_id0 = n - np;
    sl_particles pt;
    tu_random_particles(&m, &pt, 91 + (uint64_t)dim);
    for (size_t i = 0; i < n; i++)
        if (pt.id[i] >= n - np) pt.kind[i] = SL_KIND_BODY + (int)((pt.id[i] - (n - np)) * nb / np);
    pair p;
    char err[2048];
    p.m = m;
    sl_backend_request req = {candidate, -1, -1};
    assert_int_equal(sl_backend_c_create(&m, &p.b[0], err, sizeof(err)), 0);
    if (sl_backend_create(&req, &m, &p.b[1], err, sizeof(err)) != 0) fail_msg("%s", err);
    for (int k = 0; k < 2; k++) assert_int_equal(p.b[k]->ops->upload(p.b[k], &pt, err, sizeof(err)), 0);
    sl_particles_free(&pt);
    if (modules & MOD_MDBC) {
        const sl_field g[3] = {SL_F_GOX, SL_F_GOY, SL_F_GOZ};
        for (int a = 0; a < dim; a++) fill_random_field(&p, g[a], 6 * dp, 0.0, 77 + (uint64_t)a);
    }
    uint32_t first[4] = {0, 50, 100, 150};
    double r0[3 * 150], state[3 * SL_BODY_STATE], sums[2][3 * SL_BODY_SUMS];
    uint64_t s = 5;
    for (size_t k = 0; k < 3 * np; k++) r0[k] = dim == 2 && k % 3 == 2 ? 0.0 : 0.1 * (tu_rand(&s) - 0.5);
    for (int b = 0; b < nb; b++) {
        double *st = state + SL_BODY_STATE * b, q[4], len = 0;
        for (int a = 0; a < 3; a++) {
            st[a] = a < dim ? m.lo[a] + m.len[a] * (0.1 + 0.8 * tu_rand(&s)) : 0.0;
            st[3 + a] = a < dim ? tu_rand(&s) - 0.5 : 0.0;
            st[6 + a] = dim == 3 || a == 2 ? 4.0 * (tu_rand(&s) - 0.5) : 0.0;
        }
        for (int a = 0; a < 4; a++) q[a] = dim == 3 || a == 0 || a == 3 ? tu_rand(&s) - 0.5 : 0.0;
        for (int a = 0; a < 4; a++) len += q[a] * q[a];
        for (int a = 0; a < 4; a++) q[a] /= sqrt(len);
        sl_quat_matrix(q, st + 9);
        /* semi-axes; the last body has no analytic surface (a cluster: no mDBC ghost) */
        for (int a = 0; a < 3; a++) st[18 + a] = 0.03 + 0.03 * tu_rand(&s);
        st[21] = b < nb - 1 ? 1.0 : 0.0;
    }
    BOTH(bodies_upload(b_, first, r0, err, sizeof(err)));
    BOTH(body_place(b_, state, err, sizeof(err)));
    assert_same_bytes(&p, "body_place");
    rates_both(&p, modules);
    assert_same_bytes(&p, "forces with body particles");
    for (int k = 0; k < 2; k++)
        assert_int_equal(p.b[k]->ops->body_sums(p.b[k], sums[k], err, sizeof(err)), 0);
    assert_memory_equal(sums[0], sums[1], sizeof(sums[0]));
    BOTH(sym_predict(b_, 1e-3, err, sizeof(err)));
    BOTH(body_place(b_, state, err, sizeof(err)));
    assert_same_bytes(&p, "sym_predict and body_place");
    /* the bodies move by 2 mm (with a Verlet list, less than half its skin: the passes walk the
     * lists, and the mDBC body ghosts the cells, of the first build) */
    for (int b = 0; b < nb; b++)
        for (int a = 0; a < dim; a++) state[SL_BODY_STATE * b + a] += 0.002;
    BOTH(body_place(b_, state, err, sizeof(err)));
    assert_true(rates_both(&p, modules) == !m.verlet_list);
    assert_same_bytes(&p, "forces after the bodies moved");
    for (int k = 0; k < 2; k++)
        assert_int_equal(p.b[k]->ops->body_sums(p.b[k], sums[k], err, sizeof(err)), 0);
    assert_memory_equal(sums[0], sums[1], sizeof(sums[0]));
    printf("# %s: body_place, forces, body_sums byte-identical on C and %s (%d bodies, %zu of "
           "%zu particles; F0 = %.6g N; body 0's surface layer: %g particles)\n", name, cand_name,
           nb, np, n, sums[0][0], sums[0][7]);
    /* a per-particle viscosity gives body particles in the liquid a surface viscosity */
    if (modules & MOD_HBP) assert_true(sums[0][7] > 0.0 && sums[0][6] > 0.0);
    else assert_true(sums[0][7] == 0.0 && sums[0][6] == 0.0);
    free_pair(&p);
}

static void test_bodies_2d_artificial_f32(void **s) { check_bodies("bodies 2D artificial periodic-x float32", 2, (int[3]){1, 0, 0}, 0, 0, MOD_NONE); }
static void test_bodies_2d_hbp_mdbc_f64(void **s) { check_bodies("bodies 2D HBP mDBC float64", 2, (int[3]){0, 0, 0}, 1, 1, MOD_HBP | MOD_MDBC); }
static void test_bodies_3d_laminar_f32(void **s) { check_bodies("bodies 3D laminar periodic-xz float32", 3, (int[3]){1, 0, 1}, 1, 0, MOD_NONE); }
static void test_bodies_2d_laminar_mdbc_f32(void **s) { check_bodies("bodies 2D laminar mDBC float32", 2, (int[3]){0, 0, 0}, 1, 0, MOD_MDBC); }
static void test_bodies_3d_mdbc_f64(void **s) { check_bodies("bodies 3D artificial mDBC float64", 3, (int[3]){0, 0, 0}, 0, 1, MOD_MDBC); }
static void test_bodies_2d_pair_mdbc_f32(void **s) { check_bodies("bodies 2D laminar mDBC pair kernel correction float32", 2, (int[3]){0, 0, 0}, 1, 0, MOD_MDBC | MOD_PAIR); }
static void test_bodies_2d_vlist_mdbc_f32(void **s) { check_bodies("bodies 2D laminar mDBC Verlet list float32", 2, (int[3]){1, 0, 0}, 1, 0, MOD_MDBC | MOD_VLIST); }
/* with a per-particle viscosity a body particle computes its own (the surface layer's, rheology.h) */
static void test_bodies_3d_vlist_hbp_mdbc_f32(void **s) { check_bodies("bodies 3D HBP mDBC periodic-xz Verlet list float32", 3, (int[3]){1, 0, 1}, 1, 0, MOD_HBP | MOD_MDBC | MOD_VLIST); }
static void test_bodies_2d_hbp_dbc_f32(void **s) { check_bodies("bodies 2D HBP DBC periodic-x float32", 2, (int[3]){1, 0, 0}, 1, 0, MOD_HBP); }

/* ---- whole runs ---- */

static const char *const verlet_list_override[] = {"numerics.neighbour_list=verlet"};
static const char *const shifting_override[] = {"numerics.shifting=2"};

static void run_steps_set(const char *scene, int kind, long steps, const char *const *ov,
                          int nov, sl_sim *s)
{
    char path[1024], err[2048];
    sl_scene sc;
    snprintf(path, sizeof(path), "%s/cases/%s", tu_source_dir(), scene);
    if (sl_scene_load(path, ov, nov, &sc, err, sizeof(err)) != 0)
        fail_msg("%s", err);
    sl_backend_request req = {kind, -1, -1};
    if (sl_sim_create(s, &sc, &req, err, sizeof(err)) != 0) fail_msg("%s", err);
    for (long k = 0; k < steps; k++)
        if (sl_sim_step(s, 0.0, err, sizeof(err)) != SL_STEP_OK) fail_msg("%s step %ld: %s", scene, k, err);
}

static void run_steps_with(const char *scene, int kind, long steps, int verlet_list, sl_sim *s)
{
    run_steps_set(scene, kind, steps, verlet_list ? verlet_list_override : NULL, verlet_list, s);
}

static void run_steps(const char *scene, int kind, long steps, sl_sim *s)
{
    run_steps_with(scene, kind, steps, 0, s);
}

static void assert_same_runs(sl_sim *a, sl_sim *b, const char *what)
{
    pair p = {a->model, {a->b, b->b}};
    assert_true(a->t == b->t && a->dt == b->dt && a->step == b->step);
    assert_same_bytes(&p, what);
}

static void compare_scene(const char *scene, long steps)
{
    if (!have_cl) skip();
    sl_sim c, cl;
    run_steps(scene, SL_BACKEND_C, steps, &c);
    run_steps(scene, candidate, steps, &cl);
    assert_same_runs(&c, &cl, scene);
    printf("# %s: %ld steps, %zu particles, t = %.6g s: C and %s byte-identical\n", scene,
           steps, c.model.n, c.t, cand_name);
    sl_sim_destroy(&c);
    sl_sim_destroy(&cl);
}

/* the scene file name is the test's prestate */
static void test_run_scene(void **state) { compare_scene((const char *)*state, 200); }

/* 200 steps with a Verlet list: both backends build it at the same evaluations, at least
 * min_builds times and far less often than every evaluation */
static void compare_scene_verlet_list(const char *scene, long min_builds)
{
    if (!have_cl) skip();
    sl_sim c, cl;
    run_steps_with(scene, SL_BACKEND_C, 200, 1, &c);
    run_steps_with(scene, candidate, 200, 1, &cl);
    assert_same_runs(&c, &cl, scene);
    long evaluations = c.scene.integrator == SL_INTEG_VERLET ? 200 : 400;
    printf("# %s with a Verlet list: 200 steps, %ld list builds in %ld evaluations, t = %.6g s: "
           "C and %s byte-identical\n", scene, c.list_builds, evaluations, c.t, cand_name);
    assert_true(c.list_builds == cl.list_builds);
    assert_true(c.list_builds >= min_builds && c.list_builds < evaluations / 4);
    sl_sim_destroy(&c);
    sl_sim_destroy(&cl);
}

/* the dam break's falling column and the bodies' channel rebuild; the pipe, a slow steady flow,
 * keeps its first list */
static void test_verlet_list_dam_break_2d(void **s) { compare_scene_verlet_list("dam_break_2d.yaml", 2); }
static void test_verlet_list_bodies_channel_2d(void **s) { compare_scene_verlet_list("bodies_channel_2d.yaml", 2); }
static void test_verlet_list_pipe_cmc_3d(void **s) { compare_scene_verlet_list("pipe_cmc_3d.yaml", 1); }

/* 200 steps with particle shifting: the dam break's free surface (unshifted) and the bodies'
 * channel (mDBC walls, bodies, periodic) */
static void compare_scene_shifting(const char *scene)
{
    if (!have_cl) skip();
    sl_sim c, cl;
    run_steps_set(scene, SL_BACKEND_C, 200, shifting_override, 1, &c);
    run_steps_set(scene, candidate, 200, shifting_override, 1, &cl);
    assert_true(c.model.shifting);
    assert_same_runs(&c, &cl, scene);
    printf("# %s with shifting (A = 2): 200 steps, t = %.6g s: C and %s byte-identical\n", scene,
           c.t, cand_name);
    sl_sim_destroy(&c);
    sl_sim_destroy(&cl);
}

/* 200 steps of the bodies' channel under the flow-rate drive (src/drive.c): the mean velocity
 * each step reads and the body force it sets are the same doubles on both backends, and the
 * drive has moved the force off its start */
static const char *const drive_override[] = {"forces.mean_velocity=0.05",
                                             "forces.mean_velocity_time=0.005"};

static void test_drive_bodies_channel_2d(void **st)
{
    if (!have_cl) skip();
    sl_sim c, cl;
    run_steps_set("bodies_channel_2d.yaml", SL_BACKEND_C, 200, drive_override, 2, &c);
    run_steps_set("bodies_channel_2d.yaml", candidate, 200, drive_override, 2, &cl);
    assert_true(c.drive.on && cl.drive.on);
    assert_same_runs(&c, &cl, "bodies_channel_2d.yaml with the flow-rate drive");
    assert_memory_equal(&c.drive.mean, &cl.drive.mean, sizeof(double));
    assert_memory_equal(&c.drive.force[0], &cl.drive.force[0], sizeof(double));
    assert_memory_equal(&c.drive.integral, &cl.drive.integral, sizeof(double));
    assert_true(c.drive.force[0] != c.scene.body_force[0]);
    printf("# bodies_channel_2d.yaml with the flow-rate drive: 200 steps, t = %.6g s, mean velocity "
           "%.9g m/s, body force %.9g m/s^2: C and %s byte-identical\n", c.t, c.drive.mean,
           c.drive.force[0], cand_name);
    sl_sim_destroy(&c);
    sl_sim_destroy(&cl);
}

/* 200 steps of the bodies' channel with the pair form of the kernel correction: the factor
 * pass records the hits the force pass replays on the C backend */
static const char *const pair_override[] = {"numerics.kernel_correction=pair"};

static void test_pair_correction_bodies_channel_2d(void **st)
{
    if (!have_cl) skip();
    sl_sim c, cl;
    run_steps_set("bodies_channel_2d.yaml", SL_BACKEND_C, 200, pair_override, 1, &c);
    run_steps_set("bodies_channel_2d.yaml", candidate, 200, pair_override, 1, &cl);
    assert_int_equal(c.model.kernel_corr, SL_KC_PAIR);
    assert_same_runs(&c, &cl, "bodies_channel_2d.yaml with kernel_correction: pair");
    printf("# bodies_channel_2d.yaml with kernel_correction: pair: 200 steps, t = %.6g s: C and %s "
           "byte-identical\n", c.t, cand_name);
    sl_sim_destroy(&c);
    sl_sim_destroy(&cl);
}

static void test_shifting_dam_break_2d(void **s) { compare_scene_shifting("dam_break_2d.yaml"); }
static void test_shifting_bodies_channel_2d(void **s) { compare_scene_shifting("bodies_channel_2d.yaml"); }

static void test_repeat_same_backend(void **state)
{
    const int kinds[2] = {SL_BACKEND_C, candidate};
    for (int k = 0; k < 2; k++) {
        if (k == 1 && !have_cl) {
            printf("# %s repeat skipped: no %s device\n", cand_name, cand_name);
            continue;
        }
        sl_sim a, b;
        run_steps("dam_break_2d.yaml", kinds[k], 200, &a);
        run_steps("dam_break_2d.yaml", kinds[k], 200, &b);
        assert_same_runs(&a, &b, "a repeated run");
        printf("# dam_break_2d on %s twice: byte-identical\n", a.b->name);
        sl_sim_destroy(&a);
        sl_sim_destroy(&b);
    }
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* every .yaml file of cases/, sorted; returns the count (names are malloc'ed) */
static int list_scenes(char **names, int max)
{
    char dir[1024];
    snprintf(dir, sizeof(dir), "%s/cases", tu_source_dir());
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)) && n < max) {
        size_t len = strlen(e->d_name);
        if (len > 5 && !strcmp(e->d_name + len - 5, ".yaml")) names[n++] = strdup(e->d_name);
    }
    if (d) closedir(d);
    qsort(names, (size_t)n, sizeof(*names), by_name);
    return n;
}

static int pick_candidate(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "opencl")) {
        have_cl = tu_have_opencl();
        if (have_cl < 0) return 1;
        if (!have_cl) printf("# SKIP: the C-vs-OpenCL comparisons need an OpenCL device; none found\n");
        return 0;
    }
    if (!strcmp(argv[1], "cuda")) {
        candidate = SL_BACKEND_CUDA;
        cand_name = "CUDA";
#ifdef SLUICE_HAVE_CUDA
        char why[256];
        if (sl_cuda_device_count(why, sizeof(why)) == 0) {
            printf("# SKIP: the C-vs-CUDA comparisons need a CUDA device; none here (%s)\n", why);
            return 77;
        }
        have_cl = 1;
        return 0;
#else
        printf("# SKIP: this build has no CUDA backend (nvcc not found at configure time)\n");
        return 77;
#endif
    }
    fprintf(stderr, "usage: test_bitequal [opencl|cuda]\n");
    return 2;
}

#define SL_MAX_TESTS 96
static const char *const ci_scenes[] = {"dam_break_2d.yaml", "poiseuille_2d.yaml",
    "hydrostatic_2d.yaml", "dam_break_3d.yaml", "channel_hb_2d.yaml", "pipe_newtonian_3d.yaml",
    "pipe_cmc_3d.yaml", "bench_dam_break_2d.yaml", "bodies_channel_2d.yaml"};

int main(int argc, char **argv)
{
    int rc = pick_candidate(argc, argv);
    if (rc) return rc;
    struct CMUnitTest tests[SL_MAX_TESTS] = {
        cmocka_unit_test(test_drive_bodies_channel_2d),
        cmocka_unit_test(test_2d_wendland_artificial_f32),
        cmocka_unit_test(test_2d_cubic_laminar_periodic_f32),
        cmocka_unit_test(test_3d_cubic_laminar_periodic_f32),
        cmocka_unit_test(test_3d_wendland_artificial_f32),
        cmocka_unit_test(test_2d_wendland_laminar_f64),
        cmocka_unit_test(test_3d_wendland_artificial_f64),
        cmocka_unit_test(test_2d_hbp_f32),
        cmocka_unit_test(test_2d_mdbc_laminar_f32),
        cmocka_unit_test(test_2d_hbp_mdbc_f64),
        cmocka_unit_test(test_3d_hbp_mdbc_f32),
        cmocka_unit_test(test_3d_mdbc_artificial_f64),
        cmocka_unit_test(test_2d_corr_steep_f32),
        cmocka_unit_test(test_3d_steep_f64),
        cmocka_unit_test(test_3d_hbp_corr_mdbc_f32),
        cmocka_unit_test(test_2d_pair_mdbc_periodic_f32),
        cmocka_unit_test(test_3d_pair_hbp_mdbc_f64),
        cmocka_unit_test(test_3d_pair_vlist_periodic_f32),
        cmocka_unit_test(test_3d_pair_mid_f32),
        cmocka_unit_test(test_bodies_2d_pair_mdbc_f32),
        cmocka_unit_test(test_pair_correction_bodies_channel_2d),
        cmocka_unit_test(test_3d_wide_laminar_f32),
        cmocka_unit_test(test_3d_mid_hbp_periodic_f32),
        cmocka_unit_test(test_3d_wide_hbp_f64),
        cmocka_unit_test(test_2d_vlist_artificial_f32),
        cmocka_unit_test(test_2d_vlist_hbp_mdbc_periodic_f64),
        cmocka_unit_test(test_3d_vlist_laminar_periodic_grow_f32),
        cmocka_unit_test(test_3d_vlist_hbp_mdbc_cells_h_f32),
        cmocka_unit_test(test_3d_vlist_wide_f64),
        cmocka_unit_test(test_2d_cells_h_laminar_periodic_f32),
        cmocka_unit_test(test_3d_cells_h_hbp_mdbc_f32),
        cmocka_unit_test(test_3d_cells_h_artificial_periodic_f64),
        cmocka_unit_test(test_bodies_2d_artificial_f32),
        cmocka_unit_test(test_bodies_2d_hbp_mdbc_f64),
        cmocka_unit_test(test_bodies_3d_laminar_f32),
        cmocka_unit_test(test_bodies_3d_mdbc_f64),
        cmocka_unit_test(test_bodies_2d_laminar_mdbc_f32),
        cmocka_unit_test(test_bodies_2d_vlist_mdbc_f32),
        cmocka_unit_test(test_bodies_3d_vlist_hbp_mdbc_f32),
        cmocka_unit_test(test_bodies_2d_hbp_dbc_f32),
        cmocka_unit_test(test_verlet_list_dam_break_2d),
        cmocka_unit_test(test_verlet_list_bodies_channel_2d),
        cmocka_unit_test(test_verlet_list_pipe_cmc_3d),
        cmocka_unit_test(test_2d_shift_mdbc_laminar_f32),
        cmocka_unit_test(test_3d_shift_vlist_artificial_f64),
        cmocka_unit_test(test_shifting_dam_break_2d),
        cmocka_unit_test(test_shifting_bodies_channel_2d),
    };
    int nt = 0;
    while (tests[nt].test_func) nt++;   /* the unit tests above; the scenes follow */
    char *scenes[64];
    const char *all = getenv("SLUICE_BITEQUAL_ALL_SCENES");
    int nscenes;
    if (candidate == SL_BACKEND_CUDA || (all && strcmp(all, "0"))) {
        nscenes = list_scenes(scenes, 64);
        if (nscenes == 0) {
            fprintf(stderr, "test_bitequal: no scene in %s/cases (set SLUICE_SOURCE_DIR to the "
                    "checkout)\n", tu_source_dir());
            return 1;
        }
    } else {
        nscenes = (int)(sizeof(ci_scenes) / sizeof(ci_scenes[0]));
        for (int k = 0; k < nscenes; k++) scenes[k] = strdup(ci_scenes[k]);
    }
    for (int k = 0; k < nscenes && nt < SL_MAX_TESTS - 1; k++)
        tests[nt++] = (struct CMUnitTest)cmocka_unit_test_prestate(test_run_scene, scenes[k]);
    for (int k = 0; k < nt; k++)
        if (tests[k].test_func == test_run_scene) tests[k].name = (const char *)tests[k].initial_state;
    tests[nt++] = (struct CMUnitTest)cmocka_unit_test(test_repeat_same_backend);
    rc = tu_run_group(candidate == SL_BACKEND_CUDA ? "bitequal_cuda" : "bitequal_opencl", tests,
                      (size_t)nt, NULL, NULL);
    for (int k = 0; k < nscenes; k++) free(scenes[k]);
    return rc;
}
