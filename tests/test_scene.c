/* test_scene.c: sl_scene_load on the shipped cases, defaults, overrides and malformed scenes
 * (tests/scenes/bad_*.yaml: each must fail naming the file, the line and the key). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sluice/scene.h"
#include "params.h"

#define ERRLEN 1024

static void path_of(char *buf, size_t len, const char *rel)
{
    snprintf(buf, len, "%s/%s", SL_TEST_SOURCE_DIR, rel);
}

/* Loads rel (relative to the source tree) with overrides; returns sl_scene_load's result. */
static int load(const char *rel, const char *const *ov, int n, sl_scene *s, char *err)
{
    char path[1024];
    path_of(path, sizeof path, rel);
    return sl_scene_load(path, ov, n, s, err, ERRLEN);
}

static void load_ok(const char *rel, const char *const *ov, int n, sl_scene *s)
{
    char err[ERRLEN];
    int rc = load(rel, ov, n, s, err);
    if (rc != 0) print_error("%s: unexpected error: %s\n", rel, err);
    assert_int_equal(rc, 0);
}

/* Fails, and err contains every one of the NULL-terminated substrings. */
static void expect_error(const char *rel, const char *const *ov, int n, const char *const *subs)
{
    sl_scene s;
    char err[ERRLEN];
    assert_int_not_equal(load(rel, ov, n, &s, err), 0);
    assert_null(strchr(err, '\n'));
    for (int i = 0; subs[i]; i++) {
        if (!strstr(err, subs[i])) print_error("message '%s' lacks '%s'\n", err, subs[i]);
        assert_non_null(strstr(err, subs[i]));
    }
}

/* ---- shipped cases ---- */
/* the migration case starts from the steady profile with the circle at the fluid's velocity
 * there, u(y) = f (R^2 - y^2) / (2 nu), and c0 is 10 u_max (bench/results/migration_2d) */
static void test_migration_2d(void **state)
{
    sl_scene s;
    load_ok("cases/migration_2d.yaml", NULL, 0, &s);
    assert_int_equal(s.n_pieces, 1);
    assert_true(s.pieces[0].initial_steady);
    assert_int_equal(s.n_solids, 1);
    const double R = 0.02, y = s.solids[0].centre[1];
    double u = s.body_force[0] * (R * R - y * y) / (2.0 * s.nu), umax = s.body_force[0] * R * R / (2.0 * s.nu);
    assert_true(fabs(s.solids[0].velocity[0] / u - 1.0) < 1e-3);
    assert_true(fabs(s.c0 / (10.0 * umax) - 1.0) < 0.01);
    assert_true(fabs(s.solids[0].density - s.rho0) < 1e-9);   /* neutrally buoyant */
    assert_true(s.shifting == 2.0);   /* holds the base flow (bench/results/migration_2d) */
    /* the flow-rate drive holds Re = U D / nu = 350, with U the mean velocity of the force */
    assert_true(s.drive && fabs(s.mean_velocity * 0.04 / s.nu / 350.0 - 1.0) < 1e-6);
    assert_true(fabs(s.body_force[0] * 0.04 * 0.04 / (12.0 * s.nu) / s.mean_velocity - 1.0) < 2e-3);
}

static void test_dam_break_2d(void **state)
{
    sl_scene s;
    load_ok("cases/dam_break_2d.yaml", NULL, 0, &s);
    assert_int_equal(s.dim, 2);
    assert_string_equal(s.name, "dam_break_2d");
    assert_true(s.dp == 0.01 && s.h_over_dp == 1.3 && s.rho0 == 1000.0 && s.c0 == 35.0);
    assert_true(s.gravity[0] == 0.0 && s.gravity[1] == -9.81 && s.gravity[2] == 0.0);
    assert_true(s.domain_lo[0] == -0.05 && s.domain_hi[1] == 1.2 && s.domain_hi[2] == 0.0);
    assert_true(s.alpha == 0.1 && s.delta == 0.1 && s.cfl == 0.2 && s.nu == 1.0e-6);
    assert_true(s.t_end == 1.0 && s.output_interval == 0.05 && s.rho_tol == 0.15);
    assert_int_equal(s.kernel, SL_KERNEL_WENDLAND);
    assert_int_equal(s.visc, SL_VISC_ARTIFICIAL);
    assert_int_equal(s.n_pieces, 2);
    assert_int_equal(s.pieces[0].kind, SL_PIECE_BOX);
    assert_int_equal(s.pieces[0].layers, 3);
    assert_int_equal(s.pieces[0].open_top, 1);
    assert_true(s.pieces[0].hi[0] == 1.6 && s.pieces[0].hi[1] == 1.0);
    assert_int_equal(s.pieces[1].kind, SL_PIECE_FLUID_BLOCK);
    assert_true(s.pieces[1].hi[0] == 0.4 && s.pieces[1].hi[1] == 0.3);
    assert_true(s.pieces[0].line > 0 && s.pieces[1].line == s.pieces[0].line + 1);
}

static void test_dam_break_3d(void **state)
{
    sl_scene s;
    load_ok("cases/dam_break_3d.yaml", NULL, 0, &s);
    assert_int_equal(s.dim, 3);
    assert_true(s.dp == 0.02 && s.gravity[2] == -9.81 && s.domain_hi[2] == 0.9);
    assert_int_equal(s.n_pieces, 2);
    assert_true(s.pieces[0].hi[2] == 0.6 && s.pieces[1].hi[1] == 0.6 && s.pieces[1].hi[2] == 0.3);
}

/* the DualSPHysics benchmark: a tank, a water column and a square obstacle */
static void test_bench_dam_break_3d(void **state)
{
    sl_scene s;
    load_ok("cases/bench_dam_break_3d.yaml", NULL, 0, &s);
    assert_true(s.dim == 3 && s.dp == 0.0085 && s.c0 == 33.7 && s.h_over_dp == 1.7320508);
    assert_int_equal(s.kernel, SL_KERNEL_CUBIC);
    assert_int_equal(s.integrator, SL_INTEG_VERLET);
    assert_int_equal(s.walls, SL_WALL_DBC);
    assert_int_equal(s.n_pieces, 3);
    const sl_piece *o = &s.pieces[2];
    assert_int_equal(o->kind, SL_PIECE_OBSTACLE);
    assert_int_equal(o->layers, 1);
    assert_true(o->lo[0] == 0.9 && o->lo[1] == 0.24 && o->lo[2] == 0.0);
    assert_true(o->hi[0] == 1.02 && o->hi[1] == 0.36 && o->hi[2] == 0.45);
    assert_true(o->line == s.pieces[1].line + 1);
}

static void test_poiseuille_2d(void **state)
{
    sl_scene s;
    load_ok("cases/poiseuille_2d.yaml", NULL, 0, &s);
    assert_int_equal(s.dim, 2);
    assert_true(s.periodic[0] == 1 && s.periodic[1] == 0);
    assert_int_equal(s.visc, SL_VISC_LAMINAR);
    assert_true(s.dp == 5.0e-5 && s.body_force[0] == 2.0e-4 && s.c0 == 0.001);
    assert_int_equal(s.n_pieces, 1);
    const sl_piece *p = &s.pieces[0];
    assert_int_equal(p->kind, SL_PIECE_CHANNEL);
    assert_true(p->lo[1] == 0.0 && p->hi[1] == 0.001 && p->fill == 1 && p->layers == 3);
    assert_true(p->lo[0] == s.domain_lo[0] && p->hi[0] == s.domain_hi[0]);
}

