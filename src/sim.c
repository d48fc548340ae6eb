/* sim.c: the time loop and a whole run with output (see include/sluice/sim.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "sluice/sim.h"
#include "sluice/output.h"
#include "log.h"
#include "params.h"
#include "setup.h"

static int describe_failure(sl_sim *s, char *err, size_t errlen);

int sl_sim_create(sl_sim *s, const sl_scene *sc, const sl_backend_request *req, char *err,
                  size_t errlen)
{
    memset(s, 0, sizeof(*s));
    s->scene = *sc;
    if (sl_setup_build(sc, &s->model, &s->host, err, errlen) != 0) return -1;
    s->dt_visc = sl_setup_viscous_dt(&s->model);
    if (sl_backend_create(req, &s->model, &s->b, err, errlen) != 0 ||
        s->b->ops->upload(s->b, &s->host, err, errlen) != 0 ||
        s->b->ops->backup(s->b, err, errlen) != 0 ||
        s->b->ops->health(s->b, &s->health, err, errlen) != 0) {
        sl_sim_destroy(s);
        return -1;
    }
    s->max_rho_dev = s->health.max_rho_dev;
    if (s->health.first_bad >= 0) {
        char why[768];
        describe_failure(s, why, sizeof(why));
        snprintf(err, errlen, "%s: the initial state fails the health check (raise "
                 "run.density_tolerance above the initial hydrostatic deviation %.3g, or fix the "
                 "geometry): %s", sc->path, s->health.max_rho_dev, why);
        sl_sim_destroy(s);
        return -1;
    }
    return 0;
}

void sl_sim_destroy(sl_sim *s)
{
    if (s->b) s->b->ops->destroy(s->b);
    s->b = NULL;
    sl_particles_free(&s->host);
}

/* sort, wall state (mDBC), pressure, viscosity (rheology), interactions: the rates at the
 * current state. A stage whose module the scene does not use is not called. */
static int rates(sl_backend *b, char *err, size_t errlen)
{
    const sl_model *m = &b->model;
    if (b->ops->sort(b, err, errlen) != 0) return -1;
    if (m->walls == SL_WALLS_MDBC && b->ops->walls(b, err, errlen) != 0) return -1;
    if (b->ops->eos(b, err, errlen) != 0) return -1;
    if (m->rheology && b->ops->rheology(b, err, errlen) != 0) return -1;
    return b->ops->forces(b, err, errlen);
}

static int choose_dt(sl_sim *s, double dt_cap, char *err, size_t errlen)
{
    double dtp;
    if (s->b->ops->min_dtp(s->b, &dtp, err, errlen) != 0) return -1;
    double dt = s->model.cfl * dtp;
    if (s->dt_visc < dt) dt = s->dt_visc;
    if (dt_cap > 0.0 && dt_cap < dt) dt = dt_cap;
    if (!(dt > 0.0) || !isfinite(dt)) {
        snprintf(err, errlen, "step %ld (t = %.6g s): the time step limit is %g s (a non-finite "
                 "or vanishing acceleration or sound-speed term)", s->step + 1, s->t, dt);
        return SL_STEP_BAD_DT;
    }
    s->dt = dt;
    return 0;
}

static const char *health_reason(int code)
{
    switch (code) {
    case SL_HEALTH_NAN: return "a field is NaN or Inf";
    case SL_HEALTH_DENSITY: return "density deviation |rho/rho0 - 1| exceeds run.density_tolerance";
    case SL_HEALTH_DOMAIN: return "the particle left the domain";
    default: return "unknown";
    }
}

