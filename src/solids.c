/* solids.c: the scene's solids as bodies of particles (sl_solids_build in sluice/bodies.h).
 *
 * Discretisation (as DualSPHysics' GenCase): a solid placed in the fluid is made of the fluid
 * lattice points inside its shape, which become body particles, so the body fits the fluid
 * around it without gaps. A solid where there is no fluid gets its own lattice (points
 * centre + R (i, j, k) dp inside the shape); a cluster's points come from its file. Fluid
 * closer than dp to such points is removed. Mass, centre and inertia are those of the
 * particles (each a cell of dp^dim at the solid's density, with its own inertia m dp^2/6), so
 * a neutrally buoyant body weighs exactly the fluid it replaced. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sluice/bodies.h"
#include "params.h"

typedef struct pointset { double *p; size_t n, cap; } pointset;

static int points_push(pointset *s, const double r[3])
{
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 64;
        double *q = realloc(s->p, 3 * cap * sizeof(double));
        if (!q) return -1;
        s->p = q;
        s->cap = cap;
    }
    memcpy(s->p + 3 * s->n++, r, 3 * sizeof(double));
    return 0;
}

static void axis_angle_quat(const double axis[3], double angle, double q[4])
{
    double s = sin(0.5 * angle);
    q[0] = cos(0.5 * angle);
    for (int a = 0; a < 3; a++) q[1 + a] = s * axis[a];
}

/* x - c, with the minimum image on periodic axes */
static void offset(const sl_scene *sc, const double x[3], const double c[3], double d[3])
{
    for (int a = 0; a < 3; a++) {
        d[a] = a < sc->dim ? x[a] - c[a] : 0.0;
        if (a < sc->dim && sc->periodic[a]) {
            double len = sc->domain_hi[a] - sc->domain_lo[a];
            if (d[a] > 0.5 * len) d[a] -= len;
            if (d[a] < -0.5 * len) d[a] += len;
        }
    }
}

/* body frame of a world offset d: R^T d */
static void to_body(const double R[9], const double d[3], double b[3])
{
    for (int r = 0; r < 3; r++) b[r] = R[r] * d[0] + R[3 + r] * d[1] + R[6 + r] * d[2];
}

static void to_world(const double R[9], const double b[3], double d[3])
{
    for (int r = 0; r < 3; r++) d[r] = R[3 * r] * b[0] + R[3 * r + 1] * b[1] + R[3 * r + 2] * b[2];
}

static int inside_shape(const sl_solid *o, int dim, const double b[3])
{
    double s = 0.0;
    for (int a = 0; a < dim; a++) s += (b[a] / o->semi[a]) * (b[a] / o->semi[a]);
    return s <= 1.0 + 1e-12;
}

static double shape_volume(const sl_solid *o, int dim)
{
    const double pi = 3.14159265358979323846;
    return dim == 2 ? pi * o->semi[0] * o->semi[1] : 4.0 / 3.0 * pi * o->semi[0] * o->semi[1] * o->semi[2];
}

/* a cluster file: one point per line, dim numbers separated by commas or blanks; '#' starts a
 * comment. The points are in the body frame, any origin (their centroid becomes the centre). */
static int read_cluster(const sl_scene *sc, int k, pointset *pts, char *err, size_t errlen)
{
    const sl_solid *o = &sc->solids[k];
    FILE *f = fopen(o->file, "r");
    if (!f) {
        snprintf(err, errlen, "%s:%d: solids[%d].file: %s: cannot open: %s", sc->path, o->line, k,
                 o->file, strerror(errno));
        return -1;
    }
    char line[512];
    int ln = 0, rc = 0;
    while (rc == 0 && fgets(line, sizeof line, f)) {
        ln++;
        char *hash = strchr(line, '#');
        if (hash) *hash = 0;
        for (char *c = line; *c; c++)
            if (*c == ',') *c = ' ';
        double r[3] = {0, 0, 0};
        int got = 0, used = 0;
        char *t = line;
        while (got < 4) {
            double v;
            if (sscanf(t, "%lf%n", &v, &used) != 1) break;
            if (got < 3) r[got] = v;
            got++;
            t += used;
        }
        char rest[2];
        if (got == 0 && sscanf(t, "%1s", rest) != 1) continue;
        if (got != sc->dim || sscanf(t, "%1s", rest) == 1 || !isfinite(r[0]) || !isfinite(r[1]) ||
            !isfinite(r[2])) {
            snprintf(err, errlen, "%s:%d: %d finite coordinates expected per point", o->file, ln,
                     sc->dim);
            rc = -1;
        } else if (points_push(pts, r) != 0) {
            snprintf(err, errlen, "%s: out of memory", o->file);
            rc = -1;
        }
    }
    fclose(f);
    if (rc == 0 && pts->n == 0) {
        snprintf(err, errlen, "%s:%d: solids[%d].file: %s holds no points", sc->path, o->line, k,
                 o->file);
        rc = -1;
    }
    if (rc != 0) return -1;
    double c[3] = {0, 0, 0};
    for (size_t i = 0; i < pts->n; i++)
        for (int a = 0; a < 3; a++) c[a] += pts->p[3 * i + a] / (double)pts->n;
    for (size_t i = 0; i < pts->n; i++)
        for (int a = 0; a < 3; a++) pts->p[3 * i + a] -= c[a];
    return 0;
}