static void test_hydrostatic_2d(void **state)
{
    sl_scene s;
    load_ok("cases/hydrostatic_2d.yaml", NULL, 0, &s);
    assert_true(s.dim == 2 && s.dp == 0.02 && s.c0 == 25.0 && s.alpha == 0.05);
    assert_true(s.t_end == 5.0 && s.output_interval == 0.25);
    assert_int_equal(s.n_pieces, 2);
    assert_true(s.pieces[1].hi[1] == 0.5);
}

/* ---- defaults ---- */
static void test_defaults(void **state)
{
    sl_scene s;
    load_ok("tests/scenes/minimal.yaml", NULL, 0, &s);
    assert_string_equal(s.name, "minimal");
    assert_non_null(strstr(s.path, "tests/scenes/minimal.yaml"));
    assert_true(s.nu == 1.0e-6 && s.h_over_dp == 1.3 && s.alpha == 0.01 && s.delta == 0.1);
    assert_true(s.cfl == 0.2 && s.viscous_dt_coef == 0.125 && s.rho_tol == 0.1);
    assert_true(fabs(s.output_interval - 1.0 / 20.0) < 1e-15);
    assert_int_equal(s.kernel, SL_KERNEL_WENDLAND);
    assert_int_equal(s.visc, SL_VISC_ARTIFICIAL);
    assert_int_equal(s.integrator, SL_INTEG_SYMPLECTIC);
    assert_int_equal(s.verlet_steps, 40);
    assert_int_equal(s.float64, 0);
    assert_int_equal(s.backend, SL_BACKEND_DEFAULT);
    assert_int_equal(s.platform, -1);
    assert_int_equal(s.device, -1);
    for (int a = 0; a < 3; a++) {
        assert_true(s.gravity[a] == 0.0 && s.body_force[a] == 0.0);
        assert_int_equal(s.periodic[a], 0);
    }
    assert_int_equal(s.pieces[0].layers, 3);
    assert_int_equal(s.pieces[0].open_top, 0);
    /* the newer keys: Newtonian fluid, DBC walls, no analysis */
    assert_int_equal(s.rheology.on, 0);
    assert_int_equal(s.walls, SL_WALL_DBC);
    assert_int_equal(s.reference, SL_REF_NONE);
    assert_true(s.average_from == 0.75 * s.t_end);
    assert_int_equal(s.bins, 40);
}

/* ---- rheology, mDBC, pipe, analysis ---- */
static void test_pipe_hb_3d(void **state)
{
    sl_scene s;
    load_ok("tests/scenes/good_pipe_3d.yaml", NULL, 0, &s);
    const sl_rheology *r = &s.rheology;
    assert_int_equal(r->on, 1);
    assert_true(r->k == 0.5 && r->n == 0.6 && r->tau_y == 2.0 && r->m == 1000.0 && r->mu_max == 100.0);
    assert_int_equal(s.visc, SL_VISC_LAMINAR); /* the default with fluid.rheology */
    assert_int_equal(s.walls, SL_WALL_MDBC);
    assert_int_equal(s.reference, SL_REF_HERSCHEL_BULKLEY);
    assert_true(s.average_from == 1.5);
    assert_int_equal(s.bins, 25);
    assert_int_equal(s.n_pieces, 1);
    const sl_piece *p = &s.pieces[0];
    assert_int_equal(p->kind, SL_PIECE_PIPE);
    assert_true(p->centre[0] == 0.0 && p->centre[1] == 0.0 && p->centre[2] == 0.0);
    assert_true(p->radius == 0.005 && p->layers == 3 && p->fill == 1);
    assert_true(p->lo[0] == s.domain_lo[0] && p->hi[0] == s.domain_hi[0]);
    for (int a = 1; a < 3; a++) /* wall square: centre +- (R + layers dp) = +- 0.0065 */
        assert_true(fabs(p->lo[a] + 0.0065) < 1e-15 && fabs(p->hi[a] - 0.0065) < 1e-15);
    /* an off-axis centre lands in centre[1], centre[2]; defaults of layers and fill */
    load_ok("tests/scenes/good_pipe_block.yaml", NULL, 0, &s);
    p = &s.pieces[0];
    assert_true(p->fill == 0 && p->layers == 3);
    assert_true(p->centre[0] == 0.0 && p->centre[1] == 0.001 && p->centre[2] == -0.0005);
    assert_true(fabs(p->lo[1] + 0.0055) < 1e-15 && fabs(p->hi[1] - 0.0075) < 1e-15);
    assert_true(fabs(p->lo[2] + 0.007) < 1e-15 && fabs(p->hi[2] - 0.006) < 1e-15);
    assert_int_equal(s.rheology.on, 0);
    assert_int_equal(s.visc, SL_VISC_ARTIFICIAL);
}

static void test_channel_bingham_2d(void **state)
{
    sl_scene s;
    load_ok("tests/scenes/good_channel_bingham_2d.yaml", NULL, 0, &s);
    const sl_rheology *r = &s.rheology;
    assert_int_equal(r->on, 1);
    /* flow_index defaults to 1 (Bingham) */
    assert_true(r->k == 0.1 && r->n == 1.0 && r->tau_y == 1.0 && r->m == 1000.0 && r->mu_max == 50.0);
    assert_int_equal(s.walls, SL_WALL_MDBC);
    assert_int_equal(s.reference, SL_REF_BINGHAM);
    assert_true(s.average_from == 0.75 * 2.0);
    assert_int_equal(s.bins, 40);
    assert_int_equal(s.pieces[0].kind, SL_PIECE_CHANNEL);
}

/* overrides reach nested keys (three-level paths), creating absent mappings */
static void test_override_nested(void **state)
{
    sl_scene s;
    const char *pipe = "tests/scenes/good_pipe_3d.yaml";
    load_ok(pipe, (const char *[]){"fluid.rheology.flow_index=0.8", "numerics.walls=dbc",
                                   "analysis.bins=10", "analysis.average_from=0.5"}, 4, &s);
    assert_true(s.rheology.n == 0.8 && s.rheology.k == 0.5 && s.rheology.tau_y == 2.0);
    assert_int_equal(s.walls, SL_WALL_DBC);
    assert_true(s.bins == 10 && s.average_from == 0.5);
    /* fluid.rheology and analysis absent from the file: created by the override */
    load_ok("tests/scenes/minimal.yaml", (const char *[]){"fluid.rheology.consistency=0.2",
            "fluid.rheology.max_viscosity=3", " fluid . rheology . flow_index = 1.5 ",
            "analysis.bins=7"}, 4, &s);
    assert_int_equal(s.rheology.on, 1);
    assert_true(s.rheology.k == 0.2 && s.rheology.mu_max == 3.0 && s.rheology.n == 1.5);
    assert_int_equal(s.visc, SL_VISC_LAMINAR);
    assert_int_equal(s.bins, 7);
    /* validated like file values, at line 0 */
    expect_error(pipe, (const char *[]){"fluid.rheology.flow_index=9"}, 1,
                 (const char *[]){"good_pipe_3d.yaml:0: fluid.rheology.flow_index: ", "<= 3", NULL});
    expect_error("tests/scenes/minimal.yaml", (const char *[]){"fluid.rheology.consistency=1"}, 1,
                 (const char *[]){"minimal.yaml:0: fluid.rheology.max_viscosity: ", "missing", NULL});
    expect_error("tests/scenes/minimal.yaml", (const char *[]){"analysis.bins=1"}, 1,
                 (const char *[]){"minimal.yaml:0: analysis.bins: ", ">= 2", NULL});
    /* a cross-check fed by an override is reported at the key it names */
    expect_error("tests/scenes/good_channel_bingham_2d.yaml",
                 (const char *[]){"fluid.rheology.flow_index=0.6"}, 1,
                 (const char *[]){"good_channel_bingham_2d.yaml:20: analysis.reference: ",
                                  "flow_index 1 (got 0.6)", NULL});
    /* path errors */
    expect_error(pipe, (const char *[]){"fluid.rheology.bogus=1"}, 1,
                 (const char *[]){"override 'fluid.rheology.bogus=1': ", "fluid.rheology.bogus: unknown key",
                                  "consistency, flow_index", NULL});
    expect_error(pipe, (const char *[]){"fluid.rheology=1"}, 1,
                 (const char *[]){"override 'fluid.rheology=1': ", "is a section", NULL});
    expect_error(pipe, (const char *[]){"fluid.density.x=1"}, 1,
                 (const char *[]){"override 'fluid.density.x=1': ", "fluid.density is a value", NULL});
    expect_error(pipe, (const char *[]){"fluid.rheo.k=1"}, 1,
                 (const char *[]){"override 'fluid.rheo.k=1': ", "fluid.rheo: unknown key", "rheology", NULL});
    expect_error(pipe, (const char *[]){"fluid..k=1"}, 1, (const char *[]){"override 'fluid..k=1': ", NULL});
    expect_error(pipe, (const char *[]){"a.b.c.d.e=1"}, 1, (const char *[]){"override 'a.b.c.d.e=1': ", NULL});
    expect_error(pipe, (const char *[]){"analysis=1"}, 1,
                 (const char *[]){"override 'analysis=1': ", "analysis is a section", NULL});
    expect_error(pipe, (const char *[]){"bogus=1"}, 1,
                 (const char *[]){"override 'bogus=1': ", "analysis, geometry", NULL});
}

