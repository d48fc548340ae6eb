/* bench.c: the stage benchmark. For one scene and each backend: the median wall time of the cell
 * sort (with a Verlet list, and its build), the interaction (wall state, EOS, viscosity, forces),
 * the integration, the neighbour search alone (what a stored neighbour list could save per pass;
 * with a Verlet list, the walk of the list), the rigid bodies (scenes with solids) and the whole
 * step,
 * over several repeats after a warm-up, turned into particle-steps/s, neighbour interactions/s,
 * bytes and FLOPs per particle-step (bench/model.h) and their rates against the measured copy
 * bandwidth and add+mul peak of the host (bench/peaks.h). A benchmark, not a test.
 *   build/sluice_bench SCENE [--steps N] [--warmup N] [--backend c|opencl|cuda|all] [--set k=v ...]
 *                      [--csv FILE] [--machine NAME] [--no-peaks]
 * 'all' runs C, OpenCL (when built) and CUDA (when built and a device exists). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "sluice/sim.h"
#include "log.h"
#include "params.h"
#include "model.h"
#include "peaks.h"

enum { ST_SORT, ST_INTERACTION, ST_INTEGRATION, ST_SEARCH, ST_BODIES, ST_STEP, ST_COUNT };
static const char *const stage_names[ST_COUNT] = {"sort", "interaction", "integration", "search",
                                                  "bodies", "step"};

typedef struct bench_opts {
    int steps, warmup;
    const char *machine;
    FILE *csv;
    const sl_host_peaks *peaks;   /* NULL: not measured */
} bench_opts;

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

/* the cell sort, and with a Verlet list (numerics.neighbour_list: verlet) the list build that
 * follows every sort (the step stage pays it only once some particle has moved half the skin) */
static int sort(sl_backend *b, char *err, size_t len)
{
    if (b->ops->sort(b, err, len) != 0) return -1;
    return b->model.verlet_list ? b->ops->list_build(b, err, len) : 0;
}

/* the interaction stages of one pass, as sim.c's rates() calls them */
static int interaction(sl_backend *b, char *err, size_t len)
{
    const sl_model *m = &b->model;
    if (m->walls == SL_WALLS_MDBC && b->ops->walls(b, err, len)) return -1;
    if (b->ops->eos(b, err, len)) return -1;
    if (m->rheology && b->ops->rheology(b, err, len)) return -1;
    return b->ops->forces(b, err, len);
}

/* dt = 0: the state does not move, so every repeat times the same configuration */
static int integration(sl_backend *b, int verlet, char *err, size_t len)
{
    if (verlet) return b->ops->verlet(b, 0.0, 0, err, len);
    return b->ops->sym_predict(b, 0.0, err, len) || b->ops->sym_correct(b, 0.0, err, len);
}

/* the neighbour search alone (count_neighbours: the same cell loop and distance test as every
 * interaction pass, with a trivial body), into scratch counters; includes the read-back */
static int search(sl_backend *b, uint32_t *scratch[3], char *err, size_t len)
{
    return b->ops->count_neighbours(b, scratch[0], scratch[1], scratch[2], err, len);
}

/* the rigid-body work of one rate evaluation, as sim.c does it: the backend's sums of force and
 * torque over each body's particles, the host's DEM contacts (double precision, fixed pair
 * order) and Newton-Euler bookkeeping, and the backend's rigid placement of the body particles
 * at the (unchanged) state */
static int bodies(sl_sim *s, char *err, size_t len)
{
    sl_backend *b = s->b;
    if (b->ops->body_sums(b, s->body_buf, err, len) != 0) return -1;
    sl_bodies_set_forces(&s->bodies, s->body_buf);
    sl_contacts_forces(&s->contacts, &s->bodies, 0.0);
    sl_bodies_state(&s->bodies, s->body_buf);
    return b->ops->body_place(b, s->body_buf, err, len);
}

static int run_stage(sl_sim *s, int stage, uint32_t *scratch[3], char *err, size_t len)
{
    sl_backend *b = s->b;
    int verlet = s->scene.integrator == SL_INTEG_VERLET;
    int rc = stage == ST_SORT          ? sort(b, err, len)
             : stage == ST_INTERACTION ? interaction(b, err, len)
             : stage == ST_INTEGRATION ? integration(b, verlet, err, len)
             : stage == ST_SEARCH      ? search(b, scratch, err, len)
             : stage == ST_BODIES      ? bodies(s, err, len)
                                       : sl_sim_step(s, 0.0, err, len);
    return rc != 0 || b->ops->finish(b, err, len) != 0 ? -1 : 0;
}