/* the shape's own lattice, body frame: points (i, j, k) dp inside it */
static int own_lattice(const sl_solid *o, int dim, double dp, pointset *pts)
{
    long n[3] = {0, 0, 0};
    for (int a = 0; a < dim; a++) n[a] = (long)ceil(o->semi[a] / dp);
    for (long k = -n[2]; k <= n[2]; k++)
        for (long j = -n[1]; j <= n[1]; j++)
            for (long i = -n[0]; i <= n[0]; i++) {
                double b[3] = {i * dp, j * dp, k * dp};
                if (inside_shape(o, dim, b) && points_push(pts, b) != 0) return -1;
            }
    return 0;
}

typedef struct build {
    const sl_scene *sc;
    sl_particles *pt;
    int *owner;             /* per particle: body index, -1 none, -2 removed */
    size_t nold;
    char *err;
    size_t errlen;
} build;

static int fail_solid(build *w, int k, const char *what)
{
    snprintf(w->err, w->errlen, "%s:%d: solids[%d]: %s", w->sc->path, w->sc->solids[k].line, k, what);
    return -1;
}

static double reach(const sl_solid *o, int dim)
{
    double r = 0.0;
    for (int a = 0; a < dim; a++) r = o->semi[a] > r ? o->semi[a] : r;
    return r;
}

/* fluid particles inside the shape join body k; any other particle inside is an overlap */
static int claim_fluid(build *w, int k, const double R[9], size_t *claimed)
{
    const sl_scene *sc = w->sc;
    const sl_solid *o = &sc->solids[k];
    sl_particles *pt = w->pt;
    double rr = reach(o, sc->dim);
    *claimed = 0;
    for (size_t i = 0; i < w->nold; i++) {
        double x[3] = {pt->x[i], pt->y[i], pt->z[i]}, d[3], b[3];
        offset(sc, x, o->centre, d);
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > rr * rr * (1.0 + 1e-9)) continue;
        to_body(R, d, b);
        if (!inside_shape(o, sc->dim, b)) continue;
        char what[160];
        if (pt->kind[i] != SL_KIND_FLUID || w->owner[i] >= 0) {
            snprintf(what, sizeof what, "overlaps %s at (%g, %g, %g) m",
                     pt->kind[i] != SL_KIND_FLUID ? "a wall" : "another solid", x[0], x[1], x[2]);
            return fail_solid(w, k, what);
        }
        w->owner[i] = k;
        (*claimed)++;
    }
    return 0;
}

/* new particles for body k at centre + R p (p in pts); fluid closer than dp is removed, a wall
 * or another body closer than dp/2 is an overlap */
