/* sim.c: the time loop and a whole run with output (see include/sluice/sim.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "sluice/sim.h"
#include "sluice/output.h"
#include "log.h"
#include "params.h"
#include "setup.h"

static int describe_failure(sl_sim *s, char *err, size_t errlen);

static int create_bodies_buffers(sl_sim *s, char *err, size_t errlen)
{
    int nb = s->bodies.n;
    if (nb == 0) return 0;
    s->bodies_good = malloc((size_t)nb * sizeof(sl_body));
    s->body_buf = malloc((size_t)nb * SL_BODY_STATE * sizeof(double));
    if (s->bodies_good && s->body_buf) {
        memcpy(s->bodies_good, s->bodies.b, (size_t)nb * sizeof(sl_body));
        return 0;
    }
    snprintf(err, errlen, "%s: out of memory for %d bodies", s->scene.path, nb);
    return -1;
}

/* the bodies' state to the backend, which places their particles */
static int place_bodies(sl_sim *s, char *err, size_t errlen)
{
    if (s->bodies.n == 0) return 0;
    sl_bodies_state(&s->bodies, s->body_buf);
    return s->b->ops->body_place(s->b, s->body_buf, err, errlen);
}

static int upload_bodies(sl_sim *s, char *err, size_t errlen)
{
    if (s->bodies.n == 0) return 0;
    if (!s->b->ops->bodies_upload) {
        snprintf(err, errlen, "%s: the %s backend does not support solids yet", s->scene.path,
                 s->b->name);
        return -1;
    }
    if (s->b->ops->bodies_upload(s->b, s->bodies.first, s->bodies.r0, err, errlen) != 0) return -1;
    return place_bodies(s, err, errlen);
}

int sl_sim_create(sl_sim *s, const sl_scene *sc, const sl_backend_request *req, char *err,
                  size_t errlen)
{
    memset(s, 0, sizeof(*s));
    s->scene = *sc;
    if (sl_setup_build(sc, &s->model, &s->host, err, errlen) != 0) return -1;
    if (sl_solids_build(sc, &s->model, &s->host, &s->bodies, err, errlen) != 0) {
        sl_particles_free(&s->host);
        return -1;
    }
    s->dt_visc = sl_setup_viscous_dt(&s->model);
    s->dt_dem = INFINITY;
    size_t nfluid = 0;
    for (size_t i = 0; i < s->host.n; i++) nfluid += s->host.kind[i] == SL_KIND_FLUID;
    if (sl_drive_init(&s->drive, sc, nfluid, err, errlen) != 0) {
        sl_bodies_free(&s->bodies);
        sl_particles_free(&s->host);
        return -1;
    }
    if (sl_contacts_init(&s->contacts, sc, &s->bodies, err, errlen) != 0) {
        sl_bodies_free(&s->bodies);
        sl_particles_free(&s->host);
        return -1;
    }
    if (create_bodies_buffers(s, err, errlen) != 0 ||
        sl_backend_create(req, &s->model, &s->b, err, errlen) != 0 ||
        s->b->ops->upload(s->b, &s->host, err, errlen) != 0 ||
        upload_bodies(s, err, errlen) != 0 ||
        s->b->ops->backup(s->b, err, errlen) != 0 ||
        s->b->ops->health(s->b, &s->health, err, errlen) != 0) {
        sl_sim_destroy(s);
        return -1;
    }
    s->max_rho_dev = s->health.max_rho_dev;
    if (sl_drive_measure(&s->drive, s->b, err, errlen) != 0) {
        sl_sim_destroy(s);
        return -1;
    }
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
    sl_bodies_free(&s->bodies);
    sl_contacts_free(&s->contacts);
    sl_contacts_free(&s->contacts_good);
    free(s->bodies_good);
    free(s->body_buf);
    s->bodies_good = NULL;
    s->body_buf = NULL;
}

/* The neighbour search of a rate evaluation: the cell sort, every time; or with a Verlet list
 * (kernels/cells.h), the sort and a new list only once some particle has moved half the skin
 * since the last build (every pair within the support is then still listed). The test is on the
 * backend's working-precision displacements, the same bytes on every backend, so every backend
 * builds at the same evaluations. */
static int neighbours(sl_sim *s, char *err, size_t errlen)
{
    sl_backend *b = s->b;
    if (!b->model.verlet_list) return b->ops->sort(b, err, errlen);
    /* the margin keeps the argument exact through the working precision's rounding of the
     * distances the list was built from */
    double d2, half = 0.5 * b->model.list_skin * (1.0 - 1e-5);
    if (b->ops->list_drift(b, &d2, err, errlen) != 0) return -1;
    if (d2 <= half * half) return 0;
    s->list_builds++;
    return b->ops->sort(b, err, errlen) != 0 ? -1 : b->ops->list_build(b, err, errlen);
}

/* neighbours, wall state (mDBC), pressure, viscosity (rheology), interactions, the force on
 * each body: the rates at the current state. A stage whose module the scene does not use is
 * not called. */
static int rates(sl_sim *s, double tau, char *err, size_t errlen)
{
    sl_backend *b = s->b;
    const sl_model *m = &b->model;
    if (neighbours(s, err, errlen) != 0) return -1;
    if (m->walls == SL_WALLS_MDBC && b->ops->walls(b, err, errlen) != 0) return -1;
    if (b->ops->eos(b, err, errlen) != 0) return -1;
    if (m->rheology && b->ops->rheology(b, err, errlen) != 0) return -1;
    if (b->ops->forces(b, err, errlen) != 0) return -1;
    if (s->bodies.n == 0) return 0;
    if (b->ops->body_sums(b, s->body_buf, err, errlen) != 0) return -1;
    sl_bodies_set_forces(&s->bodies, s->body_buf);
    sl_contacts_forces(&s->contacts, &s->bodies, tau);
    return 0;
}

