/* test_initial_flow.c: `initial_flow: steady` on a channel or pipe (src/setup.c): the fluid
 * starts with the steady laminar profile of its driving force (Newtonian closed form, or the
 * exact profile of the regularised HBP model), walls and everything outside at rest; refused
 * without fill. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "sluice/analytic.h"
#include "sluice/scene.h"
#include "params.h"
#include "setup.h"

static const char *CHANNEL =
    "dimensions: 2\n"
    "domain: {min: [0.0, -0.0222], max: [0.07, 0.0222], periodic: [true, false]}\n"
    "fluid: {density: 1130.0, viscosity: 5.75e-6, sound_speed: 1.5}\n"
    "forces: {body_force: [2.17e-3, 0.0]}\n"
    "numerics: {dp: 0.0007, viscosity: laminar, walls: mdbc}\n"
    "run: {end_time: 1.0}\n"
    "geometry:\n"
    "  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: %s, initial_flow: %s}\n";

static int load(const char *fill, const char *flow, sl_scene *sc, char *err, size_t len)
{
    char text[2048];
    snprintf(text, sizeof text, CHANNEL, fill, flow);
    return sl_scene_load_text("channel.yaml", text, strlen(text), NULL, 0, sc, err, len);
}

static void test_channel_steady(void **state)
{
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    char err[1024];
    if (load("true", "steady", &sc, err, sizeof err) != 0) fail_msg("%s", err);
    assert_true(sc.pieces[0].initial_steady);
    if (sl_setup_build(&sc, &m, &pt, err, sizeof err) != 0) fail_msg("%s", err);
    const double umax = 2.17e-3 * 0.02 * 0.02 / (2.0 * 5.75e-6);
    double worst = 0.0, top = 0.0;
    for (size_t i = 0; i < pt.n; i++) {
        if (pt.kind[i] != SL_KIND_FLUID) {
            assert_true(pt.vx[i] == 0.0 && pt.vy[i] == 0.0);
            continue;
        }
        double u = umax * (1.0 - (pt.y[i] / 0.02) * (pt.y[i] / 0.02));
        worst = fmax(worst, fabs(pt.vx[i] - u));
        top = fmax(top, pt.vx[i]);
        assert_true(pt.vy[i] == 0.0);
    }
    printf("# channel, initial_flow steady: max u %.6f m/s (u_max %.6f), worst |u - u(y)| %.2e\n",
           top, umax, worst);
    assert_true(worst < 1e-9 * umax);
    assert_true(top > 0.99 * umax && top <= umax);
    sl_particles_free(&pt);

    /* the default is rest */
    if (load("true", "rest", &sc, err, sizeof err) != 0) fail_msg("%s", err);
    if (sl_setup_build(&sc, &m, &pt, err, sizeof err) != 0) fail_msg("%s", err);
    for (size_t i = 0; i < pt.n; i++) assert_true(pt.vx[i] == 0.0);
    sl_particles_free(&pt);
}

static void test_refusals(void **state)
{
    sl_scene sc;
    char err[1024];
    assert_int_not_equal(load("false", "steady", &sc, err, sizeof err), 0);
    if (!strstr(err, "geometry[0].channel.initial_flow: steady needs fill: true"))
        fail_msg("unexpected: %s", err);
    assert_int_not_equal(load("true", "moving", &sc, err, sizeof err), 0);
    if (!strstr(err, "must be one of: rest, steady")) fail_msg("unexpected: %s", err);
}

/* a Herschel-Bulkley-Papanastasiou pipe: the exact regularised profile, plug in the middle */
static void test_pipe_hbp_steady(void **state)
{
    const char *text =
        "dimensions: 3\n"
        "domain: {min: [0.0, -0.027, -0.027], max: [0.016, 0.027, 0.027], periodic: [true, false, false]}\n"
        "fluid: {density: 1000.0, sound_speed: 5.0,\n"
        "        rheology: {consistency: 0.5, flow_index: 0.7, yield_stress: 2.0, papanastasiou: 100.0,\n"
        "                   max_viscosity: 100.0}}\n"
        "forces: {body_force: [0.5, 0.0, 0.0]}\n"
        "numerics: {dp: 0.002, viscosity: laminar}\n"
        "run: {end_time: 1.0}\n"
        "geometry:\n"
        "  - pipe: {centre: [0.0, 0.0], diameter: 0.04, layers: 3, fill: true, initial_flow: steady}\n";
    sl_scene sc;
    sl_model m;
    sl_particles pt;
    char err[1024];
    if (sl_scene_load_text("pipe.yaml", text, strlen(text), NULL, 0, &sc, err, sizeof err) != 0)
        fail_msg("%s", err);
    if (sl_setup_build(&sc, &m, &pt, err, sizeof err) != 0) fail_msg("%s", err);
    sl_flow_ref f;
    assert_int_equal(sl_flow_ref_from_scene(&sc, &f, err, sizeof err), 0);
    double worst = 0.0, centre = sl_flow_hbp_velocity(&f, 0.0);
    for (size_t i = 0; i < pt.n; i++) {
        if (pt.kind[i] != SL_KIND_FLUID) continue;
        double r = hypot(pt.y[i], pt.z[i]);
        worst = fmax(worst, fabs(pt.vx[i] - sl_flow_hbp_velocity(&f, r)));
    }
    printf("# HBP pipe, initial_flow steady: centreline %.5f m/s, worst |u - u_hbp(r)| %.2e\n",
           centre, worst);
    assert_true(centre > 0.0);
    assert_true(worst == 0.0);
    sl_particles_free(&pt);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_channel_steady),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_pipe_hbp_steady),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