static int place_points(build *w, int k, const double R[9], const pointset *pts)
{
    const sl_scene *sc = w->sc;
    const sl_solid *o = &sc->solids[k];
    sl_particles *pt = w->pt;
    const double dp = sc->dp;
    double rr = 0.0;
    for (size_t j = 0; j < pts->n; j++) {
        const double *p = pts->p + 3 * j;
        double r = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        rr = r > rr ? r : rr;
    }
    for (size_t i = 0; i < pt->n; i++) {
        if (w->owner[i] == -2) continue;
        double x[3] = {pt->x[i], pt->y[i], pt->z[i]}, d[3], b[3];
        offset(sc, x, o->centre, d);
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > (rr + dp) * (rr + dp)) continue;
        to_body(R, d, b);
        double near = HUGE_VAL;
        for (size_t j = 0; j < pts->n; j++) {
            const double *p = pts->p + 3 * j;
            double e = (b[0] - p[0]) * (b[0] - p[0]) + (b[1] - p[1]) * (b[1] - p[1]) +
                       (b[2] - p[2]) * (b[2] - p[2]);
            near = e < near ? e : near;
        }
        near = sqrt(near);
        if (pt->kind[i] == SL_KIND_FLUID && w->owner[i] < 0) {
            if (near < (1.0 - 1e-6) * dp) w->owner[i] = -2;
        } else if (near < 0.5 * dp) {
            char what[160];
            snprintf(what, sizeof what, "lies within dp/2 of %s at (%g, %g, %g) m",
                     w->owner[i] >= 0 ? "another solid" : "a wall", x[0], x[1], x[2]);
            return fail_solid(w, k, what);
        }
    }
    for (size_t j = 0; j < pts->n; j++) {
        double d[3], r[3];
        to_world(R, pts->p + 3 * j, d);
        for (int a = 0; a < 3; a++) r[a] = a < sc->dim ? o->centre[a] + d[a] : 0.0;
        if (sl_particles_push(pt, r, sc->rho0, SL_KIND_BOUNDARY) != 0) return -1;
        pt->p[pt->n - 1] = 0.0;
    }
    return 0;
}

/* owner entries for the particles pushed since there were `before`, all of body k */
static int own_new(build *w, size_t before, int k)
{
    int *q = realloc(w->owner, (w->pt->n > 0 ? w->pt->n : 1) * sizeof(int));
    if (!q) return -1;
    for (size_t i = before; i < w->pt->n; i++) q[i] = k;
    w->owner = q;
    return 0;
}

/* the particles of one solid, marked in w->owner */
static int make_solid(build *w, int k)
{
    const sl_scene *sc = w->sc;
    const sl_solid *o = &sc->solids[k];
    double q[4], R[9];
    axis_angle_quat(o->axis, o->angle, q);
    sl_quat_matrix(q, R);
    pointset pts = {NULL, 0, 0};
    size_t claimed = 0;
    int rc = 0;
    if (o->shape != SL_SHAPE_CLUSTER) {
        if (claim_fluid(w, k, R, &claimed) != 0) return -1;
        double cell = sc->dim == 2 ? sc->dp * sc->dp : sc->dp * sc->dp * sc->dp;
        double want = shape_volume(o, sc->dim);
        if (claimed > 0 && claimed * cell < 0.8 * want) {
            char what[160];
            snprintf(what, sizeof what, "only %.0f%% of its volume lies in the fluid (place it "
                     "wholly in the fluid or wholly out of it)", 100.0 * claimed * cell / want);
            return fail_solid(w, k, what);
        }
        if (claimed > 0) return 0;
        rc = own_lattice(o, sc->dim, sc->dp, &pts);
    } else {
        rc = read_cluster(sc, k, &pts, w->err, w->errlen);
        if (rc != 0) {
            free(pts.p);
            return -1;
        }
    }
    size_t before = w->pt->n;
    if (rc == 0) rc = place_points(w, k, R, &pts);
    free(pts.p);
    if (rc == 0) rc = own_new(w, before, k);
    return rc;
}

/* mass, centre, inertia and body-frame offsets of body k from its particles (world positions) */
static void mass_properties(const sl_scene *sc, const sl_solid *o, sl_body *b, const double *pos,
                            size_t n, double *r0)
{
    const double dp = sc->dp, cell = sc->dim == 2 ? dp * dp : dp * dp * dp;
    double q[4], R[9], c[3] = {0, 0, 0};
    axis_angle_quat(o->axis, o->angle, q);
    sl_quat_matrix(q, R);
    for (size_t i = 0; i < n; i++) {
        double d[3];
        offset(sc, pos + 3 * i, o->centre, d);
        for (int a = 0; a < 3; a++) c[a] += d[a] / (double)n;
    }
    memset(b, 0, sizeof *b);
    b->motion = o->motion;
    b->volume = n * cell;
    b->volume_shape = o->shape == SL_SHAPE_CLUSTER ? b->volume : shape_volume(o, sc->dim);
    b->mass = o->density * b->volume;
    const double mk = o->density * cell, self = mk * dp * dp / 6.0;
    for (int a = 0; a < 3; a++) b->x[a] = o->centre[a] + c[a];
    for (size_t i = 0; i < n; i++) {
        double d[3], rb[3];
        offset(sc, pos + 3 * i, b->x, d);
        to_body(R, d, rb);
        memcpy(r0 + 3 * i, rb, sizeof rb);
        double r2 = rb[0] * rb[0] + rb[1] * rb[1] + rb[2] * rb[2];
        b->radius = sqrt(r2) > b->radius ? sqrt(r2) : b->radius;
        for (int r = 0; r < 3; r++)
            for (int s = 0; s < 3; s++) b->inertia[3 * r + s] += mk * ((r == s) * r2 - rb[r] * rb[s]);
    }
    for (int r = 0; r < 3; r++) b->inertia[4 * r] += n * self;
    if (sc->dim == 2) {   /* only I_zz acts; the in-plane axes get it too, to stay invertible */
        double izz = b->inertia[8];
        memset(b->inertia, 0, sizeof b->inertia);
        b->inertia[0] = b->inertia[4] = b->inertia[8] = izz;
    }
    memcpy(b->q, q, sizeof q);
}

