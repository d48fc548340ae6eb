/* bench.c: first kernel benchmark. For one scene and each backend: median wall time of the cell
 * sort, the interaction (EOS + forces), the integration kernels and the whole step, with
 * particle-steps/s and neighbour interactions/s. A benchmark, not a test: numbers only.
 *   build/sluice_bench SCENE [--steps N] [--backend c|opencl|cuda|all] [--device N] [--set k=v ...]
 *                      [--csv FILE]
 * 'all' runs C, OpenCL (when built) and CUDA (when built and a device exists). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sluice/sim.h"
#include "log.h"

typedef struct { double sort, inter, integ, step; } stage_times;

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof(double), cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

#define TIMED(expr, slot) do { double t0_ = sl_wall_time(); \
    if ((expr) != 0 || b->ops->finish(b, err, sizeof(err)) != 0) goto fail; \
    slot = sl_wall_time() - t0_; } while (0)

static int bench_backend(const sl_scene *sc, int kind, int steps, FILE *csv)
{
    sl_sim s;
    char err[1024];
    sl_backend_request req = {kind, sc->platform, sc->device};
    if (kind == SL_BACKEND_CUDA && req.device < 0) req.device = 0;
    if (sl_sim_create(&s, sc, &req, err, sizeof(err)) != 0) {
        fprintf(stderr, "bench: %s\n", err);
        return -1;
    }
    sl_backend *b = s.b;
    double *ts = calloc((size_t)steps * 4, sizeof(double));
    uint32_t *cnt = calloc(s.model.n, 4), *s1 = calloc(s.model.n, 4), *s2 = calloc(s.model.n, 4);
    if (!ts || !cnt || !s1 || !s2) goto fail;
    for (int w = 0; w < 3; w++)
        if (sl_sim_step(&s, 0.0, err, sizeof(err)) != 0) goto fail;
    for (int k = 0; k < steps; k++) {
        TIMED(b->ops->sort(b, err, sizeof(err)), ts[k]);
        TIMED(b->ops->eos(b, err, sizeof(err)) || b->ops->forces(b, err, sizeof(err)), ts[steps + k]);
        TIMED(b->ops->sym_predict(b, 0.0, err, sizeof(err)) ||
              b->ops->sym_correct(b, 0.0, err, sizeof(err)), ts[2 * steps + k]);
        TIMED(sl_sim_step(&s, 0.0, err, sizeof(err)), ts[3 * steps + k]);
    }
    if (b->ops->sort(b, err, sizeof(err)) || b->ops->count_neighbours(b, cnt, s1, s2, err, sizeof(err)))
        goto fail;
    double pairs = 0;
    for (size_t i = 0; i < s.model.n; i++) pairs += cnt[i];
    stage_times t = {median(ts, steps), median(ts + steps, steps), median(ts + 2 * steps, steps),
                     median(ts + 3 * steps, steps)};
    double n = (double)s.model.n;
    /* symplectic step = 2 x (sort + interaction) + predictor + corrector + health */
    printf("%-8s %-60.60s n=%-8.0f sort %8.3f ms  interact %8.3f ms  integrate %7.3f ms  step %8.3f ms\n",
           b->name, b->device, n, 1e3 * t.sort, 1e3 * t.inter, 1e3 * t.integ, 1e3 * t.step);
    printf("         particle-steps/s %.3e   interactions/s %.3e (%.1f neighbours per particle)\n",
           n / t.step, 2.0 * pairs / t.step, pairs / n);
    if (csv)
        fprintf(csv, "%s,%s,\"%s\",%s,%.0f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", sc->name, b->name,
                b->device, sc->float64 ? "float64" : "float32", n, t.sort, t.inter, t.integ,
                t.step, n / t.step, 2.0 * pairs / t.step);
    free(ts); free(cnt); free(s1); free(s2);
    sl_sim_destroy(&s);
    return 0;
fail:
    fprintf(stderr, "bench: %s\n", err);
    free(ts); free(cnt); free(s1); free(s2);
    sl_sim_destroy(&s);
    return -1;
}

int main(int argc, char **argv)
{
    const char *scene = NULL, *which = "all", *csvpath = NULL, *ov[SL_MAX_OVERRIDES];
    int steps = 20, nov = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--steps") && i + 1 < argc) steps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--backend") && i + 1 < argc) which = argv[++i];
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc) csvpath = argv[++i];
        else if (!strcmp(argv[i], "--set") && i + 1 < argc && nov < SL_MAX_OVERRIDES) ov[nov++] = argv[++i];
        else if (!scene && argv[i][0] != '-') scene = argv[i];
        else {
            fprintf(stderr, "usage: sluice_bench SCENE [--steps N] [--backend c|opencl|cuda|all] "
                            "[--set k=v ...] [--csv FILE]\n");
            return 2;
        }
    }
    if (!scene || steps < 1) {
        fprintf(stderr, "usage: sluice_bench SCENE [--steps N] [--backend c|opencl|cuda|all] [--csv FILE]\n");
        return 2;
    }
    sl_scene sc;
    char err[1024];
    if (sl_scene_load(scene, ov, nov, &sc, err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    FILE *csv = NULL;
    if (csvpath) {
        csv = fopen(csvpath, "a");
        if (!csv) { perror(csvpath); return 1; }
        fseek(csv, 0, SEEK_END);
        if (ftell(csv) == 0)
            fprintf(csv, "scene,backend,device,precision,n,sort_s,interaction_s,integration_s,"
                         "step_s,particle_steps_per_s,interactions_per_s\n");
    }
    printf("bench %s: medians over %d repeats after 3 warm-up steps\n", sc.name, steps);
    int rc = 0;
    if (!strcmp(which, "all") || !strcmp(which, "c")) rc |= bench_backend(&sc, SL_BACKEND_C, steps, csv);
#ifdef SLUICE_HAVE_OPENCL
    if (!strcmp(which, "all") || !strcmp(which, "opencl"))
        rc |= bench_backend(&sc, SL_BACKEND_OPENCL, steps, csv);
#endif
#ifdef SLUICE_HAVE_CUDA
    char why[256];
    if (!strcmp(which, "cuda") || (!strcmp(which, "all") && sl_cuda_device_count(why, sizeof(why)) > 0))
        rc |= bench_backend(&sc, SL_BACKEND_CUDA, steps, csv);
    else if (!strcmp(which, "all"))
        printf("cuda     skipped: no CUDA device (%s)\n", why);
#endif
    if (csv) fclose(csv);
    return rc ? 1 : 0;
}
