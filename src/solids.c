/* solids.c: the scene's solids as bodies of particles (sl_solids_build in sluice/bodies.h).
 *
 * Discretisation (as DualSPHysics' GenCase): a solid placed in the fluid is made of the fluid
 * lattice points inside its shape, which become body particles, so the body fits the fluid
 * around it without gaps. A solid where there is no fluid gets its own lattice (points
 * centre + R (i, j, k) dp inside the shape); a cluster's points come from its file. Fluid
 * closer than dp to such points is removed. Mass, centre and inertia are those of the
 * particles (each a cell of dp^dim at the solid's density, with its own inertia m dp^2/6), so
 * a neutrally buoyant body weighs exactly the fluid it replaced.
 *
 * Random placement: an item with `count` or `volume_fraction` becomes that many concrete
 * solids before anything is built, with centres drawn by random sequential addition: uniform
 * in the item's region, accepted when the body's bounding sphere lies in the region, the centre
 * inside a box, channel or pipe of the geometry (when it has one), with a gap >= dp from every
 * body already there and from every wall. The draws come from a splitmix64 stream of (seed,
 * item index) and use IEEE-exact arithmetic only, so a scene gives the same positions on every
 * machine, whatever the backend. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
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
    pts->n = 0;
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

/* the particles there were before any body, by cell of a grid over the domain, so that a body
 * looks only at those near it (candidates, in index order as a full scan would see them) */
typedef struct pindex {
    int nc[3];
    double cs[3];
    size_t *start;          /* per cell: first entry of idx; ncell + 1 */
    size_t *idx;            /* particle indices, cell by cell, ascending in each */
    size_t *cand, ncand, capcand;
} pindex;

/* where body k came from: the scene's item, and for placed copies which one of how many */
typedef struct origin { int item, copy, of; } origin;

typedef struct build {
    const sl_scene *sc;
    sl_particles *pt;
    int *owner;             /* per particle: body index, -1 none, -2 removed */
    size_t nold;
    int n;                  /* bodies */
    sl_solid *solid;        /* n concrete solids: the items, placed ones expanded into copies */
    origin *from;           /* n */
    pointset *cluster;      /* per scene item: a cluster's points (body frame, centroid 0) */
    pindex ix;              /* the nold particles by cell */
    char *err;
    size_t errlen;
} build;

/* "solids[i]" or "solids[i] (body c of n)" */
static const char *body_name(const origin *f, char *buf, size_t len)
{
    if (f->of > 0) snprintf(buf, len, "solids[%d] (body %d of %d)", f->item, f->copy, f->of);
    else snprintf(buf, len, "solids[%d]", f->item);
    return buf;
}

static int fail_solid(build *w, int k, const char *what)
{
    char name[64];
    const origin *f = &w->from[k];
    snprintf(w->err, w->errlen, "%s:%d: %s: %s", w->sc->path, w->sc->solids[f->item].line,
             body_name(f, name, sizeof name), what);
    return -1;
}

static double reach(const sl_solid *o, int dim)
{
    double r = 0.0;
    for (int a = 0; a < dim; a++) r = o->semi[a] > r ? o->semi[a] : r;
    return r;
}

static int index_cell(const pindex *ix, const sl_scene *sc, double x, int a)
{
    double q = floor((x - sc->domain_lo[a]) / ix->cs[a]);
    return q < 0.0 ? 0 : q >= ix->nc[a] ? ix->nc[a] - 1 : (int)q;
}

static size_t index_of(const pindex *ix, const int c[3])
{
    return ((size_t)c[2] * (size_t)ix->nc[1] + (size_t)c[1]) * (size_t)ix->nc[0] + (size_t)c[0];
}

/* the grid over the domain (cells of edge >= cs, at most about one per two particles) and the
 * nold particles sorted into it */