/* inverse of a symmetric positive 3x3 matrix (cofactors) */
static void invert3(const double m[9], double inv[9])
{
    double c0 = m[4] * m[8] - m[5] * m[7], c1 = m[5] * m[6] - m[3] * m[8], c2 = m[3] * m[7] - m[4] * m[6];
    double det = m[0] * c0 + m[1] * c1 + m[2] * c2;
    inv[0] = c0 / det; inv[3] = c1 / det; inv[6] = c2 / det;
    inv[1] = (m[2] * m[7] - m[1] * m[8]) / det;
    inv[4] = (m[0] * m[8] - m[2] * m[6]) / det;
    inv[7] = (m[1] * m[6] - m[0] * m[7]) / det;
    inv[2] = (m[1] * m[5] - m[2] * m[4]) / det;
    inv[5] = (m[2] * m[3] - m[0] * m[5]) / det;
    inv[8] = (m[0] * m[4] - m[1] * m[3]) / det;
}

/* initial velocity and angular momentum, and the particles' rigid velocities */
static void start_motion(const sl_solid *o, sl_body *b, const double *r0, size_t n, sl_particles *pt,
                         size_t first)
{
    double R[9], Iw[9], tmp[9];
    sl_quat_matrix(b->q, R);
    memcpy(b->v, o->velocity, sizeof b->v);
    memcpy(b->w, o->omega, sizeof b->w);
    /* L = R I_b R^T w */
    for (int r = 0; r < 3; r++)
        for (int s = 0; s < 3; s++) {
            tmp[3 * r + s] = 0.0;
            for (int k = 0; k < 3; k++) tmp[3 * r + s] += R[3 * r + k] * b->inertia[3 * k + s];
        }
    for (int r = 0; r < 3; r++)
        for (int s = 0; s < 3; s++) {
            Iw[3 * r + s] = 0.0;
            for (int k = 0; k < 3; k++) Iw[3 * r + s] += tmp[3 * r + k] * R[3 * s + k];
        }
    for (int r = 0; r < 3; r++) b->L[r] = Iw[3 * r] * b->w[0] + Iw[3 * r + 1] * b->w[1] + Iw[3 * r + 2] * b->w[2];
    invert3(b->inertia, b->inv_inertia);
    for (size_t i = 0; i < n; i++) {
        double d[3];
        to_world(R, r0 + 3 * i, d);
        size_t j = first + i;
        pt->vx[j] = b->v[0] + b->w[1] * d[2] - b->w[2] * d[1];
        pt->vy[j] = b->v[1] + b->w[2] * d[0] - b->w[0] * d[2];
        pt->vz[j] = pt->dim == 3 ? b->v[2] + b->w[0] * d[1] - b->w[1] * d[0] : 0.0;
    }
    memcpy(b->x_n, b->x, sizeof b->x);
    memcpy(b->v_n, b->v, sizeof b->v);
    memcpy(b->L_n, b->L, sizeof b->L);
    memcpy(b->q_n, b->q, sizeof b->q);
}

/* the particles in their new order: every other particle as it was, then body 0's, body 1's, ...;
 * removed fluid is dropped and ids become 0..n-1 */