static int choose_dt(sl_sim *s, double dt_cap, char *err, size_t errlen)
{
    double dtp;
    if (s->b->ops->min_dtp(s->b, &dtp, err, errlen) != 0) return -1;
    double dt = s->model.cfl * dtp;
    if (s->dt_visc < dt) dt = s->dt_visc;
    s->dt_dem = sl_contacts_dt(&s->contacts, dt);
    if (s->dt_dem < dt) dt = s->dt_dem;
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

static const char *kind_name(int32_t kind, char *buf, size_t len)
{
    if (kind == SL_KIND_FLUID) return "fluid";
    if (kind == SL_KIND_BOUNDARY) return "boundary";
    snprintf(buf, len, "of body %d", (int)(kind - SL_KIND_BODY));
    return buf;
}

static int describe_failure(sl_sim *s, char *err, size_t errlen)
{
    char dl[256], kname[32];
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
             s->step, s->t, p->id[i], kind_name(p->kind[i], kname, sizeof kname),
             p->x[i], p->y[i], p->z[i], health_reason(s->health.code), p->vx[i], p->vy[i],
             p->vz[i], p->rho[i], limit);
    return SL_STEP_UNHEALTHY;
}

static int integrate(sl_sim *s, double dt_cap, char *err, size_t errlen)
{
    sl_backend *b = s->b;
    int rc;
    if (rates(s, 0.0, err, errlen) != 0) return SL_STEP_ERROR;
    if ((rc = choose_dt(s, dt_cap, err, errlen)) != 0) return rc;
    const int shift = s->model.shifting;
    if (s->scene.integrator == SL_INTEG_VERLET) {
        int euler = s->step % s->scene.verlet_steps == 0;
        if ((shift && b->ops->shift_prepare(b, s->dt, err, errlen) != 0) ||
            b->ops->verlet(b, s->dt, euler, err, errlen) != 0 ||
            (shift && b->ops->shift_apply(b, err, errlen) != 0))
            return SL_STEP_ERROR;
        if (s->bodies.n) sl_bodies_verlet(&s->bodies, s->dt, euler);
        sl_contacts_commit(&s->contacts, s->dt);
        return place_bodies(s, err, errlen) != 0 ? SL_STEP_ERROR : 0;
    }
    if (b->ops->sym_predict(b, s->dt, err, errlen) != 0) return SL_STEP_ERROR;
    if (s->bodies.n) sl_bodies_predict(&s->bodies, s->dt);
    if (place_bodies(s, err, errlen) != 0 || rates(s, 0.5 * s->dt, err, errlen) != 0)
        return SL_STEP_ERROR;
    /* shifting (kernels/shifting.h): the shifts and their density changes at the positions and
     * velocities the mid-step forces saw, taken after the corrector */
    if ((shift && b->ops->shift_prepare(b, s->dt, err, errlen) != 0) ||
        b->ops->sym_correct(b, s->dt, err, errlen) != 0 ||
        (shift && b->ops->shift_apply(b, err, errlen) != 0))
        return SL_STEP_ERROR;
    if (s->bodies.n) sl_bodies_correct(&s->bodies, s->dt);
    sl_contacts_commit(&s->contacts, s->dt);
    return place_bodies(s, err, errlen) != 0 ? SL_STEP_ERROR : 0;
}

/* the drive's new body force acts on the bodies too (as the pressure gradient on the liquid
 * they displace, src/bodies.c); rc: that of the drive's update */
static int set_drive(sl_sim *s, int rc)
{
    if (rc == 0) s->bodies.body_force[0] = s->drive.force[0];
    return rc;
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
    if (s->drive.on && set_drive(s, sl_drive_update(&s->drive, s->b, s->dt, err, errlen)) != 0)
        return SL_STEP_ERROR;
    if (s->bodies.n)
        memcpy(s->bodies_good, s->bodies.b, (size_t)s->bodies.n * sizeof(sl_body));
    if (s->contacts.on && sl_contacts_copy(&s->contacts_good, &s->contacts) != 0) {
        snprintf(err, errlen, "step %ld: out of memory keeping %zu contacts", s->step, s->contacts.n);
        return SL_STEP_ERROR;
    }
    return s->b->ops->backup(s->b, err, errlen) != 0 ? SL_STEP_ERROR : SL_STEP_OK;
}

int sl_sim_download(sl_sim *s, char *err, size_t errlen)
{
    if (s->b->ops->eos(s->b, err, errlen) != 0) return -1;
    return s->b->ops->download(s->b, &s->host, err, errlen);
}

int sl_sim_restore_last_good(sl_sim *s, char *err, size_t errlen)
{
    if (s->b->ops->restore(s->b, err, errlen) != 0) return -1;
    if (s->bodies.n == 0) return 0;
    memcpy(s->bodies.b, s->bodies_good, (size_t)s->bodies.n * sizeof(sl_body));
    if (s->contacts.on && sl_contacts_copy(&s->contacts, &s->contacts_good) != 0) {
        snprintf(err, errlen, "out of memory restoring %zu contacts", s->contacts_good.n);
        return -1;
    }
    return place_bodies(s, err, errlen);
}

/* ---- a whole run ---- */

#include "sluice_build_info.h"   /* SLUICE_BUILD_INFO: compiler, build type, backends */

static double sl_min_d(double a, double b) { return a < b ? a : b; }