static int index_build(build *w, double cs)
{
    const sl_scene *sc = w->sc;
    const sl_particles *pt = w->pt;
    pindex *ix = &w->ix;
    double cells, most = 0.5 * (double)w->nold + 1.0;
    most = most < 4194304.0 ? most : 4194304.0;
    for (;;) {
        cells = 1.0;
        for (int a = 0; a < 3; a++) {
            double len = a < sc->dim ? sc->domain_hi[a] - sc->domain_lo[a] : 1.0;
            double n = a < sc->dim ? floor(len / cs) : 1.0;
            ix->nc[a] = n < 1.0 ? 1 : (int)n;
            ix->cs[a] = len / ix->nc[a];
            cells *= ix->nc[a];
        }
        if (cells <= most) break;
        cs *= 1.5;
    }
    ix->start = calloc((size_t)cells + 1, sizeof(size_t));
    ix->idx = malloc((w->nold > 0 ? w->nold : 1) * sizeof(size_t));
    size_t *cell = malloc((w->nold > 0 ? w->nold : 1) * sizeof(size_t));
    if (!ix->start || !ix->idx || !cell) {
        free(cell);
        return -1;
    }
    for (size_t i = 0; i < w->nold; i++) {
        double x[3] = {pt->x[i], pt->y[i], pt->z[i]};
        int c[3] = {0, 0, 0};
        for (int a = 0; a < sc->dim; a++) c[a] = index_cell(ix, sc, x[a], a);
        cell[i] = index_of(ix, c);
        ix->start[cell[i] + 1]++;
    }
    for (size_t c = 0; c < (size_t)cells; c++) ix->start[c + 1] += ix->start[c];
    for (size_t i = 0; i < w->nold; i++) ix->idx[ix->start[cell[i]]++] = i;
    for (size_t c = (size_t)cells; c > 0; c--) ix->start[c] = ix->start[c - 1];
    ix->start[0] = 0;
    free(cell);
    return 0;
}

static void index_free(pindex *ix)
{
    free(ix->start);
    free(ix->idx);
    free(ix->cand);
}

static int cmp_size(const void *a, const void *b)
{
    size_t x = *(const size_t *)a, y = *(const size_t *)b;
    return x < y ? -1 : x > y;
}

/* ix->cand: every one of the nold particles within rad of c (and some farther), ascending */
static int index_near(build *w, const double c[3], double rad)
{
    const sl_scene *sc = w->sc;
    pindex *ix = &w->ix;
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int a = 0; a < sc->dim; a++) {
        double l = floor((c[a] - rad - sc->domain_lo[a]) / ix->cs[a]);
        double h = floor((c[a] + rad - sc->domain_lo[a]) / ix->cs[a]);
        if (sc->periodic[a] && h - l + 1.0 < ix->nc[a]) {
            lo[a] = (int)l;     /* wrapped below */
            hi[a] = (int)h;
        } else if (sc->periodic[a]) {
            hi[a] = ix->nc[a] - 1;
        } else {
            lo[a] = l < 0.0 ? 0 : l > ix->nc[a] - 1 ? ix->nc[a] - 1 : (int)l;
            hi[a] = h < 0.0 ? 0 : h > ix->nc[a] - 1 ? ix->nc[a] - 1 : (int)h;
        }
    }
    ix->ncand = 0;
    for (int k = lo[2]; k <= hi[2]; k++)
        for (int j = lo[1]; j <= hi[1]; j++)
            for (int i = lo[0]; i <= hi[0]; i++) {
                int q[3] = {i, j, k};
                for (int a = 0; a < 3; a++) q[a] = ((q[a] % ix->nc[a]) + ix->nc[a]) % ix->nc[a];
                size_t ci = index_of(ix, q), n = ix->start[ci + 1] - ix->start[ci];
                if (ix->ncand + n > ix->capcand) {
                    size_t cap = 2 * (ix->ncand + n) + 64;
                    size_t *p = realloc(ix->cand, cap * sizeof(size_t));
                    if (!p) return -1;
                    ix->cand = p;
                    ix->capcand = cap;
                }
                if (n == 0) continue;
                memcpy(ix->cand + ix->ncand, ix->idx + ix->start[ci], n * sizeof(size_t));
                ix->ncand += n;
            }
    if (ix->ncand > 1) qsort(ix->cand, ix->ncand, sizeof(size_t), cmp_size);
    return 0;
}