/* ---- overrides ---- */
static void test_override_dp(void **state)
{
    sl_scene s;
    const char *ov[] = {"numerics.dp=0.02"};
    load_ok("cases/hydrostatic_2d.yaml", (const char *[]){"numerics.dp=0.01"}, 1, &s);
    assert_true(s.dp == 0.01);
    load_ok("cases/dam_break_3d.yaml", (const char *[]){"numerics.dp=0.03"}, 1, &s);
    assert_true(s.dp == 0.03);
    load_ok("tests/scenes/minimal.yaml", (const char *[]){"numerics.dp=0.01"}, 1, &s);
    assert_true(s.dp == 0.01);
    /* dam_break_2d's domain leaves 0.05 m outside the tank: 3 layers of 0.02 m do not fit */
    expect_error("cases/dam_break_2d.yaml", ov, 1,
                 (const char *[]){"dam_break_2d.yaml:", "geometry[0].box: ", "wall layers", NULL});
}

static void test_override_kinds(void **state)
{
    sl_scene s;
    const char *ov[] = {"run.end_time=0.5", "backend.type=c", "forces.gravity=[0, -1.5]",
                        "numerics.kernel = cubic_spline", "name=renamed", "numerics.precision=float64"};
    load_ok("cases/dam_break_2d.yaml", ov, 6, &s);
    assert_true(s.t_end == 0.5 && s.output_interval == 0.05);
    assert_int_equal(s.backend, SL_BACKEND_C);
    assert_true(s.gravity[0] == 0.0 && s.gravity[1] == -1.5);
    assert_int_equal(s.kernel, SL_KERNEL_CUBIC);
    assert_string_equal(s.name, "renamed");
    assert_int_equal(s.float64, 1);
    /* the last override of a key wins */
    load_ok("tests/scenes/minimal.yaml", (const char *[]){"numerics.dp=0.01", "numerics.dp=0.025"}, 2, &s);
    assert_true(s.dp == 0.025);
    /* a section absent from the file is created */
    load_ok("tests/scenes/minimal.yaml", (const char *[]){"backend.device=1", "forces.body_force=[1, 0]"}, 2, &s);
    assert_int_equal(s.device, 1);
    assert_true(s.body_force[0] == 1.0);
}

/* numerics.shifting: off by default; the free-surface threshold defaults by dimension and is
 * refused without shifting or at the dimension (where every particle would count as surface) */
static void test_shifting_keys(void **state)
{
    sl_scene s;
    load_ok("cases/dam_break_2d.yaml", NULL, 0, &s);
    assert_true(s.shifting == 0.0);
    load_ok("cases/dam_break_2d.yaml", (const char *[]){"numerics.shifting=2"}, 1, &s);
    assert_true(s.shifting == 2.0 && s.shifting_free_surface == 1.5);
    load_ok("cases/dam_break_3d.yaml", (const char *[]){"numerics.shifting=1"}, 1, &s);
    assert_true(s.shifting_free_surface == 2.75);
    const char *f = "cases/dam_break_2d.yaml";
    expect_error(f, (const char *[]){"numerics.shifting_free_surface=1"}, 1,
                 (const char *[]){"numerics.shifting_free_surface", "numerics.shifting > 0", NULL});
    expect_error(f, (const char *[]){"numerics.shifting=-1"}, 1,
                 (const char *[]){"numerics.shifting: ", "must be >= 0", NULL});
    expect_error(f, (const char *[]){"numerics.shifting=1", "numerics.shifting_free_surface=2"}, 2,
                 (const char *[]){"numerics.shifting_free_surface: ", "must be < 2", NULL});
}

/* forces.mean_velocity switches the flow-rate drive on; its response time defaults to 0.1 s */
static void test_drive_keys(void **state)
{
    sl_scene s;
    load_ok("cases/channel_newtonian_2d.yaml", NULL, 0, &s);
    assert_int_equal(s.drive, 0);
    load_ok("cases/channel_newtonian_2d.yaml", (const char *[]){"forces.mean_velocity=0.01"}, 1, &s);
    assert_true(s.drive == 1 && s.mean_velocity == 0.01 && s.mean_velocity_time == 0.1);
    load_ok("cases/channel_newtonian_2d.yaml",
            (const char *[]){"forces.mean_velocity=-0.02", "forces.mean_velocity_time=0.5",
                             "forces.body_force=[0,0]"}, 3, &s);
    assert_true(s.drive == 1 && s.mean_velocity == -0.02 && s.mean_velocity_time == 0.5);
    expect_error("cases/channel_newtonian_2d.yaml", (const char *[]){"forces.mean_velocity=fast"}, 1,
                 (const char *[]){"forces.mean_velocity: ", NULL});
    expect_error("cases/channel_newtonian_2d.yaml", (const char *[]){"forces.mean_velocity=0.3"}, 1,
                 (const char *[]){"forces.mean_velocity: ", "below fluid.sound_speed = 0.25", NULL});
}

/* numerics.kernel_correction: true is the particle form, and pair and false are taken */
static void test_kernel_correction_keys(void **state)
{
    sl_scene s;
    const char *f = "cases/channel_newtonian_2d.yaml";
    load_ok(f, NULL, 0, &s);
    assert_int_equal(s.kernel_correction, SL_KC_PARTICLE);
    static const char *const ov[4] = {"numerics.kernel_correction=pair",
                                      "numerics.kernel_correction=particle",
                                      "numerics.kernel_correction=false",
                                      "numerics.kernel_correction=true"};
    static const int want[4] = {SL_KC_PAIR, SL_KC_PARTICLE, SL_KC_NONE, SL_KC_PARTICLE};
    for (int k = 0; k < 4; k++) {
        load_ok(f, &ov[k], 1, &s);
        assert_int_equal(s.kernel_correction, want[k]);
    }
    expect_error(f, (const char *[]){"numerics.kernel_correction=both"}, 1,
                 (const char *[]){"numerics.kernel_correction: ", "true, false, pair, particle",
                                  "(got 'both')", NULL});
}