typedef struct run_ctx {
    uint64_t scene_hash;   /* of the scene file's bytes and the overrides */
    sl_sim sim;
    sl_output out;
    FILE *log;
    double t_stop, next_out, wall0, last_progress, t0;
    double ckpt_every, next_ckpt, ckpt_t;   /* ckpt_t: time of the last checkpoint written, -1 none */
    long steps0;
    FILE *bodies_csv;      /* RUN/bodies.csv (solids only) */
    double next_body_row;
    FILE *drive_csv;       /* RUN/drive.csv (forces.mean_velocity only) */
    long drive_row_step;   /* the step of its last row (-1: none yet) */
} run_ctx;

static double next_multiple(double t, double interval);

#define BODIES_CSV "bodies.csv"
#define BODIES_HEADER "t_s,step,body,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s," \
    "wz_rad_s,q0,q1,q2,q3,fx_N,fy_N,fz_N,tx_N_m,ty_N_m,tz_N_m\n"

/* one row per body: centre (not wrapped into periodic axes), velocity, angular velocity,
 * orientation, fluid force and torque (per metre of depth in 2D) */
static int write_body_rows(run_ctx *c, char *err, size_t errlen)
{
    const sl_sim *s = &c->sim;
    for (int k = 0; k < s->bodies.n; k++) {
        const sl_body *b = &s->bodies.b[k];
        fprintf(c->bodies_csv, "%.9g,%ld,%d", s->t, s->step, k);
        const double *v[6] = {b->x, b->v, b->w, b->q, b->f_fluid, b->t_fluid};
        const int len[6] = {3, 3, 3, 4, 3, 3};
        for (int a = 0; a < 6; a++)
            for (int j = 0; j < len[a]; j++) fprintf(c->bodies_csv, ",%.9g", v[a][j]);
        fputc('\n', c->bodies_csv);
    }
    if (fflush(c->bodies_csv) != 0 || ferror(c->bodies_csv)) {
        snprintf(err, errlen, "%s/%s: cannot write: %s", c->out.dir, BODIES_CSV, strerror(errno));
        return -1;
    }
    return 0;
}

/* keeps the header and the rows up to step step_keep, the second column (a resumed run
 * rewrites what follows; the step, unlike the printed time, is exact) */
static int trim_csv_rows(const char *path, long step_keep, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    size_t cap = 1 << 16, len = 0;
    char *out = malloc(cap), line[1024];
    while (out && fgets(line, sizeof line, f)) {
        char *end, *comma = strchr(line, ',');
        long step = comma ? strtol(comma + 1, &end, 10) : -1;
        int keep = len == 0 || (comma && end != comma + 1 && step <= step_keep);
        size_t n = strlen(line);
        if (keep && len + n + 1 > cap) {
            char *q = realloc(out, cap *= 2);
            if (!q) { free(out); out = NULL; break; }
            out = q;
        }
        if (keep) { memcpy(out + len, line, n); len += n; }
    }
    fclose(f);
    if (!out) {
        snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    out[len] = 0;
    int rc = sl_output_write_text(path, out, err, errlen);
    free(out);
    return rc;
}

/* RUN/name for rows against time: a new file with its header, or on a resume the rows up to the
 * checkpoint's time, to be continued */
static FILE *open_rows(run_ctx *c, const char *name, const char *header, int resumed, char *err,
                       size_t errlen)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/%s", c->out.dir, name);
    if (resumed && trim_csv_rows(path, c->sim.step, err, errlen) != 0) return NULL;
    int fresh = access(path, F_OK) != 0;
    FILE *f = fopen(path, resumed ? "a" : "w");
    if (!f) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        return NULL;
    }
    if (fresh || !resumed) fputs(header, f);
    return f;
}

#define DRIVE_CSV "drive.csv"
#define DRIVE_HEADER "t_s,step,mean_velocity_m_s,target_m_s,body_force_x_m_s2\n"

/* the drive's measured mean velocity and the body force it applies next; a row at every
 * snapshot of the series, and with solids at every body row (one per step) */
static int write_drive_row(run_ctx *c, char *err, size_t errlen)
{
    const sl_sim *s = &c->sim;
    if (!c->drive_csv || s->step == c->drive_row_step) return 0;
    c->drive_row_step = s->step;
    fprintf(c->drive_csv, "%.9g,%ld,%.9g,%.9g,%.9g\n", s->t, s->step, s->drive.mean,
            s->drive.target, s->drive.force[0]);
    if (fflush(c->drive_csv) != 0 || ferror(c->drive_csv)) {
        snprintf(err, errlen, "%s/%s: cannot write: %s", c->out.dir, DRIVE_CSV, strerror(errno));
        return -1;
    }
    return 0;
}

static int open_drive_rows(run_ctx *c, int resumed, char *err, size_t errlen)
{
    c->drive_row_step = resumed ? c->sim.step : -1;
    if (!c->sim.drive.on) return 0;
    c->drive_csv = open_rows(c, DRIVE_CSV, DRIVE_HEADER, resumed, err, errlen);
    return c->drive_csv ? 0 : -1;
}

static int open_body_rows(run_ctx *c, int resumed, char *err, size_t errlen)
{
    if (open_drive_rows(c, resumed, err, errlen) != 0) return -1;
    if (c->sim.bodies.n == 0) return 0;
    c->bodies_csv = open_rows(c, BODIES_CSV, BODIES_HEADER, resumed, err, errlen);
    if (!c->bodies_csv) return -1;
    if (resumed) {
        c->next_body_row = next_multiple(c->sim.t, c->sim.scene.body_interval);
        return 0;
    }
    c->next_body_row = c->sim.scene.body_interval;
    return write_body_rows(c, err, errlen);
}

static int write_snapshot(run_ctx *c, const char *name, int in_series, char *err, size_t errlen)
{
    if (sl_sim_download(&c->sim, err, errlen) != 0 ||
        sl_output_write_snapshot(&c->out, &c->sim.host, c->sim.t, c->sim.step, name, in_series,
                                 err, errlen) != 0)
        return -1;
    return in_series ? write_drive_row(c, err, errlen) : 0;
}