/* fluid particles inside the shape join body k; any other particle inside is an overlap */
static int claim_fluid(build *w, int k, const double R[9], size_t *claimed)
{
    const sl_scene *sc = w->sc;
    const sl_solid *o = &w->solid[k];
    sl_particles *pt = w->pt;
    double rr = reach(o, sc->dim);
    *claimed = 0;
    if (index_near(w, o->centre, rr * (1.0 + 1e-9)) != 0) return -1;
    for (size_t c = 0; c < w->ix.ncand; c++) {
        size_t i = w->ix.cand[c];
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
    const sl_solid *o = &w->solid[k];
    sl_particles *pt = w->pt;
    const double dp = sc->dp;
    double rr = 0.0;
    for (size_t j = 0; j < pts->n; j++) {
        const double *p = pts->p + 3 * j;
        double r = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        rr = r > rr ? r : rr;
    }
    /* the particles there were before any body near the points, then the other bodies' */
    if (index_near(w, o->centre, (rr + dp) * (1.0 + 1e-9)) != 0) return -1;
    for (size_t c = 0; c < w->ix.ncand + (pt->n - w->nold); c++) {
        size_t i = c < w->ix.ncand ? w->ix.cand[c] : w->nold + (c - w->ix.ncand);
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
    const sl_solid *o = &w->solid[k];
    double q[4], R[9];
    axis_angle_quat(o->axis, o->angle, q);
    sl_quat_matrix(q, R);
    pointset pts = {NULL, 0, 0};
    const pointset *use = &pts;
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
        use = &w->cluster[w->from[k].item];
    }
    size_t before = w->pt->n;
    if (rc == 0) rc = place_points(w, k, R, use);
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
    b->shape = o->shape;
    memcpy(b->semi, o->semi, sizeof b->semi);
    b->material = o->material;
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
        mass_properties(sc, &w->solid[k], &B->b[k], pos, n, B->r0 + 3 * f);
        B->b[k].solid = w->from[k].item;
        start_motion(&w->solid[k], &B->b[k], B->r0 + 3 * f, n, pt, base);
    }
    free(pos);
    m->n = pt->n;
    m->nbodies = B->n;
    m->body_id0 = B->id0;
    m->nbody_particles = B->np;
    return 0;
}

/* ---- random placement ---- */

/* splitmix64 (Steele, Lea, Flood 2014): the same stream on every machine */
static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* uniform in [0, 1), 53 bits */
static double uniform01(uint64_t *s)
{
    return (double)(splitmix64(s) >> 11) * (1.0 / 9007199254740992.0);
}

/* the stream of scene item k: from its seed and its index */
static uint64_t stream_of(unsigned long seed, int k)
{
    uint64_t s = (uint64_t)seed * 0xD1B54A32D192ED03ull ^ ((uint64_t)k + 1) * 0x9E3779B97F4A7C15ull;
    splitmix64(&s);
    return s;
}

/* the bounding sphere of scene item k: its largest semi-axis; a cluster: its farthest point
 * from the centroid + dp/2 */
static double bounding_radius(const build *w, int k)
{
    const sl_solid *o = &w->sc->solids[k];
    if (o->shape != SL_SHAPE_CLUSTER) return reach(o, w->sc->dim);
    const pointset *p = &w->cluster[k];
    double r2 = 0.0;
    for (size_t i = 0; i < p->n; i++) {
        const double *q = p->p + 3 * i;
        double e = q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
        r2 = e > r2 ? e : r2;
    }
    return sqrt(r2) + 0.5 * w->sc->dp;
}

/* the volume of one body of scene item k (a cluster: its points' cells) */
static double body_volume(const build *w, int k)
{
    const sl_scene *sc = w->sc;
    const sl_solid *o = &sc->solids[k];
    double cell = sc->dim == 2 ? sc->dp * sc->dp : sc->dp * sc->dp * sc->dp;
    return o->shape == SL_SHAPE_CLUSTER ? (double)w->cluster[k].n * cell : shape_volume(o, sc->dim);
}