static void test_override_errors(void **state)
{
    const char *f = "cases/dam_break_2d.yaml";
    expect_error(f, (const char *[]){"numerics.bogus=1"}, 1,
                 (const char *[]){"override 'numerics.bogus=1': ", "numerics.bogus", "unknown key", "dp", NULL});
    expect_error(f, (const char *[]){"numerics.dp"}, 1, (const char *[]){"override 'numerics.dp': ", NULL});
    expect_error(f, (const char *[]){"a.b.c=1"}, 1, (const char *[]){"override 'a.b.c=1': ", NULL});
    expect_error(f, (const char *[]){"=1"}, 1, (const char *[]){"override '=1': ", NULL});
    expect_error(f, (const char *[]){"solver.dp=1"}, 1, (const char *[]){"override 'solver.dp=1': ", "solver", NULL});
    expect_error(f, (const char *[]){"geometry=1"}, 1, (const char *[]){"override 'geometry=1': ", NULL});
    expect_error(f, (const char *[]){"numerics=1"}, 1, (const char *[]){"override 'numerics=1': ", NULL});
    /* an overridden value is validated like one in the file (reported at line 0) */
    expect_error(f, (const char *[]){"numerics.dp=-1"}, 1,
                 (const char *[]){"dam_break_2d.yaml:0: numerics.dp: ", "must be > 0", NULL});
    expect_error(f, (const char *[]){"backend.type=hip"}, 1,
                 (const char *[]){":0: backend.type: ", "cuda", NULL});
    expect_error(f, (const char *[]){"forces.gravity=[0]"}, 1,
                 (const char *[]){":0: forces.gravity: ", "list of 2", NULL});
    expect_error(f, (const char *[]){"numerics.dp=nan"}, 1, (const char *[]){":0: numerics.dp: ", "finite", NULL});
}

/* ---- malformed scenes ---- */
typedef struct bad_case { const char *file; const char *where; const char *what; } bad_case;

static const bad_case BAD[] = {
    {"bad_unknown_key", ":11: numerics.dpp: ", "unknown key (allowed: dp, h_over_dp"},
    {"bad_unknown_piece_key", ":14: geometry[0].box.lyers: ", "unknown key (allowed: min, max, layers"},
    {"bad_unknown_section", ":13: output: ", "unknown key"},
    {"bad_type_dp", ":10: numerics.dp: ", "must be a number (got 'fine')"},
    {"bad_quoted_number", ":10: numerics.dp: ", "must be a number"},
    {"bad_trailing_junk", ":10: numerics.dp: ", "must be a number"},
    {"bad_missing_density", ":6: fluid.density: ", "missing"},
    {"bad_missing_section", ":2: run: ", "missing"},
    {"bad_negative_dp", ":10: numerics.dp: ", "must be > 0 (got -0.01)"},
    {"bad_h_over_dp", ":11: numerics.h_over_dp: ", "h must not be smaller than dp"},
    {"bad_block_outside", ":15: geometry[1].fluid_block: ", "fluid block outside the domain"},
    {"bad_overlap", ":9: geometry[1].fluid_block: ", "its fluid overlaps geometry[0].box"},
    {"bad_overlap_fluid", ":9: geometry[1].fluid_block: ", "overlaps geometry[2].fluid_block"},
    {"bad_box_walls", ":14: geometry[0].box: ", "outside the domain"},
    {"bad_list_length", ":4: domain.min: ", "list of 2 numbers (got 3 entries)"},
    {"bad_nan", ":7: fluid.density: ", "must be a finite number"},
    {"bad_inf", ":8: fluid.sound_speed: ", "must be a finite number"},
    {"bad_syntax", ":11: ", "did not find expected key"},
    {"bad_bool", ":14: geometry[0].box.open_top: ", "true or false"},
    {"bad_integer", ":14: geometry[0].box.layers: ", "integer"},
    {"bad_layers_range", ":14: geometry[0].box.layers: ", "<= 8"},
    {"bad_duplicate_key", ":9: fluid.density: ", "duplicate key (first given at line 7)"},
    {"bad_enum", ":11: numerics.kernel: ", "wendland, cubic_spline"},
    {"bad_piece_kind", ":15: geometry[1].sphere: ", "allowed: box, fluid_block, channel, pipe, obstacle"},
    {"bad_piece_two_kinds", ":15: geometry[1]: ", "exactly one key"},
    {"bad_output_interval", ":13: run.output_interval: ", "run.end_time"},
    {"bad_too_many_particles", ":10: numerics.dp: ", "would make ~1.6e+11 particles (limit 2147483647 = 2^31-1"},
    {"bad_dimensions", ":2: dimensions: ", "2 or 3"},
    {"bad_piece_max", ":15: geometry[1].fluid_block.max: ", "must be > min"},
    {"bad_empty_geometry", ":13: geometry: ", "at least one piece"},
    {"bad_two_documents", ":17: ", "one YAML document"},
    {"bad_empty", ":1: ", "empty"},
    {"bad_periodic_short", ":6: domain.periodic: ", "periodic axis x needs length >= 3*2h = 0.156"},
    {"bad_periodic_multiple", ":6: domain.periodic: ", "integer multiple of numerics.dp"},
    {"bad_channel_not_periodic", ":15: geometry[0].channel: ", "domain.periodic[0]"},
    {"bad_channel_3d", ":15: geometry[0].channel: ", "2D only"},
    {"bad_rheology_no_consistency", ":10: fluid.rheology.consistency: ", "missing (required)"},
    {"bad_rheology_flow_index", ":12: fluid.rheology.flow_index: ", "must be <= 3 (got 5)"},
    {"bad_rheology_papanastasiou", ":13: fluid.rheology.papanastasiou: ", "> 0 when yield_stress > 0"},
    {"bad_rheology_max_viscosity", ":12: fluid.rheology.max_viscosity: ", ">= consistency = 0.1"},
    {"bad_rheology_viscosity", ":10: fluid.viscosity: ", "either fluid.viscosity (Newtonian) or fluid.rheology"},
    {"bad_rheology_artificial", ":17: numerics.viscosity: ", "must be laminar with fluid.rheology"},
    {"bad_rheology_unknown_key", ":12: fluid.rheology.yeld_stress: ",
     "unknown key (allowed: consistency, flow_index, yield_stress, papanastasiou, max_viscosity)"},
    {"bad_walls", ":14: numerics.walls: ", "must be one of: dbc, mdbc (got 'mbdc')"},
    {"bad_pipe_2d", ":15: geometry[0].pipe: ", "3D only"},
    {"bad_pipe_not_periodic", ":15: geometry[0].pipe: ", "domain.periodic [true, false, false]"},
    {"bad_pipe_outside", ":15: geometry[0].pipe: ", "spans z in [-0.0055, 0.0075], outside the domain"},
    {"bad_pipe_diameter", ":15: geometry[0].pipe.diameter: ", "must be >= 4 numerics.dp"},
    {"bad_pipe_centre", ":15: geometry[0].pipe.centre: ", "list of 2 numbers (got 3 entries)"},
    {"bad_pipe_overlap", ":16: geometry[1].fluid_block: ", "overlaps geometry[0].pipe"},
    {"bad_pipe_fluid_overlap", ":15: geometry[0].pipe: ", "overlaps geometry[1].fluid_block"},
    {"bad_obstacle_overlap", ":10: geometry[2].obstacle: ", "overlaps geometry[1].fluid_block"},
    {"bad_obstacle_walls", ":10: geometry[2].obstacle: ", "overlaps geometry[0].box"},
    {"bad_obstacle_outside", ":10: geometry[2].obstacle: ",
     "obstacle outside the domain (y in [0, 0.8], domain [-0.1, 0.6])"},
    {"bad_obstacle_key", ":9: geometry[1].obstacle.layer: ", "unknown key (allowed: min, max, layers)"},
    {"bad_obstacle_layers", ":9: geometry[1].obstacle.layers: ", "must be >= 1 (got 0)"},
    {"bad_reference_bingham", ":23: analysis.reference: ", "bingham needs fluid.rheology.flow_index 1 (got 0.6)"},
    {"bad_reference_no_duct", ":9: analysis.reference: ", "exactly one channel or pipe piece"},
    {"bad_reference_body_force", ":17: analysis.reference: ", "forces.body_force along x only"},
    {"bad_drive_not_periodic", ":10: forces.mean_velocity: ", "flow periodic along x, but domain.periodic[0] is false"},
    {"bad_drive_time_alone", ":12: forces.mean_velocity_time: ", "give forces.mean_velocity too"},
    {"bad_drive_time", ":12: forces.mean_velocity_time: ", "must be > 0 (got 0)"},
    {"bad_average_from", ":19: analysis.average_from: ", "must be < run.end_time = 1 (got 1)"},
    {"bad_mass_underflow", ":7: fluid.density: ",
     "density x dp^dimensions (the particle mass) = 1e-315 is not a positive normal float64 number"},
    {"bad_viscous_dt_underflow", ":8: fluid.viscosity: ",
     "(the viscous time-step limit) = 8.45e-310 is not a positive normal float64 number"},
    {"bad_float32_range", ":7: fluid.density: ", "1e+39 is beyond the largest float32 number 3.40282e+38"},
    {"bad_dp_float32_underflow", ":6: numerics.dp: ",
     "0.01 h^2 (the kernels' distance guard eta^2) = 1.69e-40 is not a positive normal float32 number"},
};