/* A Verlet list's state: its reference positions, as checkpoint fields list_x0, list_y0 (and
 * list_z0), when a list holds. With them a resumed run rebuilds the very list (same positions,
 * same order), so it gives the bytes of the run that did not stop. */
static const char *const list_ref_name[3] = {"list_x0", "list_y0", "list_z0"};

static int add_list_reference(sl_sim *s, sl_checkpoint *k, char *err, size_t errlen)
{
    for (int a = 0; a < s->model.dim; a++) {
        int i = k->nfields, valid = 0;
        k->field[i] = malloc(k->n * k->real_size + 8);
        if (!k->field[i]) return -1;
        k->nfields++;   /* sl_checkpoint_free frees it */
        if (s->b->ops->list_reference(s->b, a, k->field[i], &valid, err, errlen) != 0) return -1;
        if (!valid) {   /* no list holds (the same for every axis, so a == 0): no list fields */
            free(k->field[i]);
            k->field[i] = NULL;
            k->nfields--;
            return 0;
        }
        snprintf(k->field_name[i], sizeof(k->field_name[i]), "%s", list_ref_name[a]);
    }
    return 0;
}

/* the checkpoint's field named name, or -1 */
static int checkpoint_field(const sl_checkpoint *k, const char *name)
{
    for (int i = 0; i < k->nfields; i++)
        if (!strcmp(k->field_name[i], name)) return i;
    return -1;
}

/* the list of the checkpoint: the cells and the list made at the reference positions (whose
 * sort keeps the checkpoint's order), then the positions put back */
static int restore_list(sl_sim *s, const sl_checkpoint *k, const char *path, char *err,
                        size_t errlen)
{
    sl_backend *b = s->b;
    const int dim = s->model.dim;
    void *cur[3] = {NULL, NULL, NULL};
    uint32_t *ids = malloc(k->n * 4 + 4);
    int rc = ids ? 0 : -1;
    for (int a = 0; a < dim && rc == 0; a++) {
        cur[a] = malloc(k->n * k->real_size + 8);
        rc = cur[a] ? b->ops->read_field(b, (sl_field)(SL_F_X + a), cur[a], err, errlen) : -1;
        if (rc == 0)
            rc = b->ops->write_field(b, (sl_field)(SL_F_X + a),
                                     k->field[checkpoint_field(k, list_ref_name[a])], err, errlen);
    }
    if (rc == 0) rc = b->ops->sort(b, err, errlen);
    if (rc == 0) rc = b->ops->list_build(b, err, errlen);
    if (rc == 0) rc = b->ops->read_ufield(b, SL_U_ID, ids, err, errlen);
    if (rc == 0 && memcmp(ids, k->id, k->n * 4) != 0) {
        snprintf(err, errlen, "%s: its Verlet list positions do not give its particle order",
                 path);
        rc = -1;
    }
    for (int a = 0; a < dim && rc == 0; a++)
        rc = b->ops->write_field(b, (sl_field)(SL_F_X + a), cur[a], err, errlen);
    if (rc != 0 && !err[0]) snprintf(err, errlen, "%s: out of memory for its Verlet list", path);
    for (int a = 0; a < dim; a++) free(cur[a]);
    free(ids);
    return rc;
}

/* the backend's arrays, as they are, with the loop state */
static int write_checkpoint(run_ctx *c, char *err, size_t errlen)
{
    sl_sim *s = &c->sim;
    sl_backend *b = s->b;
    sl_checkpoint k;
    memset(&k, 0, sizeof(k));
    k.time = s->t;
    k.dt = s->dt;
    k.step = s->step;
    k.next_output = c->next_out;
    k.next_checkpoint = c->next_ckpt;
    k.checkpoint_every = c->ckpt_every;
    k.max_rho_dev = s->max_rho_dev;
    k.dim = s->model.dim;
    k.n = s->model.n;
    k.real_size = b->real_size;
    snprintf(k.backend, sizeof(k.backend), "%s", b->name);
    snprintf(k.scene, sizeof(k.scene), "%s", s->scene.name);
    k.scene_hash = c->scene_hash;
    int rc = 0;
    for (int f = 0; f < SL_F_COUNT && rc == 0; f++) {
        if (!sl_field_present(&s->model, (sl_field)f)) continue;
        int i = k.nfields++;
        snprintf(k.field_name[i], sizeof(k.field_name[i]), "%s", sl_field_name((sl_field)f));
        k.field[i] = malloc(k.n * k.real_size + 8);
        rc = k.field[i] ? b->ops->read_field(b, (sl_field)f, k.field[i], err, errlen) : -1;
    }
    if (rc == 0 && s->model.verlet_list) rc = add_list_reference(s, &k, err, errlen);
    k.id = malloc(k.n * 4 + 4);
    k.kind = malloc(k.n * 4 + 4);
    if (rc == 0 && (!k.id || !k.kind)) rc = -1;
    if (rc == 0) rc = b->ops->read_ufield(b, SL_U_ID, k.id, err, errlen);
    if (rc == 0) rc = b->ops->read_ufield(b, SL_U_KIND, k.kind, err, errlen);
    if (rc == 0 && s->bodies.n > 0) {
        k.nbody_values = (size_t)s->bodies.n * SL_BODY_PACKED;
        k.bodies = malloc(k.nbody_values * sizeof(double));
        if (k.bodies) sl_bodies_pack(&s->bodies, k.bodies);
        else rc = -1;
    }
    if (rc == 0 && s->contacts.on) {
        k.has_contacts = 1;
        k.ncontact_values = s->contacts.n * SL_CONTACT_PACKED;
        k.contacts = malloc((k.ncontact_values ? k.ncontact_values : 1) * sizeof(double));
        if (k.contacts) sl_contacts_pack(&s->contacts, k.contacts);
        else rc = -1;
    }
    if (s->drive.on) {
        k.has_drive = 1;
        sl_drive_pack(&s->drive, k.drive);
    }
    if (rc == 0) rc = sl_checkpoint_write(&c->out, &k, err, errlen);
    else if (!err[0]) snprintf(err, errlen, "checkpoint: out of memory");
    if (rc == 0) c->ckpt_t = s->t;
    sl_checkpoint_free(&k);
    return rc;
}