/* squared distance from x to the box [lo, hi] (0 inside), minimum image on periodic axes */
static double box_dist2(const sl_scene *sc, const double x[3], const double lo[3], const double hi[3])
{
    double d2 = 0.0;
    for (int a = 0; a < sc->dim; a++) {
        double xa = x[a];
        if (sc->periodic[a]) {
            double len = sc->domain_hi[a] - sc->domain_lo[a], mid = 0.5 * (lo[a] + hi[a]);
            if (xa - mid > 0.5 * len) xa -= len;
            else if (xa - mid < -0.5 * len) xa += len;
        }
        double g = lo[a] - xa > 0.0 ? lo[a] - xa : xa - hi[a] > 0.0 ? xa - hi[a] : 0.0;
        d2 += g * g;
    }
    return d2;
}

/* distance from y to the interval [lo, hi] (0 inside) */
static double gap1(double y, double lo, double hi)
{
    return y < lo ? lo - y : y > hi ? y - hi : 0.0;
}

/* does the sphere (x, r) keep a gap >= dp from the walls of every piece? A wall is the solid
 * its particles fill, bounded on the fluid side by the piece's surface (src/setup.c): a box's
 * face slabs (none on top when open_top), a channel's two plane walls, a pipe's ring about the
 * x axis, an obstacle's whole block. */
static int clear_of_walls(const sl_scene *sc, const double x[3], double r)
{
    const double need = r + sc->dp, need2 = need * need;
    const int dim = sc->dim, top = dim - 1;
    for (int i = 0; i < sc->n_pieces; i++) {
        const sl_piece *p = &sc->pieces[i];
        const double wl = p->layers * sc->dp;
        if (p->kind == SL_PIECE_BOX) {
            for (int a = 0; a < dim; a++)
                for (int side = 0; side < 2; side++) {
                    double slo[3] = {0, 0, 0}, shi[3] = {0, 0, 0};
                    if (side == 1 && a == top && p->open_top) continue;
                    for (int b = 0; b < dim; b++) {
                        slo[b] = p->lo[b] - wl;
                        shi[b] = p->hi[b] + (b == top && p->open_top ? 0.0 : wl);
                    }
                    if (side == 0) shi[a] = p->lo[a];
                    else slo[a] = p->hi[a];
                    if (box_dist2(sc, x, slo, shi) < need2) return 0;
                }
        } else if (p->kind == SL_PIECE_OBSTACLE) {
            if (box_dist2(sc, x, p->lo, p->hi) < need2) return 0;
        } else if (p->kind == SL_PIECE_CHANNEL) {
            if (gap1(x[1], p->lo[1] - wl, p->lo[1]) < need || gap1(x[1], p->hi[1], p->hi[1] + wl) < need)
                return 0;
        } else if (p->kind == SL_PIECE_PIPE) {
            double dy = x[1] - p->centre[1], dz = x[2] - p->centre[2];
            if (gap1(sqrt(dy * dy + dz * dz), p->radius, p->radius + wl) < need) return 0;
        }
    }
    return 1;
}

/* is x inside a box (above its floor when open_top), between a channel's walls or inside a
 * pipe? Bodies go only where a liquid can be: with any such piece, inside one of them. */
static int inside_container(const sl_scene *sc, const double x[3])
{
    int any = 0;
    for (int i = 0; i < sc->n_pieces; i++) {
        const sl_piece *p = &sc->pieces[i];
        int in = 1;
        if (p->kind == SL_PIECE_BOX) {
            for (int a = 0; a < sc->dim; a++)
                in = in && x[a] > p->lo[a] && (x[a] < p->hi[a] || (p->open_top && a == sc->dim - 1));
        } else if (p->kind == SL_PIECE_CHANNEL) {
            in = x[1] > p->lo[1] && x[1] < p->hi[1];
        } else if (p->kind == SL_PIECE_PIPE) {
            double dy = x[1] - p->centre[1], dz = x[2] - p->centre[2];
            in = dy * dy + dz * dz < p->radius * p->radius;
        } else {
            continue;
        }
        if (in) return 1;
        any = 1;
    }
    return !any;
}

/* bodies accepted so far, in a grid of cells >= the largest bounding diameter + dp, so that a
 * candidate's conflicts lie in the 3^dim cells around its own */