static int describe_failure(sl_sim *s, char *err, size_t errlen)
{
    char dl[256];
    if (s->b->ops->download(s->b, &s->host, dl, sizeof(dl)) != 0) {
        snprintf(err, errlen, "step %ld: health check failed (%s); %s", s->step,
                 health_reason(s->health.code), dl);
        return SL_STEP_UNHEALTHY;
    }
    size_t i = (size_t)s->health.first_bad;
    const sl_particles *p = &s->host;
    char limit[96] = "";
    if (s->health.code == SL_HEALTH_NAN) {
        const double v[7] = {p->x[i], p->y[i], p->z[i], p->vx[i], p->vy[i], p->vz[i], p->rho[i]};
        const char *names[7] = {"x", "y", "z", "vx", "vy", "vz", "rho"};
        snprintf(limit, sizeof(limit), "; non-finite:");
        for (int k = 0; k < 7; k++)
            if (!isfinite(v[k])) {
                size_t used = strlen(limit);
                snprintf(limit + used, sizeof(limit) - used, " %s", names[k]);
            }
    } else if (s->health.code == SL_HEALTH_DENSITY)
        snprintf(limit, sizeof(limit), ", |rho/rho0 - 1| = %.3g > %.3g", fabs(p->rho[i] / s->model.rho0 - 1.0),
                 s->model.rho_tol);
    snprintf(err, errlen,
             "step %ld (t = %.6g s): particle id %u (%s) at (%.6g, %.6g, %.6g) m: %s "
             "(v = (%.4g, %.4g, %.4g) m/s, rho = %.6g kg/m^3%s)",
             s->step, s->t, p->id[i], p->kind[i] == SL_KIND_FLUID ? "fluid" : "boundary",
             p->x[i], p->y[i], p->z[i], health_reason(s->health.code), p->vx[i], p->vy[i],
             p->vz[i], p->rho[i], limit);
    return SL_STEP_UNHEALTHY;
}

static int integrate(sl_sim *s, double dt_cap, char *err, size_t errlen)
{
    sl_backend *b = s->b;
    int rc;
    if (rates(b, err, errlen) != 0) return SL_STEP_ERROR;
    if ((rc = choose_dt(s, dt_cap, err, errlen)) != 0) return rc;
    if (s->scene.integrator == SL_INTEG_VERLET) {
        int euler = s->step % s->scene.verlet_steps == 0;
        return b->ops->verlet(b, s->dt, euler, err, errlen) != 0 ? SL_STEP_ERROR : 0;
    }
    if (b->ops->sym_predict(b, s->dt, err, errlen) != 0) return SL_STEP_ERROR;
    if (rates(b, err, errlen) != 0) return SL_STEP_ERROR;
    return b->ops->sym_correct(b, s->dt, err, errlen) != 0 ? SL_STEP_ERROR : 0;
}

int sl_sim_step(sl_sim *s, double dt_cap, char *err, size_t errlen)
{
    int rc = integrate(s, dt_cap, err, errlen);
    if (rc != 0) return rc;
    s->t += s->dt;
    s->step++;
    if (s->b->ops->health(s->b, &s->health, err, errlen) != 0) return SL_STEP_ERROR;
    if (s->health.max_rho_dev > s->max_rho_dev) s->max_rho_dev = s->health.max_rho_dev;
    if (s->health.first_bad >= 0) return describe_failure(s, err, errlen);
    return s->b->ops->backup(s->b, err, errlen) != 0 ? SL_STEP_ERROR : SL_STEP_OK;
}

int sl_sim_download(sl_sim *s, char *err, size_t errlen)
{
    if (s->b->ops->eos(s->b, err, errlen) != 0) return -1;
    return s->b->ops->download(s->b, &s->host, err, errlen);
}

int sl_sim_restore_last_good(sl_sim *s, char *err, size_t errlen)
{
    return s->b->ops->restore(s->b, err, errlen);
}

/* ---- a whole run ---- */

static double sl_min_d(double a, double b) { return a < b ? a : b; }

typedef struct run_ctx {
    sl_sim sim;
    sl_output out;
    FILE *log;
    double t_stop, next_out, wall0, last_progress;
    long steps0;
} run_ctx;

static int write_snapshot(run_ctx *c, const char *name, int in_series, char *err, size_t errlen)
{
    if (sl_sim_download(&c->sim, err, errlen) != 0) return -1;
    return sl_output_write_snapshot(&c->out, &c->sim.host, c->sim.t, c->sim.step, name,
                                    in_series, err, errlen);
}