/* mean neighbours per particle inside the support, at the current state */
static int mean_neighbours(sl_sim *s, double *out, char *err, size_t len)
{
    size_t n = s->model.n;
    uint32_t *cnt = calloc(n, 4), *s1 = calloc(n, 4), *s2 = calloc(n, 4);
    int rc = -1;
    if (cnt && s1 && s2 && sort(s->b, err, len) == 0 &&
        s->b->ops->count_neighbours(s->b, cnt, s1, s2, err, len) == 0) {
        double pairs = 0;
        for (size_t i = 0; i < n; i++) pairs += cnt[i];
        *out = pairs / (double)n;
        rc = 0;
    } else if (!cnt || !s1 || !s2) snprintf(err, len, "out of memory");
    free(cnt); free(s1); free(s2);
    return rc;
}

static void report_stage(const bench_opts *o, const sl_sim *s, int stage, double t,
                         double nb, const sl_step_cost *cost)
{
    const sl_backend *b = s->b;
    const sl_stage_cost *c = stage == ST_SORT          ? &cost->sort
                             : stage == ST_INTERACTION ? &cost->interaction
                             : stage == ST_INTEGRATION ? &cost->integration
                             : stage == ST_SEARCH      ? &cost->search
                             : stage == ST_BODIES      ? &cost->bodies
                                                       : &cost->step;
    double n = (double)s->model.n;
    double pairs = n * nb * (stage == ST_STEP ? cost->passes
                             : stage == ST_INTERACTION || stage == ST_SEARCH ? 1 : 0);
    double gbs = c->bytes * n / t / 1e9, gflops = c->flops * n / t / 1e9;
    /* the host's limits apply to the C loops and to OpenCL on the host CPU (PoCL) */
    int on_host = !strcmp(b->name, "c") || strstr(b->device, "Portable Computing Language");
    const sl_host_peaks *pk = on_host ? o->peaks : NULL;
    double copy = pk ? pk->copy_bytes_per_s / 1e9 : 0.0;
    double peak = pk ? (s->model.float64 ? pk->flops_f64_simd : pk->flops_f32_simd) / 1e9 : 0.0;
    printf("  %-12s %9.3f ms  %9.3e p-steps/s", stage_names[stage], 1e3 * t, n / t);
    if (pairs > 0) printf("  %9.3e interactions/s", pairs / t);
    printf("  %6.0f B  %6.2f GB/s", c->bytes, gbs);
    if (pk) printf(" (%4.1f %% of copy)", 100.0 * gbs / copy);
    printf("  %7.0f flop  %6.2f GFLOP/s", c->flops, gflops);
    if (pk) printf(" (%4.1f %% of peak)", 100.0 * gflops / peak);
    printf("\n");
    if (!o->csv) return;
    fprintf(o->csv, "%s,\"%s\",%s,%s,%s,%s,%d,%.0f,%.2f,%d,%s,%.6e,%.6e,", o->machine, b->device,
            b->name, s->model.float64 ? "float64" : "float32", s->scene.name,
            s->model.kernel == SL_KERNEL_CUBIC ? "cubic_spline" : "wendland", s->model.dim, n, nb,
            cost->passes, stage_names[stage], t, n / t);
    if (pairs > 0) fprintf(o->csv, "%.6e", pairs / t);
    fprintf(o->csv, ",%.1f,%.4f,", c->bytes, gbs);
    if (pk) fprintf(o->csv, "%.4f,%.2f", copy, 100.0 * gbs / copy);
    else fprintf(o->csv, ",");
    fprintf(o->csv, ",%.1f,%.4f,", c->flops, gflops);
    if (pk) fprintf(o->csv, "%.4f,%.3f\n", peak, 100.0 * gflops / peak);
    else fprintf(o->csv, ",\n");
}

static int bench_backend(const sl_scene *sc, int kind, const bench_opts *o)
{
    sl_sim s;
    char err[1024];
    sl_backend_request req = {kind, sc->platform, sc->device};
    if (kind == SL_BACKEND_CUDA && req.device < 0) req.device = 0;
    if (sl_sim_create(&s, sc, &req, err, sizeof(err)) != 0) {
        fprintf(stderr, "bench: %s\n", err);
        return -1;
    }
    int steps = o->steps, rc = -1;
    double *ts = calloc((size_t)steps * ST_COUNT, sizeof(double)), t[ST_COUNT], nb = 0;
    uint32_t *scratch[3];
    for (int k = 0; k < 3; k++) scratch[k] = calloc(s.model.n, 4);
    snprintf(err, sizeof(err), "out of memory");
    if (!ts || !scratch[0] || !scratch[1] || !scratch[2]) goto done;
    for (int w = 0; w < o->warmup; w++)
        if (sl_sim_step(&s, 0.0, err, sizeof(err)) != 0) goto done;
    for (int k = 0; k < steps; k++)
        for (int st = 0; st < ST_COUNT; st++) {
            if (st == ST_BODIES && s.bodies.n == 0) continue;   /* timed only with bodies */
            double t0 = sl_wall_time();
            if (run_stage(&s, st, scratch, err, sizeof(err)) != 0) goto done;
            ts[st * steps + k] = sl_wall_time() - t0;
        }
    if (mean_neighbours(&s, &nb, err, sizeof(err)) != 0) goto done;
    for (int st = 0; st < ST_COUNT; st++) t[st] = median(ts + st * steps, steps);
    sl_step_cost cost;
    sl_bench_cost(&s.model, s.scene.integrator == SL_INTEG_VERLET, nb, &cost);
    printf("%s: %s, n = %zu, %.1f neighbours and %.0f candidates per particle, %d interaction "
           "pass%s per step\n", s.b->name, s.b->device, s.model.n, nb, cost.candidates,
           cost.passes, cost.passes > 1 ? "es" : "");
    for (int st = 0; st < ST_COUNT; st++)
        if (st != ST_BODIES || s.bodies.n > 0) report_stage(o, &s, st, t[st], nb, &cost);
    rc = 0;
done:
    if (rc) fprintf(stderr, "bench: %s\n", err);
    free(ts);
    for (int k = 0; k < 3; k++) free(scratch[k]);
    sl_sim_destroy(&s);
    return rc;
}