static void test_bad_scenes(void **state)
{
    for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; i++) {
        char rel[256], where[256];
        snprintf(rel, sizeof rel, "tests/scenes/%s.yaml", BAD[i].file);
        snprintf(where, sizeof where, "%s.yaml%s", BAD[i].file, BAD[i].where);
        expect_error(rel, NULL, 0, (const char *[]){where, BAD[i].what, NULL});
    }
}

/* ---- regressions found by the fuzzer (tests/fuzz, docs/hardening.md) ---- */
static const bad_case FUZZ[] = {
    {"fuzz_tait_underflow", ":8: fluid.sound_speed: ",
     "sound_speed^2 x density / 7 (the Tait stiffness) = 0 is not a positive normal float32 number"},
    {"fuzz_hydrostatic_overflow", ":10: forces.gravity: ", "density x |gravity| x the domain's "
     "diagonal (the largest hydrostatic pressure) = inf is not a positive normal float64 number"},
};

static void test_fuzz_scenes(void **state)
{
    for (size_t i = 0; i < sizeof FUZZ / sizeof FUZZ[0]; i++) {
        char rel[256], where[256];
        snprintf(rel, sizeof rel, "tests/scenes/%s.yaml", FUZZ[i].file);
        snprintf(where, sizeof where, "%s.yaml%s", FUZZ[i].file, FUZZ[i].where);
        expect_error(rel, NULL, 0, (const char *[]){where, FUZZ[i].what, NULL});
    }
}

/* sl_scene_load_text fails naming where and why; err is one line */
static void expect_text_error(const char *text, size_t len, const char *const *ov, int n,
                              const char *const *subs)
{
    sl_scene s;
    char err[ERRLEN];
    assert_int_not_equal(sl_scene_load_text("t.yaml", text, len, ov, n, &s, err, sizeof err), 0);
    assert_null(strchr(err, '\n'));
    assert_null(strchr(err, '\r'));
    for (int i = 0; subs[i]; i++) {
        if (!strstr(err, subs[i])) print_error("message '%s' lacks '%s'\n", err, subs[i]);
        assert_non_null(strstr(err, subs[i]));
    }
}

/* ---- obstacles against the other pieces ---- */
/* a scene in dim dimensions with the given domain mapping and geometry list; geometry[i] is on
 * line 7 + i */
static size_t scene_text(char *buf, size_t len, int dim, const char *domain, const char *pieces)
{
    int n = snprintf(buf, len, "dimensions: %d\ndomain: %s\nfluid: {density: 1000, sound_speed: 30}"
                     "\nnumerics: {dp: 0.02}\nrun: {end_time: 0.1}\ngeometry:\n%s", dim, domain,
                     pieces);
    assert_true(n > 0 && (size_t)n < len);
    return (size_t)n;
}

static void expect_scene_ok(int dim, const char *domain, const char *pieces, sl_scene *s)
{
    char text[1024], err[ERRLEN];
    size_t n = scene_text(text, sizeof text, dim, domain, pieces);
    int rc = sl_scene_load_text("t.yaml", text, n, NULL, 0, s, err, sizeof err);
    if (rc != 0) print_error("unexpected error: %s\n", err);
    assert_int_equal(rc, 0);
}

static void expect_scene_error(int dim, const char *domain, const char *pieces, const char *where,
                               const char *what)
{
    char text[1024];
    size_t n = scene_text(text, sizeof text, dim, domain, pieces);
    expect_text_error(text, n, NULL, 0, (const char *[]){where, what, NULL});
}

/* an obstacle may touch the floor, another obstacle and stand above an open top, but not share
 * space with another obstacle or a wall */
static void test_obstacle_box(void **state)
{
    const char *dom = "{min: [-0.1, -0.1], max: [1.1, 1.1]}";
    sl_scene s;
    expect_scene_ok(2, dom, "  - box: {min: [0, 0], max: [1, 0.5], open_top: true}\n"
                    "  - obstacle: {min: [0.5, 0], max: [0.6, 0.8]}\n"
                    "  - obstacle: {min: [0.6, 0], max: [0.7, 0.2]}\n", &s);
    assert_int_equal(s.pieces[1].kind, SL_PIECE_OBSTACLE);
    assert_int_equal(s.pieces[1].layers, 3);
    assert_true(s.pieces[1].hi[1] == 0.8 && s.pieces[1].lo[2] == 0.0 && s.pieces[1].line == 8);
    expect_scene_error(2, dom, "  - obstacle: {min: [0.1, 0.1], max: [0.3, 0.3]}\n"
                       "  - obstacle: {min: [0.2, 0.2], max: [0.4, 0.4]}\n",
                       "t.yaml:7: geometry[0].obstacle: ", "overlaps geometry[1].obstacle");
    expect_scene_error(2, dom, "  - box: {min: [0, 0], max: [1, 0.5], open_top: true}\n"
                       "  - obstacle: {min: [0.95, 0.1], max: [1.05, 0.3]}\n",
                       "t.yaml:8: geometry[1].obstacle: ", "overlaps geometry[0].box");
}

