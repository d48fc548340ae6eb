/* fuzz_scene.c: libFuzzer target for the scene loader and the overrides parser
 * (docs/hardening.md; built by -DSLUICE_FUZZ=ON, run by tools/fuzz.sh).
 * Input: the YAML text of a scene, optionally followed by a NUL byte and override lines
 * ("section.key=value", one per line, at most SL_MAX_OVERRIDES). Oracles, besides ASan/UBSan
 * and libFuzzer's leak and timeout checks: a refusal is one non-empty line; an accepted scene
 * is finite and in range; its size check never fails silently, and a small one is built. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sluice/scene.h"
#include "setup.h"

#define BUILD_LIMIT 20000.0        /* particles: larger scenes are only sized, not generated */
#define RAM_BUDGET (256.0 * 1048576.0)

static void die(const char *what, const char *err)
{
    fprintf(stderr, "fuzz_scene: %s: '%s'\n", what, err);
    abort();
}

/* splits the override part (after the NUL) into lines; returns their number */
static int split_overrides(char *text, size_t len, char **ov)
{
    int n = 0;
    char *s = text, *end = text + len;
    while (s < end && n < SL_MAX_OVERRIDES) {
        char *nl = memchr(s, '\n', (size_t)(end - s));
        if (nl) *nl = '\0';
        ov[n++] = s;
        if (!nl) break;
        s = nl + 1;
    }
    return n;
}

static int finite3(const double v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

static void check_scene(const sl_scene *s)
{
    int ok = (s->dim == 2 || s->dim == 3) && s->dp > 0.0 && isfinite(s->dp) &&
             s->h_over_dp >= 1.0 && s->h_over_dp <= 3.0 && s->n_pieces >= 1 &&
             s->n_pieces <= SL_MAX_PIECES && s->t_end > 0.0 && isfinite(s->t_end) &&
             s->output_interval > 0.0 && s->output_interval <= s->t_end &&
             finite3(s->domain_lo) && finite3(s->domain_hi) && finite3(s->gravity) &&
             finite3(s->body_force) && isfinite(s->rho0) && isfinite(s->c0) && isfinite(s->nu);
    for (int i = 0; ok && i < s->n_pieces; i++)
        ok = finite3(s->pieces[i].lo) && finite3(s->pieces[i].hi) && isfinite(s->pieces[i].radius) &&
             s->pieces[i].layers >= 0 && s->pieces[i].layers <= 8;
    if (!ok) die("accepted scene out of range", s->name);
}

static void check_refusal(const char *err)
{
    if (err[0] == '\0') die("refused without a message", err);
    for (const char *p = err; *p; p++)
        if (*p == '\n' || *p == '\r') die("message of more than one line", err);
}

static double lim_lo, lim_hi; /* the normal range of the scene's working precision */

static int pos(double v) { return v >= lim_lo && v <= lim_hi; }

/* the derived constants the kernels divide by and multiply with, and the initial density, in
 * the normal range of the working precision */
static void check_model(const sl_model *m, const sl_particles *pt, const char *name)
{
    lim_lo = m->float64 ? DBL_MIN : FLT_MIN;
    lim_hi = m->float64 ? DBL_MAX : FLT_MAX;
    int ok = pos(m->h) && pos(m->support) && pos(m->kernel_norm) && pos(m->tait_b) &&
             pos(m->mass) && pos(m->rho0) && pos(m->c0) && pos(m->eta2) &&
             pos(m->kernel_norm / (m->h * m->h)); /* the backends' gradient normalisation */
    for (int a = 0; ok && a < 3; a++) ok = pos(m->cell_size[a]) && m->ncell[a] >= 1;
    double dtv = sl_setup_viscous_dt(m);
    ok = ok && (pos(dtv) || dtv == INFINITY);
    for (size_t i = 0; ok && i < pt->n; i++) ok = pos(pt->rho[i]);
    if (!ok) die("accepted scene gives a model constant outside the working precision", name);
}

/* size the accepted scene; generate it when small */
static void build(const sl_scene *s)
{
    char err[2048];
    double count;
    sl_model m;
    sl_particles pt;
    if (sl_setup_check_size(s, RAM_BUDGET, &count, err, sizeof err) != 0) {
        check_refusal(err);
        return;
    }
    if (!(count >= 0.0)) die("size check passed a NaN or negative estimate", s->name);
    if (count > BUILD_LIMIT) return;
    if (sl_setup_build(s, &m, &pt, err, sizeof err) != 0) {
        check_refusal(err);
        return;
    }
    if ((double)pt.n > count) die("more particles than the estimate", s->name);
    check_model(&m, &pt, s->name);
    sl_particles_free(&pt);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = malloc(size + 1), *ov[SL_MAX_OVERRIDES], err[2048];
    sl_scene s;
    if (!buf) return 0;
    memcpy(buf, data, size);
    buf[size] = '\0';
    size_t yaml_len = strlen(buf);
    int n = yaml_len < size ? split_overrides(buf + yaml_len + 1, size - yaml_len - 1, ov) : 0;
    if (sl_scene_load_text("fuzz.yaml", buf, yaml_len, (const char *const *)ov, n, &s, err,
                           sizeof err) != 0)
        check_refusal(err);
    else {
        check_scene(&s);
        build(&s);
    }
    free(buf);
    return 0;
}