typedef struct grid {
    int nc[3];
    double cs[3];
    int *head;              /* per cell: a body in it (-1: none) */
    int *next;              /* per body: the next body of its cell */
    double *x, *r;          /* per body: centre (3), bounding radius */
    int n;
} grid;

static int grid_init(grid *g, const sl_scene *sc, double rmax, int cap)
{
    double cs = 2.0 * rmax + sc->dp, cells;
    memset(g, 0, sizeof *g);
    for (;;) {
        cells = 1.0;
        for (int a = 0; a < 3; a++) {
            double len = a < sc->dim ? sc->domain_hi[a] - sc->domain_lo[a] : 1.0;
            double n = a < sc->dim ? floor(len / cs) : 1.0;
            g->nc[a] = n < 1.0 ? 1 : (int)n;
            g->cs[a] = len / g->nc[a];
            cells *= g->nc[a];
        }
        if (cells <= 4194304.0) break;
        cs *= 1.5;
    }
    g->head = malloc((size_t)cells * sizeof(int));
    g->next = malloc((size_t)(cap > 0 ? cap : 1) * sizeof(int));
    g->x = malloc(3 * (size_t)(cap > 0 ? cap : 1) * sizeof(double));
    g->r = malloc((size_t)(cap > 0 ? cap : 1) * sizeof(double));
    if (!g->head || !g->next || !g->x || !g->r) return -1;
    for (size_t c = 0; c < (size_t)cells; c++) g->head[c] = -1;
    return 0;
}

static void grid_free(grid *g)
{
    free(g->head);
    free(g->next);
    free(g->x);
    free(g->r);
}

static int grid_cell(const grid *g, const sl_scene *sc, const double x[3], int a)
{
    if (a >= sc->dim) return 0;
    double q = floor((x[a] - sc->domain_lo[a]) / g->cs[a]);
    return q < 0.0 ? 0 : q >= g->nc[a] ? g->nc[a] - 1 : (int)q;
}

static size_t grid_index(const grid *g, const int c[3])
{
    return ((size_t)c[2] * (size_t)g->nc[1] + (size_t)c[1]) * (size_t)g->nc[0] + (size_t)c[0];
}

static void grid_add(grid *g, const sl_scene *sc, const double x[3], double r)
{
    int c[3];
    for (int a = 0; a < 3; a++) c[a] = grid_cell(g, sc, x, a);
    size_t ci = grid_index(g, c);
    memcpy(g->x + 3 * g->n, x, 3 * sizeof(double));
    g->r[g->n] = r;
    g->next[g->n] = g->head[ci];
    g->head[ci] = g->n++;
}

/* is a body there closer than dp to the sphere (x, r)? (minimum image on periodic axes) */
static int grid_conflict(const grid *g, const sl_scene *sc, const double x[3], double r)
{
    int c0[3], lo[3], hi[3];
    for (int a = 0; a < 3; a++) {
        c0[a] = grid_cell(g, sc, x, a);
        int all = g->nc[a] < 3;      /* every cell, once */
        lo[a] = all ? 0 : c0[a] - 1;
        hi[a] = all ? g->nc[a] - 1 : c0[a] + 1;
        if (!all && !(a < sc->dim && sc->periodic[a])) {
            lo[a] = lo[a] < 0 ? 0 : lo[a];
            hi[a] = hi[a] >= g->nc[a] ? g->nc[a] - 1 : hi[a];
        }
    }
    for (int k = lo[2]; k <= hi[2]; k++)
        for (int j = lo[1]; j <= hi[1]; j++)
            for (int i = lo[0]; i <= hi[0]; i++) {
                int c[3] = {i, j, k};
                for (int a = 0; a < 3; a++) c[a] = (c[a] + g->nc[a]) % g->nc[a];
                for (int b = g->head[grid_index(g, c)]; b >= 0; b = g->next[b]) {
                    double d[3], need = r + g->r[b] + sc->dp;
                    offset(sc, x, g->x + 3 * b, d);
                    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < need * need) return 1;
                }
            }
    return 0;
}