static const char *const csv_header =
    "machine,device,backend,precision,scene,kernel,dim,n,neighbours,passes,stage,median_s,"
    "particle_steps_per_s,interactions_per_s,bytes_per_particle_step,gbytes_per_s,"
    "copy_gbytes_per_s,roofline_pct,flop_per_particle_step,gflop_per_s,peak_gflop_per_s,"
    "peak_pct\n";

static FILE *open_csv(const char *path)
{
    FILE *f = fopen(path, "a");
    if (!f) { perror(path); return NULL; }
    fseek(f, 0, SEEK_END);
    if (ftell(f) == 0) fputs(csv_header, f);
    return f;
}

static int usage(void)
{
    fprintf(stderr, "usage: sluice_bench SCENE [--steps N] [--warmup N] [--backend c|opencl|cuda|all] "
                    "[--set k=v ...] [--csv FILE] [--machine NAME] [--no-peaks]\n");
    return 2;
}

int main(int argc, char **argv)
{
    const char *scene = NULL, *which = "all", *csvpath = NULL, *ov[SL_MAX_OVERRIDES];
    char host[128] = "host";
    bench_opts o = {20, 3, NULL, NULL, NULL};
    int nov = 0, measure_peaks = 1;
    gethostname(host, sizeof(host) - 1);
    o.machine = host;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--steps") && i + 1 < argc) o.steps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--warmup") && i + 1 < argc) o.warmup = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--backend") && i + 1 < argc) which = argv[++i];
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc) csvpath = argv[++i];
        else if (!strcmp(argv[i], "--machine") && i + 1 < argc) o.machine = argv[++i];
        else if (!strcmp(argv[i], "--no-peaks")) measure_peaks = 0;
        else if (!strcmp(argv[i], "--set") && i + 1 < argc && nov < SL_MAX_OVERRIDES) ov[nov++] = argv[++i];
        else if (!scene && argv[i][0] != '-') scene = argv[i];
        else return usage();
    }
    if (!scene || o.steps < 1 || o.warmup < 0) return usage();
    sl_scene sc;
    char err[1024];
    if (sl_scene_load(scene, ov, nov, &sc, err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (csvpath && !(o.csv = open_csv(csvpath))) return 1;
    sl_host_peaks peaks;
    if (measure_peaks && sl_host_peaks_measure(&peaks, 0) == 0) {
        char line[256];
        sl_host_peaks_describe(&peaks, line, sizeof(line));
        printf("host %s (%s): %s\n", o.machine, sl_host_cpu_name(), line);
        o.peaks = &peaks;
    }
    printf("bench %s: medians over %d repeats after %d warm-up steps\n", sc.name, o.steps, o.warmup);
    int rc = 0;
    if (!strcmp(which, "all") || !strcmp(which, "c")) rc |= bench_backend(&sc, SL_BACKEND_C, &o);
#ifdef SLUICE_HAVE_OPENCL
    if (!strcmp(which, "all") || !strcmp(which, "opencl"))
        rc |= bench_backend(&sc, SL_BACKEND_OPENCL, &o);
#endif
#ifdef SLUICE_HAVE_CUDA
    char why[256];
    if (!strcmp(which, "cuda") || (!strcmp(which, "all") && sl_cuda_device_count(why, sizeof(why)) > 0))
        rc |= bench_backend(&sc, SL_BACKEND_CUDA, &o);
    else if (!strcmp(which, "all"))
        printf("cuda     skipped: no CUDA device (%s)\n", why);
#endif
    if (o.csv) fclose(o.csv);
    return rc ? 1 : 0;
}