static void progress(run_ctx *c, int force)
{
    double now = sl_wall_time();
    if (!force && now - c->last_progress < 2.0) return;
    c->last_progress = now;
    double el = now - c->wall0, rate = el > 0 ? c->sim.step / el : 0.0;
    double sim_rate = el > 0 ? c->sim.t / el : 0.0;
    double eta = sim_rate > 0 ? (c->t_stop - c->sim.t) / sim_rate : 0.0;
    sl_log("  t = %.5g / %.5g s  step %ld  dt %.3g s  %.1f steps/s  max|rho/rho0-1| %.2e  ETA %.0f s\n",
           c->sim.t, c->t_stop, c->sim.step, c->sim.dt, rate, c->sim.health.max_rho_dev, eta);
}

static int open_run_folder(run_ctx *c, const sl_scene *sc, const sl_run_options *o,
                           const char *dir, char *err, size_t errlen)
{
    char path[1200];
    if (sl_output_prepare_dir(dir, o->force, err, errlen) != 0) return -1;
    snprintf(path, sizeof(path), "%s/scene.yaml", dir);
    if (sl_output_copy_file(sc->path, path, err, errlen) != 0) return -1;
    /* the overrides, one per line: scene.yaml plus these is the scene that ran */
    size_t used = 0, cap = 64;
    for (int k = 0; k < o->n_overrides; k++) cap += strlen(o->overrides[k]) + 1;
    char *text = malloc(cap);
    if (!text) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    text[0] = 0;
    for (int k = 0; k < o->n_overrides; k++)
        used += (size_t)snprintf(text + used, cap - used, "%s\n", o->overrides[k]);
    snprintf(path, sizeof(path), "%s/overrides.txt", dir);
    int rc = sl_output_write_text(path, text, err, errlen);
    free(text);
    if (rc != 0) return -1;
    snprintf(path, sizeof(path), "%s/log.txt", dir);
    c->log = fopen(path, "w");
    if (!c->log) {
        snprintf(err, errlen, "%s: cannot write the log", path);
        return -1;
    }
    sl_log_to_file(c->log);
    return sl_output_open(&c->out, dir, sc->dim, sc->float64, err, errlen);
}

static void log_header(run_ctx *c, const sl_run_options *o)
{
    const sl_sim *s = &c->sim;
    sl_log("sluice %s  %s\n", SLUICE_VERSION, o->argv_line ? o->argv_line : "");
    sl_log("scene %s (%s): %zu particles (%zu fluid), %dD, dp %.4g m, h %.4g m\n", s->scene.name,
           s->scene.path, s->model.n, sl_particles_count_kind(&s->host, SL_KIND_FLUID),
           s->model.dim, s->scene.dp, s->model.h);
    sl_log("backend %s: %s\n", s->b->name, s->b->device);
    if (s->scene.integrator == SL_INTEG_VERLET && s->dt_visc < s->model.cfl * s->model.h / s->model.c0)
        sl_log("warning: the viscous limit C h^2/nu sets dt; Verlet's leapfrog is unstable for such "
               "viscosity-dominated flow (docs/physics.md): use numerics.integrator: symplectic\n");
}

/* advanced: the bad state is one step past the last good one (else nothing moved yet) */
static int fail_health(run_ctx *c, const char *why, int advanced, char *err, size_t errlen)
{
    char e2[512];
    sl_log_err("error: health check failed at %s\n", why);
    if (write_snapshot(c, "failed", 0, e2, sizeof(e2)) != 0) sl_log_err("error: %s\n", e2);
    long bad_step = c->sim.step;
    if (!advanced) {
        if (write_snapshot(c, "last_good", 0, e2, sizeof(e2)) != 0) sl_log_err("error: %s\n", e2);
    } else if (sl_sim_restore_last_good(&c->sim, e2, sizeof(e2)) == 0) {
        c->sim.t -= c->sim.dt;
        c->sim.step--;
        if (write_snapshot(c, "last_good", 0, e2, sizeof(e2)) != 0) sl_log_err("error: %s\n", e2);
        else sl_log_err("wrote %s/failed.h5 (step %ld) and %s/last_good.h5 (step %ld)\n",
                        c->out.dir, bad_step, c->out.dir, c->sim.step);
    }
    snprintf(err, errlen, "health check failed at %s", why);
    return 1;
}