/* FNV-1a over the scene file's bytes and each override with its newline: what a run ran */
static uint64_t scene_hash(const char *path, const char *const *ov, int nov)
{
    uint64_t h = 1469598103934665603ull;
    FILE *f = fopen(path, "rb");
    int ch;
    while (f && (ch = getc(f)) != EOF) h = (h ^ (uint64_t)(unsigned char)ch) * 1099511628211ull;
    if (f) fclose(f);
    for (int k = 0; k < nov; k++)
        for (const char *p = ov[k];; p++) {
            h = (h ^ (uint64_t)(unsigned char)(*p ? *p : '\n')) * 1099511628211ull;
            if (!*p) break;
        }
    return h;
}

/* puts a checkpoint's arrays into the freshly built simulation, after checking they fit it */
static int load_checkpoint(run_ctx *c, const sl_checkpoint *k, const char *path, char *err,
                           size_t errlen)
{
    sl_sim *s = &c->sim;
    sl_backend *b = s->b;
    if (k->scene_hash != c->scene_hash) {
        snprintf(err, errlen, "%s: was written for another scene: scene.yaml or overrides.txt of "
                 "the run folder changed since it was written", path);
        return -1;
    }
    if (k->n != s->model.n || k->dim != s->model.dim || k->real_size != b->real_size) {
        snprintf(err, errlen, "%s: holds %zu particles, %dD, %zu-byte reals, but the scene builds "
                 "%zu, %dD, %zu-byte: scene.yaml or overrides.txt changed since it was written",
                 path, k->n, k->dim, k->real_size, s->model.n, s->model.dim, b->real_size);
        return -1;
    }
    int expected = 0;
    for (int f = 0; f < SL_F_COUNT; f++) {
        if (!sl_field_present(&s->model, (sl_field)f)) continue;
        expected++;
        int i = 0;
        while (i < k->nfields && strcmp(k->field_name[i], sl_field_name((sl_field)f)) != 0) i++;
        if (i == k->nfields) {
            snprintf(err, errlen, "%s: has no field '%s', which this scene's modules need",
                     path, sl_field_name((sl_field)f));
            return -1;
        }
        if (b->ops->write_field(b, (sl_field)f, k->field[i], err, errlen) != 0) return -1;
    }
    int listed = 0;
    for (int a = 0; a < 3; a++) listed += checkpoint_field(k, list_ref_name[a]) >= 0;
    if (listed != 0 && (!s->model.verlet_list || listed != s->model.dim)) {
        snprintf(err, errlen, "%s: holds %d Verlet list axes, this scene %s", path, listed,
                 s->model.verlet_list ? "needs one per dimension" : "keeps no Verlet list");
        return -1;
    }
    if (expected + listed != k->nfields) {
        snprintf(err, errlen, "%s: has %d fields, this scene's modules use %d", path,
                 k->nfields - listed, expected);
        return -1;
    }
    if (k->nbody_values != (size_t)s->bodies.n * SL_BODY_PACKED) {
        snprintf(err, errlen, "%s: holds the state of %zu bodies, the scene has %d", path,
                 k->nbody_values / SL_BODY_PACKED, s->bodies.n);
        return -1;
    }
    if (s->bodies.n > 0) {
        sl_bodies_unpack(&s->bodies, k->bodies);
        memcpy(s->bodies_good, s->bodies.b, (size_t)s->bodies.n * sizeof(sl_body));
    }
    if (k->has_contacts != s->contacts.on) {
        snprintf(err, errlen, "%s: %s contact state, the scene has %s contacts section", path,
                 k->has_contacts ? "holds" : "holds no", s->contacts.on ? "a" : "no");
        return -1;
    }
    if (s->contacts.on &&
        (sl_contacts_unpack(&s->contacts, k->contacts, k->ncontact_values / SL_CONTACT_PACKED) != 0 ||
         sl_contacts_copy(&s->contacts_good, &s->contacts) != 0)) {
        snprintf(err, errlen, "%s: out of memory for its contacts", path);
        return -1;
    }
    if (k->has_drive != s->drive.on) {
        snprintf(err, errlen, "%s: %s flow-rate drive state, the scene %s forces.mean_velocity",
                 path, k->has_drive ? "holds" : "holds no", s->drive.on ? "has" : "has no");
        return -1;
    }
    if (s->drive.on &&
        set_drive(s, sl_drive_unpack(&s->drive, b, k->drive, err, errlen)) != 0)
        return -1;
    if (b->ops->write_ufield(b, SL_U_ID, k->id, err, errlen) != 0 ||
        b->ops->write_ufield(b, SL_U_KIND, k->kind, err, errlen) != 0 ||
        place_bodies(s, err, errlen) != 0 ||
        (listed && restore_list(s, k, path, err, errlen) != 0) ||
        b->ops->backup(b, err, errlen) != 0 || b->ops->health(b, &s->health, err, errlen) != 0)
        return -1;
    s->t = k->time;
    s->dt = k->dt;
    s->step = k->step;
    s->max_rho_dev = k->max_rho_dev;
    c->next_out = k->next_output;
    c->ckpt_t = k->time;
    return 0;
}