/* in a channel: in the empty gap, not in its fluid nor its walls */
static void test_obstacle_channel(void **state)
{
    const char *dom = "{min: [0, -0.1], max: [0.4, 0.2], periodic: [true, false]}";
    sl_scene s;
    expect_scene_ok(2, dom, "  - channel: {y_min: 0.0, y_max: 0.1, fill: false}\n"
                    "  - obstacle: {min: [0.1, 0.0], max: [0.2, 0.1]}\n", &s);
    expect_scene_error(2, dom, "  - channel: {y_min: 0.0, y_max: 0.1}\n"
                       "  - obstacle: {min: [0.1, 0.02], max: [0.2, 0.08]}\n",
                       "t.yaml:8: geometry[1].obstacle: ", "overlaps geometry[0].channel");
    expect_scene_error(2, dom, "  - channel: {y_min: 0.0, y_max: 0.1, fill: false}\n"
                       "  - obstacle: {min: [0.1, -0.02], max: [0.2, 0.08]}\n",
                       "t.yaml:8: geometry[1].obstacle: ", "overlaps geometry[0].channel");
}

/* in a pipe (R = 0.1, wall to 0.16): inside an empty one or beyond its wall ring, exact for the
 * circles */
static void test_obstacle_pipe(void **state)
{
    const char *dom = "{min: [0, -0.2, -0.2], max: [0.4, 0.2, 0.2], periodic: [true, false, false]}";
    sl_scene s;
    expect_scene_ok(3, dom, "  - pipe: {centre: [0, 0], diameter: 0.2, fill: false}\n"
                    "  - obstacle: {min: [0.1, -0.05, -0.05], max: [0.2, 0.05, 0.05]}\n"
                    "  - obstacle: {min: [0.1, 0.13, 0.13], max: [0.2, 0.19, 0.19]}\n", &s);
    expect_scene_error(3, dom, "  - pipe: {centre: [0, 0], diameter: 0.2}\n"
                       "  - obstacle: {min: [0.1, -0.05, -0.05], max: [0.2, 0.05, 0.05]}\n",
                       "t.yaml:8: geometry[1].obstacle: ", "overlaps geometry[0].pipe");
    expect_scene_error(3, dom, "  - pipe: {centre: [0, 0], diameter: 0.2, fill: false}\n"
                       "  - obstacle: {min: [0.1, -0.05, 0.05], max: [0.2, 0.05, 0.12]}\n",
                       "t.yaml:8: geometry[1].obstacle: ", "overlaps geometry[0].pipe");
}

/* ---- DEM contacts and the solids' material and placement keys ---- */
/* a 2D tank: `contacts` (text, may be empty) on line 9, `solids:` after it, items one a line */
static size_t contacts_text(char *buf, size_t len, const char *contacts, const char *solids)
{
    int n = snprintf(buf, len, "dimensions: 2\ndomain: {min: [-0.1, -0.1], max: [1.1, 0.8]}\n"
                     "fluid: {density: 1000, sound_speed: 25}\nnumerics: {dp: 0.02}\n"
                     "run: {end_time: 1.0}\ngeometry:\n"
                     "  - box: {min: [0, 0], max: [1, 0.6], open_top: true}\n"
                     "  - fluid_block: {min: [0, 0], max: [1, 0.5]}\n%s%ssolids:\n%s", contacts,
                     contacts[0] ? "\n" : "", solids);
    assert_true(n > 0 && (size_t)n < len);
    return (size_t)n;
}

static void contacts_ok(const char *contacts, const char *solids, const char *const *ov, int n,
                        sl_scene *s)
{
    char text[4096], err[ERRLEN];
    size_t len = contacts_text(text, sizeof text, contacts, solids);
    int rc = sl_scene_load_text("t.yaml", text, len, ov, n, s, err, sizeof err);
    if (rc != 0) print_error("unexpected error: %s\n", err);
    assert_int_equal(rc, 0);
}

static void contacts_error(const char *contacts, const char *solids, const char *where,
                           const char *what)
{
    char text[4096];
    size_t len = contacts_text(text, sizeof text, contacts, solids);
    expect_text_error(text, len, NULL, 0, (const char *[]){where, what, NULL});
}

#define HERTZ "contacts: {solids: {young_modulus: 1.0e6, poisson_ratio: 0.3, restitution: 0.8, " \
              "friction: 0.4}, walls: {young_modulus: 2.0e9, poisson_ratio: 0.25, restitution: " \
              "0.9, friction: 0.2}}"
#define CIRCLE "  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1100}\n"

static void test_contacts_valid(void **state)
{
    sl_scene s;
    contacts_ok(HERTZ, CIRCLE
                "  - {shape: circle, centre: [0.2, 0.3], diameter: 0.1, density: 1100, "
                "restitution: 0.5, friction: 0}\n"
                "  - {shape: circle, diameter: 0.06, density: 1100, volume_fraction: 0.1, "
                "region: {min: [0.1, 0.1], max: [0.9, 0.4]}, seed: 5}\n"
                "  - {shape: circle, diameter: 0.06, density: 1100, count: 4}\n", NULL, 0, &s);
    const sl_contacts_cfg *k = &s.contacts;
    assert_int_equal(k->on, 1);
    assert_int_equal(k->model, SL_CONTACT_HERTZ);
    assert_true(k->stiffness == 0.0);
    assert_true(k->solids.young_modulus == 1.0e6 && k->solids.poisson_ratio == 0.3 &&
                k->solids.restitution == 0.8 && k->solids.friction == 0.4);
    assert_true(k->walls.young_modulus == 2.0e9 && k->walls.poisson_ratio == 0.25 &&
                k->walls.restitution == 0.9 && k->walls.friction == 0.2);
    assert_int_equal(s.n_solids, 4);
    assert_memory_equal(&s.solids[0].material, &k->solids, sizeof k->solids);
    const sl_material *m1 = &s.solids[1].material;
    assert_true(m1->young_modulus == 1.0e6 && m1->poisson_ratio == 0.3 && m1->restitution == 0.5 &&
                m1->friction == 0.0);
    assert_int_equal(s.solids[0].placement.on, 0);
    const sl_placement *p = &s.solids[2].placement;
    assert_int_equal(p->on, 1);
    assert_int_equal(p->count, (int)floor(0.1 * 0.8 * 0.3 / (M_PI * 0.03 * 0.03) + 0.5));
    assert_int_equal(p->count, 8);
    assert_true(p->volume_fraction == 0.1 && p->seed == 5);
    assert_true(p->lo[0] == 0.1 && p->lo[1] == 0.1 && p->hi[0] == 0.9 && p->hi[1] == 0.4);
    p = &s.solids[3].placement;
    assert_true(p->on == 1 && p->count == 4 && p->volume_fraction == 0.0 && p->seed == 1);
    assert_true(p->lo[0] == -0.1 && p->lo[1] == -0.1 && p->hi[0] == 1.1 && p->hi[1] == 0.8);
    /* an override reaches the contacts section */
    contacts_ok(HERTZ, CIRCLE, (const char *[]){"contacts.walls.friction=0.6"}, 1, &s);
    assert_true(s.contacts.walls.friction == 0.6);
    /* linear: the stiffness is given, restitution and friction suffice; E and nu stay 0 */
    contacts_ok("contacts: {model: linear, stiffness: 1.0e4, walls: {restitution: 0.9, friction: 0.3}}",
                "  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1100, "
                "restitution: 0.7, friction: 0.1}\n", NULL, 0, &s);
    assert_true(s.contacts.on && s.contacts.model == SL_CONTACT_LINEAR && s.contacts.stiffness == 1.0e4);
    assert_true(s.contacts.walls.young_modulus == 0.0 && s.contacts.walls.poisson_ratio == 0.0);
    assert_true(s.solids[0].material.restitution == 0.7 && s.solids[0].material.friction == 0.1 &&
                s.solids[0].material.young_modulus == 0.0);
    /* no section: contacts off */
    contacts_ok("", CIRCLE, NULL, 0, &s);
    assert_int_equal(s.contacts.on, 0);
}