/* the count copies of scene item k as bodies first.. (random sequential addition) */
static int place_item(build *w, int k, int first, double r, grid *g)
{
    const sl_scene *sc = w->sc;
    const sl_solid *o = &sc->solids[k];
    const sl_placement *p = &o->placement;
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, region = 1.0;
    for (int a = 0; a < sc->dim; a++) {
        double slack = 1e-9 * (sc->domain_hi[a] - sc->domain_lo[a]);
        /* a periodic axis the region spans whole: bodies may straddle its ends */
        int wrap = sc->periodic[a] && p->lo[a] <= sc->domain_lo[a] + slack &&
                   p->hi[a] >= sc->domain_hi[a] - slack;
        lo[a] = wrap ? p->lo[a] : p->lo[a] + r;
        hi[a] = wrap ? p->hi[a] : p->hi[a] - r;
        region *= p->hi[a] - p->lo[a];
        if (!(hi[a] >= lo[a])) {
            snprintf(w->err, w->errlen, "%s:%d: solids[%d]: a body of bounding radius %g m does "
                     "not fit in the region (%c in [%g, %g]): enlarge the region", sc->path,
                     o->line, k, r, "xyz"[a], p->lo[a], p->hi[a]);
            return -1;
        }
    }
    uint64_t st = stream_of(p->seed, k);
    long long tries = 0, max = 5000LL * p->count;
    int placed = 0;
    while (placed < p->count && tries < max) {
        double x[3] = {0, 0, 0};
        tries++;
        for (int a = 0; a < sc->dim; a++) x[a] = lo[a] + uniform01(&st) * (hi[a] - lo[a]);
        if (!inside_container(sc, x) || !clear_of_walls(sc, x, r) || grid_conflict(g, sc, x, r))
            continue;
        sl_solid *c = &w->solid[first + placed];
        *c = *o;
        c->placement.on = 0;
        memcpy(c->centre, x, sizeof x);
        w->from[first + placed].item = k;
        w->from[first + placed].copy = placed + 1;
        w->from[first + placed].of = p->count;
        grid_add(g, sc, x, r);
        placed++;
    }
    if (placed == p->count) return 0;
    double phi = p->volume_fraction > 0.0 ? p->volume_fraction : p->count * body_volume(w, k) / region;
    snprintf(w->err, w->errlen, "%s:%d: solids[%d]: placed only %d of %d bodies at random in the "
             "region after %lld tries (volume fraction %.3g is too dense for random sequential "
             "placement: lower it or enlarge the region)", sc->path, o->line, k, placed, p->count,
             tries, phi);
    return -1;
}

/* the scene's items as w->n concrete solids, in item order (a placed item's copies together):
 * clusters read, explicit solids as they are, placed ones drawn around them */
static int expand(build *w)
{
    const sl_scene *sc = w->sc;
    int first[SL_MAX_SOLIDS], n = 0, rc = 0, placed = 0;
    double radius[SL_MAX_SOLIDS], rmax = 0.0;
    grid g;
    for (int k = 0; k < sc->n_solids; k++) {
        first[k] = n;
        n += sc->solids[k].placement.on ? sc->solids[k].placement.count : 1;
        placed |= sc->solids[k].placement.on;
    }
    w->n = n;
    w->solid = calloc(n > 0 ? (size_t)n : 1, sizeof(sl_solid));
    w->from = calloc(n > 0 ? (size_t)n : 1, sizeof(origin));
    w->cluster = calloc(sc->n_solids > 0 ? (size_t)sc->n_solids : 1, sizeof(pointset));
    if (!w->solid || !w->from || !w->cluster) return -1;
    for (int k = 0; k < sc->n_solids; k++) {
        if (sc->solids[k].shape == SL_SHAPE_CLUSTER &&
            read_cluster(sc, k, &w->cluster[k], w->err, w->errlen) != 0)
            return -1;
        radius[k] = bounding_radius(w, k);
        rmax = radius[k] > rmax ? radius[k] : rmax;
    }
    if (!placed) {               /* every solid where the scene puts it */
        for (int k = 0; k < n; k++) {
            w->solid[k] = sc->solids[k];
            w->from[k].item = k;
        }
        return 0;
    }
    if (grid_init(&g, sc, rmax, n) != 0) rc = -1;
    for (int k = 0; rc == 0 && k < sc->n_solids; k++) {
        if (sc->solids[k].placement.on) continue;
        w->solid[first[k]] = sc->solids[k];
        w->from[first[k]].item = k;
        grid_add(&g, sc, sc->solids[k].centre, radius[k]);
    }
    for (int k = 0; rc == 0 && k < sc->n_solids; k++)
        if (sc->solids[k].placement.on) rc = place_item(w, k, first[k], radius[k], &g);
    grid_free(&g);
    return rc;
}