static void progress(run_ctx *c, int force)
{
    double now = sl_wall_time();
    if (!force && now - c->last_progress < 2.0) return;
    c->last_progress = now;
    double el = now - c->wall0, rate = el > 0 ? (c->sim.step - c->steps0) / el : 0.0;
    double sim_rate = el > 0 ? (c->sim.t - c->t0) / el : 0.0;
    double eta = sim_rate > 0 ? (c->t_stop - c->sim.t) / sim_rate : 0.0;
    char drive[64] = "";
    if (c->sim.drive.on)
        snprintf(drive, sizeof drive, "  U %.5g m/s f_x %.4g m/s^2", c->sim.drive.mean,
                 c->sim.drive.force[0]);
    sl_log("  t = %.5g / %.5g s  step %ld  dt %.3g s  %.1f steps/s  max|rho/rho0-1| %.2e%s  ETA %.0f s\n",
           c->sim.t, c->t_stop, c->sim.step, c->sim.dt, rate, c->sim.health.max_rho_dev, drive, eta);
}

/* what a user needs to know about version, build and device to rerun this */
static int write_run_info(run_ctx *c, const sl_run_options *o, const char *dir, char *err,
                          size_t errlen)
{
    char path[1200], text[4096], host[256] = "unknown";
    gethostname(host, sizeof(host) - 1);
    time_t now = time(NULL);
    char when[64];
    strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
    snprintf(text, sizeof(text),
             "started: %s\nsluice: %s\nbuild: %s\nbackend: %s\ndevice: %s\nhost: %s\ncommand: %s\n"
             "scene: scene.yaml with overrides.txt (%zu particles)\n", when, SLUICE_VERSION,
             SLUICE_BUILD_INFO, c->sim.b->name, c->sim.b->device, host,
             o->argv_line ? o->argv_line : "(library call)", c->sim.model.n);
    snprintf(path, sizeof(path), "%s/run_info.txt", dir);
    return sl_output_write_text(path, text, err, errlen);
}

static int open_run_folder(run_ctx *c, const sl_scene *sc, const sl_run_options *o,
                           const char *dir, char *err, size_t errlen)
{
    char path[1200];
    if (sl_output_prepare_dir(dir, o->force, err, errlen) != 0) return -1;
    /* a checkpoint of an earlier run in a --force'd folder is not this run's */
    snprintf(path, sizeof(path), "%s/%s", dir, SL_CHECKPOINT_FILE);
    if (unlink(path) == 0) sl_log("removed the earlier run's %s\n", path);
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
    if (rc != 0 || write_run_info(c, o, dir, err, errlen) != 0) return -1;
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
    sl_log("build: %s\n", SLUICE_BUILD_INFO);
    sl_log("scene %s (%s): %zu particles (%zu fluid), %dD, dp %.4g m, h %.4g m\n", s->scene.name,
           s->scene.path, s->model.n, sl_particles_count_kind(&s->host, SL_KIND_FLUID),
           s->model.dim, s->scene.dp, s->model.h);
    sl_log("backend %s: %s\n", s->b->name, s->b->device);
    if (c->ckpt_every > 0)
        sl_log("checkpoint every %.6g s of simulated time to %s/%s\n", c->ckpt_every, c->out.dir,
               SL_CHECKPOINT_FILE);
    if (s->scene.integrator == SL_INTEG_VERLET && s->dt_visc < s->model.cfl * s->model.h / s->model.c0)
        sl_log("warning: the viscous limit C h^2/nu sets dt; Verlet's leapfrog is unstable for such "
               "viscosity-dominated flow (docs/physics.md): use numerics.integrator: symplectic\n");
}

/* appended to the message of a run that stops on an error: what survived */
static void note_kept(run_ctx *c, char *err, size_t errlen)
{
    size_t used = strlen(err);
    if (c->out.n_snaps > 0)
        used += (size_t)snprintf(err + used, errlen - used, "; kept: %s/%s (t = %.6g s)", c->out.dir,
                                 c->out.snap_file[c->out.n_snaps - 1], c->out.snap_time[c->out.n_snaps - 1]);
    if (c->ckpt_t >= 0 && used < errlen)
        snprintf(err + used, errlen - used, " and %s/%s (t = %.6g s, resume with 'sluice resume %s')",
                 c->out.dir, SL_CHECKPOINT_FILE, c->ckpt_t, c->out.dir);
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
    return SL_RUN_FAILED;
}

static int fail_run(run_ctx *c, char *err, size_t errlen)
{
    note_kept(c, err, errlen);
    return SL_RUN_FAILED;
}

/* a signal: the step is done; the state is written so that 'sluice resume' continues it */
static int stop_run(run_ctx *c, int signo, char *err, size_t errlen)
{
    sl_sim *s = &c->sim;
    sl_log_err("signal %d: stopping after step %ld (t = %.6g s)\n", signo, s->step, s->t);
    int have_snapshot = c->out.n_snaps > 0 && c->out.snap_time[c->out.n_snaps - 1] >= s->t;
    if ((!have_snapshot && write_snapshot(c, NULL, 1, err, errlen) != 0) ||
        write_checkpoint(c, err, errlen) != 0)
        return fail_run(c, err, errlen);
    snprintf(err, errlen, "stopped by signal %d at t = %.6g s, step %ld: wrote %s/%s and %s/%s; "
             "continue with: sluice resume %s", signo, s->t, s->step, c->out.dir,
             c->out.snap_file[c->out.n_snaps - 1], c->out.dir, SL_CHECKPOINT_FILE, c->out.dir);
    sl_log("%s\n", err);
    return SL_RUN_STOPPED;
}

/* the first multiple of interval after t (a loop adding interval would never end once
 * interval falls below the spacing of the doubles near t) */