static void test_contacts_refused(void **state)
{
    const char *walls = "walls: {young_modulus: 2.0e9, poisson_ratio: 0.25, restitution: 0.9, friction: 0.2}";
    char c[512];
    contacts_error("contacts: {damping: 1, walls: {}}", CIRCLE, "t.yaml:9: contacts.damping: ",
                   "unknown key (allowed: model, stiffness, solids, walls)");
    contacts_error("contacts: {walls: {shear_modulus: 1}}", CIRCLE, "contacts.walls.shear_modulus: ",
                   "unknown key (allowed: young_modulus, poisson_ratio, restitution, friction)");
    snprintf(c, sizeof c, "contacts: {model: dmt, %s}", walls);
    contacts_error(c, CIRCLE, "t.yaml:9: contacts.model: ", "must be one of: hertz, linear (got 'dmt')");
    contacts_error("contacts: {model: linear, walls: {restitution: 0.9, friction: 0.3}}", CIRCLE,
                   "contacts.stiffness: ", "missing (required with model linear)");
    snprintf(c, sizeof c, "contacts: {stiffness: 1.0e4, %s}", walls);
    contacts_error(c, CIRCLE, "t.yaml:9: contacts.stiffness: ", "only with model linear");
    contacts_error("contacts: {model: linear, stiffness: 0, walls: {restitution: 0.9, friction: 0.3}}",
                   CIRCLE, "contacts.stiffness: ", "must be > 0 (got 0)");
    contacts_error("contacts: {walls: {young_modulus: 2.0e9, poisson_ratio: 0.25, restitution: 0, "
                   "friction: 0.2}}", CIRCLE, "contacts.walls.restitution: ", "must be > 0 (got 0)");
    snprintf(c, sizeof c, "contacts: {solids: {restitution: 1.5}, %s}", walls);
    contacts_error(c, CIRCLE, "contacts.solids.restitution: ", "must be <= 1 (got 1.5)");
    snprintf(c, sizeof c, "contacts: {solids: {poisson_ratio: 0.5}, %s}", walls);
    contacts_error(c, CIRCLE, "contacts.solids.poisson_ratio: ", "must be < 0.5 (got 0.5)");
    snprintf(c, sizeof c, "contacts: {solids: {young_modulus: -1}, %s}", walls);
    contacts_error(c, CIRCLE, "contacts.solids.young_modulus: ", "must be > 0 (got -1)");
    contacts_error(HERTZ, "  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1100, "
                   "friction: -0.1}\n", "t.yaml:11: solids[0].friction: ", "must be >= 0 (got -0.1)");
    contacts_error("contacts: {model: hertz}", CIRCLE, "t.yaml:9: contacts.walls: ",
                   "missing (required section)");
    contacts_error("contacts: {walls: {young_modulus: 2.0e9, poisson_ratio: 0.25, restitution: 0.9}}",
                   CIRCLE, "t.yaml:9: contacts.walls.friction: ", "missing (required with model hertz)");
    contacts_error("contacts: {model: linear, stiffness: 1.0e4, walls: {friction: 0.3}}", CIRCLE,
                   "contacts.walls.restitution: ", "missing (required with model linear)");
    /* a solid without a complete material */
    snprintf(c, sizeof c, "contacts: {solids: {restitution: 0.8, friction: 0.4}, %s}", walls);
    contacts_error(c, CIRCLE "  - {shape: circle, centre: [0.2, 0.3], diameter: 0.1, density: 1100, "
                   "young_modulus: 1.0e6}\n", "t.yaml:11: solids[0].young_modulus: ",
                   "missing: give it here or in contacts.solids (required with contacts.model hertz)");
    contacts_error(c, "  - {shape: circle, centre: [0.2, 0.3], diameter: 0.1, density: 1100, "
                   "young_modulus: 1.0e6}\n", "t.yaml:11: solids[0].poisson_ratio: ", "missing: give it here");
    contacts_error("contacts: {model: linear, stiffness: 1.0e4, walls: {restitution: 0.9, friction: 0.3}}",
                   "  - {shape: circle, centre: [0.2, 0.3], diameter: 0.1, density: 1100, "
                   "restitution: 0.5}\n", "solids[0].friction: ", "(required with contacts.model linear)");
    /* material keys without contacts */
    contacts_error("", "  - {shape: circle, centre: [0.5, 0.3], diameter: 0.1, density: 1100, "
                   "restitution: 0.5}\n", "t.yaml:10: solids[0].restitution: ",
                   "no contacts section: add `contacts:` to switch DEM contacts on");
}

static void test_placement_keys_refused(void **state)
{
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 3, "
                   "volume_fraction: 0.1}\n", "t.yaml:10: solids[0].volume_fraction: ",
                   "give either count or volume_fraction, not both");
    contacts_error("", "  - {shape: circle, centre: [0.5, 0.3], diameter: 0.06, density: 1100, "
                   "count: 3}\n", "t.yaml:10: solids[0].centre: ", "not with count: the bodies are "
                   "placed at random in `region` (default: the whole domain)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 3, "
                   "region: {min: [0.1, 0.1], max: [1.5, 0.4]}}\n", "solids[0].region.max: ",
                   "outside the domain (x = 1.5, domain [-0.1, 1.1])");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 3, "
                   "region: {min: [0.1, -0.2], max: [0.9, 0.4]}}\n", "solids[0].region.min: ",
                   "outside the domain (y = -0.2, domain [-0.1, 0.8])");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 3, "
                   "region: {min: [0.1, 0.4], max: [0.9, 0.4]}}\n", "solids[0].region.max: ",
                   "must be > solids[0].region.min on every axis (axis y: max 0.4 <= min 0.4)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 3, "
                   "region: {min: [0.1, 0.1]}}\n", "solids[0].region.max: ", "missing (required)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 3, seed: -1}\n",
                   "t.yaml:10: solids[0].seed: ", "must be >= 0 (got -1)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 3, seed: 1.5}\n",
                   "solids[0].seed: ", "must be an integer (got 1.5)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 0}\n",
                   "solids[0].count: ", "must be >= 1 (got 0)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, volume_fraction: 0.6}\n",
                   "solids[0].volume_fraction: ", "must be < 0.6 (got 0.6)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, volume_fraction: 0}\n",
                   "solids[0].volume_fraction: ", "must be > 0 (got 0)");
    contacts_error("", "  - {shape: cluster, file: grain.csv, density: 1100, volume_fraction: 0.1}\n",
                   "t.yaml:10: solids[0].volume_fraction: ", "not for a cluster (its volume is known "
                   "only from its points): give count");
    contacts_error("", "  - {shape: circle, centre: [0.5, 0.3], diameter: 0.06, density: 1100, "
                   "region: {min: [0.1, 0.1], max: [0.9, 0.4]}}\n", "solids[0].region: ",
                   "only with count or volume_fraction (random placement)");
    contacts_error("", "  - {shape: circle, centre: [0.5, 0.3], diameter: 0.06, density: 1100, seed: 3}\n",
                   "solids[0].seed: ", "only with count or volume_fraction");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100}\n", "solids[0].centre: ",
                   "missing (required)");
    contacts_error("", "  - {shape: circle, diameter: 0.06, density: 1100, count: 15000}\n"
                   "  - {shape: circle, diameter: 0.06, density: 1100, count: 5001}\n",
                   "t.yaml:11: solids[1].count: ", "solids[0] to solids[1] make 20001 bodies, more "
                   "than the limit 20000 (SL_MAX_PLACED)");
}