static int time_loop(run_ctx *c, const sl_run_options *o, char *err, size_t errlen)
{
    sl_sim *s = &c->sim;
    double interval = s->scene.output_interval;
    c->next_out = interval;
    while (s->t < c->t_stop * (1.0 - 1e-12) && (o->max_steps <= 0 || s->step < o->max_steps)) {
        char why[1024];
        double cap = sl_min_d(c->t_stop, c->next_out) - s->t;   /* land on output times */
        int rc = sl_sim_step(s, cap, why, sizeof(why));
        if (rc == SL_STEP_UNHEALTHY || rc == SL_STEP_BAD_DT)
            return fail_health(c, why, rc == SL_STEP_UNHEALTHY, err, errlen);
        if (rc != SL_STEP_OK) {
            snprintf(err, errlen, "%s", why);
            return 1;
        }
        if (s->t >= c->next_out * (1.0 - 1e-9)) {
            if (write_snapshot(c, NULL, 1, err, errlen) != 0) return 1;
            while (c->next_out <= s->t * (1.0 + 1e-9)) c->next_out += interval;
        }
        if (!o->quiet) progress(c, 0);
    }
    if (c->out.n_snaps == 0 || c->out.snap_time[c->out.n_snaps - 1] < s->t)
        if (write_snapshot(c, NULL, 1, err, errlen) != 0) return 1;
    return 0;
}

static void summarise(run_ctx *c, sl_run_summary *sum)
{
    memset(sum, 0, sizeof(*sum));
    sum->steps = c->sim.step;
    sum->t_end = c->sim.t;
    sum->wall_s = sl_wall_time() - c->wall0;
    sum->n = c->sim.model.n;
    sum->particle_steps_per_s = sum->wall_s > 0 ? (double)sum->n * sum->steps / sum->wall_s : 0;
    sum->max_rho_dev = c->sim.max_rho_dev;
    sum->snapshots = c->out.n_snaps;
    snprintf(sum->out_dir, sizeof(sum->out_dir), "%s", c->out.dir);
    sl_log("summary: %ld steps to t = %.6g s in %.2f s wall, %zu particles, %.3e particle-steps/s, "
           "max |rho/rho0 - 1| = %.3e, %d snapshots in %s\n", sum->steps, sum->t_end, sum->wall_s,
           sum->n, sum->particle_steps_per_s, sum->max_rho_dev, sum->snapshots, sum->out_dir);
}

int sl_run(const sl_scene *sc, const sl_run_options *o, sl_run_summary *sum, char *err,
           size_t errlen)
{
    run_ctx c;
    memset(&c, 0, sizeof(c));
    char dir[1024];
    if (o->out_dir) snprintf(dir, sizeof(dir), "%s", o->out_dir);
    else snprintf(dir, sizeof(dir), "runs/%s", sc->name);
    if (sl_sim_create(&c.sim, sc, &o->backend, err, errlen) != 0) return 2;
    if (open_run_folder(&c, sc, o, dir, err, errlen) != 0) {
        sl_sim_destroy(&c.sim);
        if (c.log) fclose(c.log);
        sl_log_to_file(NULL);
        return c.log ? 1 : 2;
    }
    log_header(&c, o);
    c.t_stop = o->until > 0.0 ? o->until : sc->t_end;
    c.wall0 = c.last_progress = sl_wall_time();
    int rc = write_snapshot(&c, NULL, 1, err, errlen) != 0 ? 1 : time_loop(&c, o, err, errlen);
    if (!o->quiet && rc == 0) progress(&c, 1);
    summarise(&c, sum);
    sl_output_close(&c.out);
    sl_sim_destroy(&c.sim);
    sl_log_to_file(NULL);
    fclose(c.log);
    return rc;
}