static double next_multiple(double t, double interval)
{
    double next = interval * (floor(t * (1.0 + 1e-9) / interval) + 1.0);
    return next > t ? next : t + interval;
}

static int after_step_output(run_ctx *c, char *err, size_t errlen)
{
    sl_sim *s = &c->sim;
    if (c->bodies_csv && s->t >= c->next_body_row * (1.0 - 1e-9)) {
        if (write_body_rows(c, err, errlen) != 0 || write_drive_row(c, err, errlen) != 0) return -1;
        c->next_body_row = next_multiple(s->t, s->scene.body_interval);
    }
    if (s->t >= c->next_out * (1.0 - 1e-9)) {
        if (write_snapshot(c, NULL, 1, err, errlen) != 0) return -1;
        c->next_out = next_multiple(s->t, s->scene.output_interval);
    }
    if (c->ckpt_every > 0 && s->t >= c->next_ckpt * (1.0 - 1e-9)) {
        c->next_ckpt = next_multiple(s->t, c->ckpt_every);
        if (write_checkpoint(c, err, errlen) != 0) return -1;
    }
    return 0;
}

static int time_loop(run_ctx *c, const sl_run_options *o, char *err, size_t errlen)
{
    sl_sim *s = &c->sim;
    while (s->t < c->t_stop * (1.0 - 1e-12) && (o->max_steps <= 0 || s->step < o->max_steps)) {
        char why[1024];
        double cap = sl_min_d(c->t_stop, c->next_out) - s->t;   /* land on output times */
        int rc = sl_sim_step(s, cap, why, sizeof(why));
        if (rc == SL_STEP_UNHEALTHY || rc == SL_STEP_BAD_DT)
            return fail_health(c, why, rc == SL_STEP_UNHEALTHY, err, errlen);
        if (rc != SL_STEP_OK) {
            snprintf(err, errlen, "%s", why);
            return fail_run(c, err, errlen);
        }
        if (after_step_output(c, err, errlen) != 0) return fail_run(c, err, errlen);
        if (o->stop && *o->stop) return stop_run(c, *o->stop, err, errlen);
        if (!o->quiet) progress(c, 0);
    }
    if (c->out.n_snaps == 0 || c->out.snap_time[c->out.n_snaps - 1] < s->t)
        if (write_snapshot(c, NULL, 1, err, errlen) != 0) return fail_run(c, err, errlen);
    if (c->ckpt_every > 0 && c->ckpt_t < s->t && write_checkpoint(c, err, errlen) != 0)
        return fail_run(c, err, errlen);
    return SL_RUN_OK;
}

static void summarise(run_ctx *c, sl_run_summary *sum)
{
    memset(sum, 0, sizeof(*sum));
    sum->steps = c->sim.step;
    sum->t_end = c->sim.t;
    sum->wall_s = sl_wall_time() - c->wall0;
    sum->n = c->sim.model.n;
    sum->particle_steps_per_s = sum->wall_s > 0 ? (double)sum->n * (sum->steps - c->steps0) / sum->wall_s : 0;
    sum->max_rho_dev = c->sim.max_rho_dev;
    sum->snapshots = c->out.n_snaps;
    snprintf(sum->out_dir, sizeof(sum->out_dir), "%s", c->out.dir);
    sl_log("summary: %ld steps to t = %.6g s in %.2f s wall, %zu particles, %.3e particle-steps/s, "
           "max |rho/rho0 - 1| = %.3e, %d snapshots in %s\n", sum->steps, sum->t_end, sum->wall_s,
           sum->n, sum->particle_steps_per_s, sum->max_rho_dev, sum->snapshots, sum->out_dir);
    long steps = sum->steps - c->steps0;
    if (c->sim.model.verlet_list) {
        char every[48] = "";
        if (c->sim.list_builds > 0)
            snprintf(every, sizeof every, " (one per %.1f steps)",
                     (double)steps / (double)c->sim.list_builds);
        sl_log("Verlet list: %ld builds in %ld steps%s, skin %.3g h, %zu entries per particle\n",
               c->sim.list_builds, steps, every, c->sim.model.list_skin / c->sim.model.h,
               sl_model_vlist_stride(&c->sim.b->model));
    }
}

static int run_and_close(run_ctx *c, const sl_run_options *o, int first_snapshot,
                         sl_run_summary *sum, char *err, size_t errlen)
{
    c->wall0 = c->last_progress = sl_wall_time();
    c->steps0 = c->sim.step;
    c->t0 = c->sim.t;
    int rc = first_snapshot && write_snapshot(c, NULL, 1, err, errlen) != 0
                 ? fail_run(c, err, errlen) : time_loop(c, o, err, errlen);
    if (!o->quiet && rc == SL_RUN_OK) progress(c, 1);
    if (c->bodies_csv) fclose(c->bodies_csv);
    if (c->drive_csv) fclose(c->drive_csv);
    summarise(c, sum);
    sl_output_close(&c->out);
    sl_sim_destroy(&c->sim);
    sl_log_to_file(NULL);
    fclose(c->log);
    return rc;
}

/* a failure after the run folder was opened, before the first step */
static int close_early(run_ctx *c)
{
    if (c->bodies_csv) fclose(c->bodies_csv);
    if (c->drive_csv) fclose(c->drive_csv);
    sl_output_close(&c->out);
    sl_sim_destroy(&c->sim);
    sl_log_to_file(NULL);
    fclose(c->log);
    return SL_RUN_FAILED;
}