/* a carriage return in an override, a newline in a quoted key: the message stays one line */
static void test_fuzz_control_chars(void **state)
{
    char path[1024], text[2048];
    FILE *f;
    path_of(path, sizeof path, "tests/scenes/minimal.yaml");
    assert_non_null(f = fopen(path, "rb"));
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    expect_text_error(text, n, (const char *[]){"numerics.d\rp=1"}, 1,
                      (const char *[]){"override 'numerics.d?p=1': ", "unknown key", NULL});
    expect_text_error(text, n, (const char *[]){"run.end_time=1\n2"}, 1,
                      (const char *[]){"t.yaml:0: run.end_time: ", "must be a number (got '1?2')", NULL});
    static const char key[] = "dimensions: 2\n\"a\\nb\": 1\n";
    expect_text_error(key, strlen(key), NULL, 0, (const char *[]){"t.yaml:2: a?b: unknown key", NULL});
}

/* libyaml's scanner is quadratic in the nesting depth: 100000 '[' took ~45 s, now refused at once */
static void test_fuzz_deep_nesting(void **state)
{
    size_t depth = 100000, len = 3 + 2 * depth + 1;
    char *text = malloc(len + 1);
    assert_non_null(text);
    memcpy(text, "a: ", 3);
    memset(text + 3, '[', depth);
    memset(text + 3 + depth, ']', depth);
    text[len - 1] = '\n';
    text[len] = '\0';
    expect_text_error(text, len, NULL, 0, (const char *[]){"t.yaml:1: (top level): ",
                      "nested more than 16 deep", NULL});
    free(text);
    static const char ok_depth[] = "dimensions: 2\nx: [[[[[[[[[[[[[[1]]]]]]]]]]]]]]\n";
    expect_text_error(ok_depth, strlen(ok_depth), NULL, 0, (const char *[]){"t.yaml:2: x: unknown key", NULL});
}

/* a scene larger than 1 MiB is refused before it is parsed, from text and from a file */
static void test_too_large(void **state)
{
    size_t len = (1u << 20) + 1;
    char *text = malloc(len);
    char path[] = "/tmp/sluice_test_scene_XXXXXX";
    assert_non_null(text);
    memset(text, '#', len);
    expect_text_error(text, len, NULL, 0, (const char *[]){"t.yaml: too large: more than 1048576 bytes", NULL});
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, len, f), len);
    fclose(f);
    sl_scene s;
    char err[ERRLEN];
    assert_int_not_equal(sl_scene_load(path, NULL, 0, &s, err, sizeof err), 0);
    assert_non_null(strstr(err, "too large: more than 1048576 bytes"));
    assert_non_null(strstr(err, path));
    remove(path);
    free(text);
}

/* a malformed override says what is wrong with it */
static void test_override_malformed(void **state)
{
    const char *f = "tests/scenes/minimal.yaml";
    char longval[700], longname[120];
    memset(longval, '1', sizeof longval);
    memcpy(longval, "run.end_time=", 13);
    longval[sizeof longval - 1] = '\0';
    snprintf(longname, sizeof longname, "numerics.%070d=1", 0);
    expect_error(f, (const char *[]){"a.b.c.d.e=1"}, 1, (const char *[]){"at most 4 names", NULL});
    expect_error(f, (const char *[]){"numerics..dp=1"}, 1, (const char *[]){"empty name in the path", NULL});
    expect_error(f, (const char *[]){longval}, 1, (const char *[]){"value is longer than 511 characters", NULL});
    expect_error(f, (const char *[]){longname}, 1, (const char *[]){"longer than 63 characters", NULL});
    expect_error(f, (const char *[]){"numerics.dp"}, 1, (const char *[]){"expected section.key=value", NULL});
    expect_error(f, (const char *[]){NULL}, 1, (const char *[]){"override '(null)': expected", NULL});
}

/* the text entry point gives the same scene as the file one */
static void test_load_text(void **state)
{
    char path[1024], text[4096], err[ERRLEN];
    sl_scene a, b;
    FILE *f;
    path_of(path, sizeof path, "cases/dam_break_2d.yaml");
    assert_non_null(f = fopen(path, "rb"));
    size_t n = fread(text, 1, sizeof text, f);
    fclose(f);
    assert_true(n < sizeof text);
    const char *ov[] = {"run.end_time=0.5"};
    load_ok("cases/dam_break_2d.yaml", ov, 1, &a);
    assert_int_equal(sl_scene_load_text(path, text, n, ov, 1, &b, err, sizeof err), 0);
    assert_memory_equal(&a, &b, sizeof a);
    assert_int_equal(sl_scene_load_text("x/dam.yaml", text, n, NULL, 0, &b, err, sizeof err), 0);
    assert_string_equal(b.name, "dam_break_2d");
    assert_string_equal(b.path, "x/dam.yaml");
    expect_text_error("", 0, NULL, 0, (const char *[]){"t.yaml:1: (top level): the scene file is empty", NULL});
}

static void test_missing_file(void **state)
{
    expect_error("tests/scenes/no_such_scene.yaml", NULL, 0,
                 (const char *[]){"no_such_scene.yaml: cannot open: ", "No such file", NULL});
}

static void test_small_err_buffer(void **state)
{
    sl_scene s;
    char err[16];
    char path[1024];
    path_of(path, sizeof path, "tests/scenes/bad_unknown_key.yaml");
    assert_int_not_equal(sl_scene_load(path, NULL, 0, &s, err, sizeof err), 0);
    assert_int_equal(strlen(err), sizeof err - 1);
    assert_int_not_equal(sl_scene_load(path, NULL, 0, &s, NULL, 0), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_migration_2d),
        cmocka_unit_test(test_drive_keys),
        cmocka_unit_test(test_kernel_correction_keys),
        cmocka_unit_test(test_dam_break_2d),    cmocka_unit_test(test_dam_break_3d),
        cmocka_unit_test(test_bench_dam_break_3d),
        cmocka_unit_test(test_poiseuille_2d),   cmocka_unit_test(test_hydrostatic_2d),
        cmocka_unit_test(test_defaults),        cmocka_unit_test(test_override_dp),
        cmocka_unit_test(test_override_kinds),  cmocka_unit_test(test_override_errors),
        cmocka_unit_test(test_shifting_keys),
        cmocka_unit_test(test_pipe_hb_3d),      cmocka_unit_test(test_channel_bingham_2d),
        cmocka_unit_test(test_override_nested),
        cmocka_unit_test(test_bad_scenes),      cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_small_err_buffer),
        cmocka_unit_test(test_fuzz_scenes),     cmocka_unit_test(test_fuzz_control_chars),
        cmocka_unit_test(test_fuzz_deep_nesting), cmocka_unit_test(test_too_large),
        cmocka_unit_test(test_load_text),       cmocka_unit_test(test_override_malformed),
        cmocka_unit_test(test_obstacle_box),    cmocka_unit_test(test_obstacle_channel),
        cmocka_unit_test(test_obstacle_pipe),
        cmocka_unit_test(test_contacts_valid),  cmocka_unit_test(test_contacts_refused),
        cmocka_unit_test(test_placement_keys_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