static int reorder(build *w, sl_bodies *B)
{
    sl_particles *pt = w->pt, out;
    size_t n = pt->n, kept = 0;
    if (sl_particles_init(&out, pt->dim, n) != 0) return -1;
    size_t *count = calloc((size_t)B->n + 1, sizeof(size_t));
    if (!count) { sl_particles_free(&out); return -1; }
    for (size_t i = 0; i < n; i++)
        if (w->owner[i] >= 0) count[w->owner[i]]++;
    for (int pass = -1; pass < B->n; pass++) {
        if (pass == 0) B->id0 = (uint32_t)kept;
        if (pass >= 0) B->first[pass] = (uint32_t)(kept - B->id0);
        for (size_t i = 0; i < n; i++) {
            int o = w->owner[i];
            if (!((pass < 0 && o < 0 && o != -2) || (pass >= 0 && o == pass))) continue;
            double r[3] = {pt->x[i], pt->y[i], pt->z[i]};
            sl_particles_push(&out, r, pt->rho[i], pass >= 0 ? SL_KIND_BODY + pass : pt->kind[i]);
            size_t j = out.n - 1;
            out.vx[j] = pt->vx[i]; out.vy[j] = pt->vy[i]; out.vz[j] = pt->vz[i];
            if (pass < 0) { out.gox[j] = pt->gox[i]; out.goy[j] = pt->goy[i]; out.goz[j] = pt->goz[i]; }
            kept++;
        }
    }
    if (B->n == 0) B->id0 = (uint32_t)kept;
    B->first[B->n] = (uint32_t)(kept - B->id0);
    free(count);
    sl_particles_free(pt);
    *pt = out;
    return 0;
}

static int assemble(build *w, sl_model *m, sl_bodies *B)
{
    const sl_scene *sc = w->sc;
    if (reorder(w, B) != 0) return -1;
    sl_particles *pt = w->pt;
    B->np = pt->n - B->id0;
    B->r0 = calloc(3 * (B->np > 0 ? B->np : 1), sizeof(double));
    double *pos = malloc(3 * (B->np > 0 ? B->np : 1) * sizeof(double));
    if (!B->r0 || !pos) { free(pos); return -1; }
    for (int k = 0; k < B->n; k++) {
        size_t f = B->first[k], n = B->first[k + 1] - f, base = B->id0 + f;
        for (size_t i = 0; i < n; i++) {
            pos[3 * i] = pt->x[base + i];
            pos[3 * i + 1] = pt->y[base + i];
            pos[3 * i + 2] = pt->z[base + i];
        }
        mass_properties(sc, &sc->solids[k], &B->b[k], pos, n, B->r0 + 3 * f);
        start_motion(&sc->solids[k], &B->b[k], B->r0 + 3 * f, n, pt, base);
    }
    free(pos);
    m->n = pt->n;
    m->nbodies = B->n;
    m->body_id0 = B->id0;
    m->nbody_particles = B->np;
    return 0;
}

int sl_solids_build(const sl_scene *sc, sl_model *m, sl_particles *pt, sl_bodies *B, char *err,
                    size_t errlen)
{
    memset(B, 0, sizeof *B);
    B->dim = sc->dim;
    B->rho0 = sc->rho0;
    for (int a = 0; a < 3; a++) {
        B->gravity[a] = sc->gravity[a];
        B->body_force[a] = sc->body_force[a];
        B->periodic[a] = sc->periodic[a];
        B->lo[a] = sc->domain_lo[a];
        B->len[a] = sc->domain_hi[a] - sc->domain_lo[a];
    }
    B->first = calloc((size_t)sc->n_solids + 1, sizeof(uint32_t));
    B->b = calloc(sc->n_solids > 0 ? (size_t)sc->n_solids : 1, sizeof(sl_body));
    build w = {sc, pt, calloc(pt->n > 0 ? pt->n : 1, sizeof(int)), pt->n, err, errlen};
    int rc = B->first && B->b && w.owner ? 0 : -1;
    if (rc != 0) snprintf(err, errlen, "%s: solids: out of memory", sc->path);
    for (size_t i = 0; rc == 0 && i < pt->n; i++) w.owner[i] = -1;
    B->n = sc->n_solids;
    for (int k = 0; rc == 0 && k < sc->n_solids; k++) {
        rc = make_solid(&w, k);
        if (rc != 0 && !err[0]) snprintf(err, errlen, "%s: solids[%d]: out of memory", sc->path, k);
    }
    if (rc == 0 && sc->n_solids > 0) rc = assemble(&w, m, B);
    if (rc == 0 && sc->n_solids == 0) {
        B->id0 = (uint32_t)pt->n;
        m->nbodies = 0;
        m->body_id0 = pt->n;
        m->nbody_particles = 0;
    }
    free(w.owner);
    if (rc != 0) {
        if (!err[0]) snprintf(err, errlen, "%s: solids: out of memory", sc->path);
        sl_bodies_free(B);
    }
    return rc;
}