int sl_run(const sl_scene *sc, const sl_run_options *o, sl_run_summary *sum, char *err,
           size_t errlen)
{
    run_ctx c;
    memset(&c, 0, sizeof(c));
    c.ckpt_t = -1.0;
    char dir[1024];
    if (o->out_dir) snprintf(dir, sizeof(dir), "%s", o->out_dir);
    else snprintf(dir, sizeof(dir), "runs/%s", sc->name);
    if (sl_sim_create(&c.sim, sc, &o->backend, err, errlen) != 0) return SL_RUN_SETUP;
    if (open_run_folder(&c, sc, o, dir, err, errlen) != 0) {
        sl_sim_destroy(&c.sim);
        if (c.log) fclose(c.log);
        sl_log_to_file(NULL);
        return c.log ? SL_RUN_FAILED : SL_RUN_SETUP;
    }
    c.t_stop = o->until > 0.0 ? o->until : sc->t_end;
    c.next_out = sc->output_interval;
    c.ckpt_every = o->checkpoint_every > 0 ? o->checkpoint_every : 0.0;
    c.next_ckpt = c.ckpt_every;
    c.scene_hash = scene_hash(sc->path, o->overrides, o->n_overrides);
    log_header(&c, o);
    if (open_body_rows(&c, 0, err, errlen) != 0) return close_early(&c);
    return run_and_close(&c, o, 1, sum, err, errlen);
}

/* ---- resume ---- */

/* RUN/overrides.txt, one override per line, into lines[] (text keeps the storage) */
static int read_overrides(const char *dir, char **text, const char **lines, int *n, char *err,
                          size_t errlen)
{
    char path[1200];
    snprintf(path, sizeof(path), "%s/overrides.txt", dir);
    *n = 0;
    *text = NULL;
    FILE *f = fopen(path, "rb");
    if (!f) return 0;   /* a run folder from before overrides were recorded: none */
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    *text = calloc((size_t)(len > 0 ? len : 0) + 1, 1);
    if (!*text || (len > 0 && fread(*text, 1, (size_t)len, f) != (size_t)len)) {
        fclose(f);
        snprintf(err, errlen, "%s: cannot read", path);
        return -1;
    }
    fclose(f);
    for (char *line = strtok(*text, "\n"); line && *n < SL_MAX_OVERRIDES; line = strtok(NULL, "\n"))
        if (line[0]) lines[(*n)++] = line;
    return 0;
}

static int backend_kind_named(const char *name)
{
    if (!strcmp(name, "opencl")) return SL_BACKEND_OPENCL;
    if (!strcmp(name, "cuda")) return SL_BACKEND_CUDA;
    return SL_BACKEND_C;
}

static int reopen_log(run_ctx *c, const char *dir, char *err, size_t errlen)
{
    char path[1200];
    snprintf(path, sizeof(path), "%s/log.txt", dir);
    c->log = fopen(path, "a");
    if (!c->log) {
        snprintf(err, errlen, "%s: cannot append to the log", path);
        return -1;
    }
    sl_log_to_file(c->log);
    return 0;
}

int sl_resume(const char *dir, const sl_run_options *o, sl_run_summary *sum, char *err,
              size_t errlen)
{
    run_ctx c;
    memset(&c, 0, sizeof(c));
    char scene_path[1200], ckpt_path[1200], *ov_text = NULL;
    const char *ov[SL_MAX_OVERRIDES];
    int nov = 0;
    snprintf(scene_path, sizeof(scene_path), "%s/scene.yaml", dir);
    snprintf(ckpt_path, sizeof(ckpt_path), "%s/%s", dir, SL_CHECKPOINT_FILE);
    if (access(ckpt_path, R_OK) != 0) {
        snprintf(err, errlen, "%s: no checkpoint to resume from (runs write one with "
                 "--checkpoint-every T, and when stopped by SIGINT or SIGTERM)", ckpt_path);
        return SL_RUN_SETUP;
    }
    sl_scene sc;
    sl_checkpoint k;
    if (read_overrides(dir, &ov_text, ov, &nov, err, errlen) != 0) return SL_RUN_SETUP;
    int rc = sl_scene_load(scene_path, ov, nov, &sc, err, errlen);
    c.scene_hash = scene_hash(scene_path, ov, nov);
    free(ov_text);
    if (rc != 0) return SL_RUN_SETUP;
    if (sl_output_open(&c.out, dir, sc.dim, sc.float64, err, errlen) != 0) return SL_RUN_SETUP;
    if (sl_checkpoint_read(ckpt_path, &k, &c.out, err, errlen) != 0) {
        sl_output_close(&c.out);
        return SL_RUN_SETUP;
    }
    sl_backend_request req = o->backend;
    if (req.kind == SL_BACKEND_DEFAULT) req.kind = backend_kind_named(k.backend);
    rc = sl_sim_create(&c.sim, &sc, &req, err, errlen) != 0 ? -1
         : load_checkpoint(&c, &k, ckpt_path, err, errlen);
    double every = k.checkpoint_every, next = k.next_checkpoint;
    sl_checkpoint_free(&k);
    if (rc == 0) rc = reopen_log(&c, dir, err, errlen);
    if (rc != 0) {
        if (c.sim.b) sl_sim_destroy(&c.sim);
        sl_output_close(&c.out);
        return SL_RUN_SETUP;
    }
    int stale = sl_output_remove_stale_temps(dir);
    c.t_stop = o->until > 0.0 ? o->until : sc.t_end;
    c.ckpt_every = o->checkpoint_every > 0 ? o->checkpoint_every : every;
    c.next_ckpt = o->checkpoint_every > 0 ? c.sim.t + o->checkpoint_every : next;
    sl_log("resumed from %s at t = %.6g s, step %ld%s\n", ckpt_path, c.sim.t, c.sim.step,
           stale ? " (removed temporary files an interrupted writer left)" : "");
    log_header(&c, o);
    if (open_body_rows(&c, 1, err, errlen) != 0) return close_early(&c);
    return run_and_close(&c, o, 0, sum, err, errlen);
}