int sl_solids_build(const sl_scene *sc, sl_model *m, sl_particles *pt, sl_bodies *B, char *err,
                    size_t errlen)
{
    memset(B, 0, sizeof *B);
    if (err && errlen) err[0] = '\0';
    B->dim = sc->dim;
    B->rho0 = sc->rho0;
    /* the laminar term's Laplacian form, nu grad^2 v, hands a rigid surface the traction
     * mu dv/dn, which exceeds the stress's mu (grad v + grad v^T) . n by mu Omega x n; its
     * torque, 2 mu V Omega, comes off in sl_bodies_set_forces. A power law's mu varies over
     * the surface: there the mean over each body's surface layer stands for it (docs/bodies.md) */
    const int laminar = sc->visc == SL_VISC_LAMINAR;
    B->spin_viscosity = laminar && !sc->rheology.on ? sc->rho0 * sc->nu : 0.0;
    B->spin_from_surface = laminar && sc->rheology.on;
    for (int a = 0; a < 3; a++) {
        B->gravity[a] = sc->gravity[a];
        B->body_force[a] = sc->body_force[a];
        B->reduced_gravity[a] = sc->reduced_gravity[a];
        B->periodic[a] = sc->periodic[a];
        B->lo[a] = sc->domain_lo[a];
        B->len[a] = sc->domain_hi[a] - sc->domain_lo[a];
    }
    build w;
    memset(&w, 0, sizeof w);
    w.sc = sc;
    w.pt = pt;
    w.nold = pt->n;
    w.err = err;
    w.errlen = errlen;
    int rc = expand(&w);
    if (rc == 0) {
        B->first = calloc((size_t)w.n + 1, sizeof(uint32_t));
        B->b = calloc(w.n > 0 ? (size_t)w.n : 1, sizeof(sl_body));
        w.owner = calloc(pt->n > 0 ? pt->n : 1, sizeof(int));
        rc = B->first && B->b && w.owner ? 0 : -1;
    }
    if (rc == 0 && w.n > 0) {
        double rmax = 0.0;
        for (int k = 0; k < sc->n_solids; k++) {
            double r = bounding_radius(&w, k);
            rmax = r > rmax ? r : rmax;
        }
        rc = index_build(&w, rmax > 2.0 * sc->dp ? rmax : 2.0 * sc->dp);
    }
    for (size_t i = 0; rc == 0 && i < pt->n; i++) w.owner[i] = -1;
    B->n = w.n;
    for (int k = 0; rc == 0 && k < w.n; k++) {
        rc = make_solid(&w, k);
        if (rc != 0 && !err[0]) {
            char name[64];
            snprintf(err, errlen, "%s: %s: out of memory", sc->path, body_name(&w.from[k], name, sizeof name));
        }
    }
    if (rc == 0 && w.n > 0) rc = assemble(&w, m, B);
    if (rc == 0 && w.n == 0) {
        B->id0 = (uint32_t)pt->n;
        m->nbodies = 0;
        m->body_id0 = pt->n;
        m->nbody_particles = 0;
    }
    free(w.owner);
    index_free(&w.ix);
    free(w.solid);
    free(w.from);
    for (int k = 0; w.cluster && k < sc->n_solids; k++) free(w.cluster[k].p);
    free(w.cluster);
    if (rc != 0) {
        if (!err[0]) snprintf(err, errlen, "%s: solids: out of memory", sc->path);
        sl_bodies_free(B);
    }
    return rc;
}
