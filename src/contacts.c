/* contacts.c: DEM contacts (include/sluice/contacts.h, docs/bodies.md "Contacts").
 *
 * Normal force, with delta the overlap and delta' its rate (positive while closing):
 *   Hertz (3.41, 3.43, 3.45): F_n = K delta^3/2 + alpha sqrt(m K) delta^1/4 delta',
 *     K = 4/3 E* sqrt(R*), alpha = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2).
 *     The thesis's damping coefficient (3.47) lacks the factor sqrt(5) (and 3.55 writes the
 *     damping with delta^1/2 and a dimensionless gamma); we use the published Tsuji form, whose
 *     coefficient of restitution is e for every impact speed (validation.md 10).
 *   linear (3.34, 3.37, 3.38): F_n = k_n delta + 2 zeta sqrt(m k_n) delta',
 *     zeta = |ln e| / sqrt(ln^2 e + pi^2).
 * The force acts while the surfaces overlap and is not clamped at zero, as in the closed forms
 * that relate alpha and zeta to e. m is the effective mass of the pair at the contact point
 * along the normal, 1/m = sum over free bodies of 1/M + (a x n) . I^-1 (a x n), which is the
 * reduced mass m* of 3.39 for central impacts and keeps e exact for eccentric ones.
 * Tangential (3.35-3.36, 3.42, 3.44, 3.48, 3.60): F_t = -k_t xi - c_t v_t, capped at mu F_n,
 *   Hertz-Mindlin k_t = 8 G* sqrt(R* delta), c_t = 2 sqrt(5/6) beta sqrt(m k_t);
 *   linear k_t = 2/7 k_n, c_t = 2 zeta sqrt(m k_t).
 * Pair materials: E* and G* from both sides (3.58), e and mu the mean of the two. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
#include "sluice/contacts.h"

static const double PI = 3.14159265358979323846;

/* ---- vector helpers ---- */
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
static void rotate(const double R[9], const double b[3], double d[3])
{
    for (int r = 0; r < 3; r++) d[r] = R[3 * r] * b[0] + R[3 * r + 1] * b[1] + R[3 * r + 2] * b[2];
}

/* ---- the force law ---- */
static double damping_ratio(double e)
{
    double l = log(e);
    return fabs(l) / sqrt(l * l + PI * PI);
}

static double e_star(const sl_material *a, const sl_material *b)
{
    return 1.0 / ((1.0 - a->poisson_ratio * a->poisson_ratio) / a->young_modulus +
                  (1.0 - b->poisson_ratio * b->poisson_ratio) / b->young_modulus);
}

static double g_star(const sl_material *a, const sl_material *b)
{
    return 1.0 / (2.0 * (2.0 - a->poisson_ratio) * (1.0 + a->poisson_ratio) / a->young_modulus +
                  2.0 * (2.0 - b->poisson_ratio) * (1.0 + b->poisson_ratio) / b->young_modulus);
}

static double normal_stiffness(sl_contact_model model, double stiffness, const sl_material *a,
                               const sl_material *b, double r_eff)
{
    return model == SL_CONTACT_LINEAR ? stiffness : 4.0 / 3.0 * e_star(a, b) * sqrt(r_eff);
}

/* normal force (positive pushes apart) from the overlap and its rate (positive closing) */
static double normal_force(sl_contact_model model, double stiffness, const sl_material *a,
                           const sl_material *b, double r_eff, double m_eff, double delta,
                           double rate)
{
    if (!(delta > 0.0)) return 0.0;
    double e = 0.5 * (a->restitution + b->restitution), zeta = damping_ratio(e);
    double k = normal_stiffness(model, stiffness, a, b, r_eff);
    if (model == SL_CONTACT_LINEAR) return k * delta + 2.0 * zeta * sqrt(m_eff * k) * rate;
    double alpha = sqrt(5.0) * zeta;
    return k * delta * sqrt(delta) + alpha * sqrt(m_eff * k) * sqrt(sqrt(delta)) * rate;
}

/* ---- geometry ---- */
typedef struct touch {
    double delta;             /* overlap (negative: gap) */
    double n[3];              /* unit normal from i towards j (or the wall) */
    double arm_i[3];          /* contact point - centre of i */
    double r_eff;             /* effective radius R* */
} touch;

static int is_round(const sl_body *b)
{
    return b->shape == SL_SHAPE_CIRCLE || b->shape == SL_SHAPE_SPHERE;
}

/* x - y with the minimum image on periodic axes */
static void separation(const sl_bodies *B, const double x[3], const double y[3], double d[3])
{
    for (int a = 0; a < 3; a++) {
        d[a] = x[a] - y[a];
        if (B->periodic[a]) {
            d[a] -= B->len[a] * floor(d[a] / B->len[a] + 0.5);
        }
    }
}

static void wrapped_centre(const sl_bodies *B, const sl_body *b, double c[3])
{
    for (int a = 0; a < 3; a++) {
        c[a] = b->x[a];
        if (B->periodic[a]) {
            double y = fmod(c[a] - B->lo[a], B->len[a]);
            c[a] = B->lo[a] + (y < 0.0 ? y + B->len[a] : y);
        }
    }
}

/* signed gap of the point x from the wall (positive on the fluid side) and the unit normal
 * pointing into the wall; returns 0 when the wall is not there (beyond a face's extent) */
static int wall_gap(const sl_dem_wall *w, int dim, const double x[3], double reach, double *gap,
                    double n[3])
{
    n[0] = n[1] = n[2] = 0.0;
    if (w->kind == SL_DEM_PLANE) {
        for (int a = 0; a < dim; a++)
            if (w->n[a] == 0.0 && (x[a] < w->lo[a] - reach || x[a] > w->hi[a] + reach)) return 0;
        *gap = dot3(w->n, x) - w->d;
        for (int a = 0; a < 3; a++) n[a] = -w->n[a];
        return 1;
    }
    if (w->kind == SL_DEM_PIPE) {
        if (x[0] < w->lo[0] - reach || x[0] > w->hi[0] + reach) return 0;
        double ry = x[1] - w->c[1], rz = x[2] - w->c[2], rho = sqrt(ry * ry + rz * rz);
        *gap = w->r - rho;
        if (rho > 0.0) {
            n[1] = ry / rho;
            n[2] = rz / rho;
        } else {
            n[1] = 1.0;
        }
        return 1;
    }
    double q[3], d[3], dist2 = 0.0;
    for (int a = 0; a < 3; a++) {
        q[a] = a < dim ? fmin(fmax(x[a], w->lo[a]), w->hi[a]) : x[a];
        d[a] = q[a] - x[a];
        dist2 += d[a] * d[a];
    }
    if (dist2 > 0.0) {
        double dist = sqrt(dist2);
        *gap = dist;
        for (int a = 0; a < 3; a++) n[a] = d[a] / dist;
        return 1;
    }
    /* inside the block: out through the nearest face */
    double best = INFINITY;
    for (int a = 0; a < dim; a++) {
        double lo = x[a] - w->lo[a], hi = w->hi[a] - x[a];
        if (lo < best) { best = lo; n[0] = n[1] = n[2] = 0.0; n[a] = 1.0; }
        if (hi < best) { best = hi; n[0] = n[1] = n[2] = 0.0; n[a] = -1.0; }
    }
    *gap = -best;
    return 1;
}

/* two round bodies: analytic spheres */
static void touch_round(const sl_body *bi, const sl_body *bj, const double D[3], double dist,
                        touch *t)
{
    double ri = bi->semi[0], rj = bj->semi[0];
    t->delta = ri + rj - dist;
    for (int a = 0; a < 3; a++) {
        t->n[a] = dist > 0.0 ? D[a] / dist : (a == 0);
        t->arm_i[a] = t->n[a] * (ri - 0.5 * t->delta);
    }
    t->r_eff = ri * rj / (ri + rj);
}

static void particle_offset(const sl_contacts *C, const sl_bodies *B, int k, int p, double d[3])
{
    rotate(C->rot + 9 * k, B->r0 + 3 * (size_t)p, d);
}

/* DCDEM: the deepest pair of facing surface particles (spheres of diameter dp); returns 0 when
 * no pair is closer than 2 dp */
static int touch_particles(const sl_contacts *C, const sl_bodies *B, int i, int j,
                           const double D[3], touch *t)
{
    const double dp = C->dp, reach_j = B->b[j].radius + 2.0 * dp;
    double best = 4.0 * dp * dp, best_d[3] = {0}, best_p[3] = {0};
    for (int s = C->surface[i]; s < C->surface[i + 1]; s++) {
        double rp[3], rel[3];
        particle_offset(C, B, i, C->surf[s], rp);
        for (int a = 0; a < 3; a++) rel[a] = rp[a] - D[a];
        if (dot3(rel, rel) > reach_j * reach_j) continue;
        for (int u = C->surface[j]; u < C->surface[j + 1]; u++) {
            double rq[3], d[3];
            particle_offset(C, B, j, C->surf[u], rq);
            for (int a = 0; a < 3; a++) d[a] = D[a] + rq[a] - rp[a];
            double d2 = dot3(d, d);
            if (d2 < best) {
                best = d2;
                memcpy(best_d, d, sizeof best_d);
                memcpy(best_p, rp, sizeof best_p);
            }
        }
    }
    if (best >= 4.0 * dp * dp) return 0;
    double dist = sqrt(best);
    t->delta = dp - dist;
    for (int a = 0; a < 3; a++) {
        t->n[a] = dist > 0.0 ? best_d[a] / dist : (a == 0);
        t->arm_i[a] = best_p[a] + t->n[a] * (0.5 * dp - 0.5 * t->delta);
    }
    t->r_eff = 0.25 * dp;
    return 1;
}

static int touch_bodies(const sl_contacts *C, const sl_bodies *B, int i, int j, touch *t)
{
    const sl_body *bi = &B->b[i], *bj = &B->b[j];
    double D[3];
    separation(B, bj->x, bi->x, D);
    double dist = sqrt(dot3(D, D));
    if (is_round(bi) && is_round(bj)) {
        if (dist > bi->semi[0] + bj->semi[0] + C->dp) return 0;
        touch_round(bi, bj, D, dist, t);
        return 1;
    }
    if (dist > bi->radius + bj->radius + 2.0 * C->dp) return 0;
    return touch_particles(C, B, i, j, D, t);
}

static int touch_wall(const sl_contacts *C, const sl_bodies *B, int i, const sl_dem_wall *w,
                      touch *t)
{
    const sl_body *b = &B->b[i];
    double c[3], n[3], gap;
    wrapped_centre(B, b, c);
    if (is_round(b)) {
        double r = b->semi[0];
        if (!wall_gap(w, B->dim, c, r, &gap, n) || gap > r + C->dp) return 0;
        t->delta = r - gap;
        memcpy(t->n, n, sizeof t->n);
        for (int a = 0; a < 3; a++) t->arm_i[a] = n[a] * (r - 0.5 * t->delta);
        t->r_eff = w->kind == SL_DEM_PIPE ? r * w->r / (w->r - r) : r;
        return 1;
    }
    if (!wall_gap(w, B->dim, c, b->radius, &gap, n) || gap > b->radius + 2.0 * C->dp) return 0;
    const double a_p = 0.5 * C->dp;
    double best = INFINITY, best_n[3] = {0}, best_p[3] = {0};
    for (int s = C->surface[i]; s < C->surface[i + 1]; s++) {
        double rp[3], x[3];
        particle_offset(C, B, i, C->surf[s], rp);
        for (int a = 0; a < 3; a++) x[a] = c[a] + rp[a];
        if (wall_gap(w, B->dim, x, a_p, &gap, n) && gap < best) {
            best = gap;
            memcpy(best_n, n, sizeof best_n);
            memcpy(best_p, rp, sizeof best_p);
        }
    }
    if (best > 2.0 * C->dp) return 0;
    t->delta = a_p - best;
    memcpy(t->n, best_n, sizeof t->n);
    for (int a = 0; a < 3; a++) t->arm_i[a] = best_p[a] + best_n[a] * (a_p - 0.5 * t->delta);
    t->r_eff = a_p;
    return 1;
}

/* ---- dynamics at the contact point ---- */
static void world_inv_inertia(const sl_contacts *C, const sl_body *b, int k, double out[9])
{
    const double *R = C->rot + 9 * k;
    double tmp[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            tmp[3 * r + c] = R[3 * r] * b->inv_inertia[c] + R[3 * r + 1] * b->inv_inertia[3 + c] +
                             R[3 * r + 2] * b->inv_inertia[6 + c];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            out[3 * r + c] = tmp[3 * r] * R[3 * c] + tmp[3 * r + 1] * R[3 * c + 1] + tmp[3 * r + 2] * R[3 * c + 2];
}

/* 1 / M + (a x n) . I^-1 (a x n), or 0 for a body that does not respond */
static double inverse_mass_at(const sl_contacts *C, const sl_body *b, int k, const double arm[3],
                              const double n[3])
{
    if (b->motion != SL_MOTION_FREE) return 0.0;
    double an[3], Iw[9], y[3];
    cross3(arm, n, an);
    world_inv_inertia(C, b, k, Iw);
    rotate(Iw, an, y);
    return 1.0 / b->mass + dot3(an, y);
}

static void point_velocity(const sl_body *b, const double arm[3], double u[3])
{
    cross3(b->w, arm, u);
    for (int a = 0; a < 3; a++) u[a] += b->v[a];
}

static void project_spring(const double xi_in[3], const double n[3], double xi[3])
{
    double len = sqrt(dot3(xi_in, xi_in)), dn = dot3(xi_in, n);
    for (int a = 0; a < 3; a++) xi[a] = xi_in[a] - dn * n[a];
    double l2 = sqrt(dot3(xi, xi));
    if (l2 > 0.0)
        for (int a = 0; a < 3; a++) xi[a] *= len / l2;
}

/* ---- the contact list ---- */
static long pair_key(const sl_contacts *C, int nb, int i, int j)
{
    return (long)i * (nb + C->nwalls) + (j >= 0 ? C->nwalls + j : -1 - j);
}

static const sl_contact *find_old(const sl_contacts *C, int nb, long key)
{
    size_t lo = 0, hi = C->n;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        long k = pair_key(C, nb, C->c[mid].i, C->c[mid].j);
        if (k == key) return &C->c[mid];
        if (k < key) lo = mid + 1;
        else hi = mid;
    }
    return NULL;
}

static sl_contact *push_new(sl_contacts *C)
{
    if (C->n_new == C->cap_new) {
        size_t cap = C->cap_new ? 2 * C->cap_new : 64;
        sl_contact *c = realloc(C->c_new, cap * sizeof(sl_contact));
        if (!c) return NULL;
        C->c_new = c;
        C->cap_new = cap;
    }
    sl_contact *c = &C->c_new[C->n_new++];
    memset(c, 0, sizeof *c);
    return c;
}

/* the law at one touch: forces on j (F) and the torques on both sides */
static void apply(sl_contacts *C, sl_bodies *B, int i, int j, const touch *t, double tau)
{
    sl_body *bi = &B->b[i], *bj = j >= 0 ? &B->b[j] : NULL;
    const sl_material *mi = &bi->material, *mj = bj ? &bj->material : &C->wall_material;
    double arm_j[3] = {0}, ui[3], uj[3] = {0}, vrel[3];
    if (bj) {
        double D[3];
        separation(B, bj->x, bi->x, D);
        for (int a = 0; a < 3; a++) arm_j[a] = t->arm_i[a] - D[a];
        point_velocity(bj, arm_j, uj);
    }
    point_velocity(bi, t->arm_i, ui);
    for (int a = 0; a < 3; a++) vrel[a] = uj[a] - ui[a];
    double inv = inverse_mass_at(C, bi, i, t->arm_i, t->n) +
                 (bj ? inverse_mass_at(C, bj, j, arm_j, t->n) : 0.0);
    if (!(inv > 0.0)) return;
    sl_contact *c = push_new(C);
    if (!c) return;
    c->i = i;
    c->j = j;
    memcpy(c->n, t->n, sizeof c->n);
    c->delta = t->delta;
    c->approach = -dot3(vrel, t->n);
    c->m_eff = 1.0 / inv;
    for (int a = 0; a < 3; a++) c->vt[a] = vrel[a] + c->approach * t->n[a];
    c->kn = normal_stiffness(C->model, C->stiffness, mi, mj, t->r_eff);
    if (!(t->delta > 0.0)) return;   /* near: kept for the time-step limit only */
    c->fn = normal_force(C->model, C->stiffness, mi, mj, t->r_eff, c->m_eff, t->delta, c->approach);
    c->mu = 0.5 * (mi->friction + mj->friction);
    double zeta = damping_ratio(0.5 * (mi->restitution + mj->restitution));
    c->kt = C->model == SL_CONTACT_LINEAR ? 2.0 / 7.0 * c->kn
                                          : 8.0 * g_star(mi, mj) * sqrt(t->r_eff * t->delta);
    double ct = (C->model == SL_CONTACT_LINEAR ? 2.0 : 2.0 * sqrt(5.0 / 6.0)) * zeta * sqrt(c->m_eff * c->kt);
    const sl_contact *old = find_old(C, B->n, pair_key(C, B->n, i, j));
    double xi[3] = {0}, ft[3], F[3];
    if (old) {
        project_spring(old->xi, t->n, xi);
        memcpy(c->xi, old->xi, sizeof c->xi);
    }
    for (int a = 0; a < 3; a++) ft[a] = -c->kt * (xi[a] + tau * c->vt[a]) - ct * c->vt[a];
    double ftl = sqrt(dot3(ft, ft)), cap = c->mu * fmax(c->fn, 0.0);
    if (ftl > cap)
        for (int a = 0; a < 3; a++) ft[a] *= cap / ftl;
    for (int a = 0; a < 3; a++) F[a] = c->fn * t->n[a] + ft[a];
    double ti[3], tj[3];
    cross3(t->arm_i, F, ti);
    for (int a = 0; a < 3; a++) {
        bi->f[a] -= F[a];
        bi->t[a] -= ti[a];
    }
    if (bj) {
        cross3(arm_j, F, tj);
        for (int a = 0; a < 3; a++) {
            bj->f[a] += F[a];
            bj->t[a] += tj[a];
        }
    }
}

static int takes_part(const sl_body *b) { return b->motion == SL_MOTION_FREE; }

void sl_contacts_forces(sl_contacts *C, sl_bodies *B, double tau)
{
    if (!C->on) return;
    C->n_new = 0;
    for (int k = 0; k < B->n; k++) sl_quat_matrix(B->b[k].q, C->rot + 9 * k);
    for (int i = 0; i < B->n; i++) {
        touch t;
        if (takes_part(&B->b[i]))
            for (int w = 0; w < C->nwalls; w++)
                if (touch_wall(C, B, i, &C->walls[w], &t)) apply(C, B, i, -1 - w, &t, tau);
        for (int j = i + 1; j < B->n; j++) {
            if (!takes_part(&B->b[i]) && !takes_part(&B->b[j])) continue;
            if (touch_bodies(C, B, i, j, &t)) apply(C, B, i, j, &t, tau);
        }
    }
    if (B->dim == 2)
        for (int k = 0; k < B->n; k++) {
            B->b[k].f[2] = 0.0;
            B->b[k].t[0] = B->b[k].t[1] = 0.0;
        }
}

void sl_contacts_commit(sl_contacts *C, double dt)
{
    if (!C->on) return;
    size_t kept = 0;
    for (size_t k = 0; k < C->n_new; k++) {
        sl_contact c = C->c_new[k];
        if (!(c.delta > 0.0)) continue;
        double xi[3];
        project_spring(c.xi, c.n, xi);
        for (int a = 0; a < 3; a++) xi[a] += dt * c.vt[a];
        double len = sqrt(dot3(xi, xi)), cap = c.kt > 0.0 ? c.mu * fmax(c.fn, 0.0) / c.kt : 0.0;
        if (len > cap)
            for (int a = 0; a < 3; a++) xi[a] *= cap / len;
        memcpy(c.xi, xi, sizeof xi);
        C->c_new[kept++] = c;
    }
    /* swap: the committed list is the last evaluation's touching pairs */
    sl_contact *tmp = C->c;
    size_t cap = C->cap;
    C->c = C->c_new;
    C->cap = C->cap_new;
    C->n = kept;
    C->c_new = tmp;
    C->cap_new = cap;
    C->n_new = 0;
}

double sl_contacts_dt(const sl_contacts *C, double dt_hint)
{
    double dt = INFINITY;
    if (!C->on) return dt;
    for (size_t k = 0; k < C->n_new; k++) {
        const sl_contact *c = &C->c_new[k];
        int touching = c->delta > 0.0;
        int closing = c->approach > 0.0 && -c->delta < 2.0 * c->approach * dt_hint;
        if (!touching && !closing) continue;
        double m = c->m_eff, lim;
        if (C->model == SL_CONTACT_LINEAR) {
            lim = PI * sqrt(m / C->stiffness) / 50.0;
        } else {
            double kn = c->kn;
            /* a resting contact oscillates like an impact whose deepest overlap is delta */
            double v_rest = touching ? sqrt(16.0 * kn * pow(c->delta, 2.5) / (15.0 * m)) : 0.0;
            double v = fmax(fmax(c->approach, -c->approach), v_rest);
            if (!(v > 0.0)) continue;
            lim = 3.21 / 50.0 * pow(m / kn, 0.4) * pow(v, -0.2);
        }
        if (lim < dt) dt = lim;
    }
    return dt;
}

/* ---- set-up ---- */
static int add_wall(sl_contacts *C, sl_dem_wall w)
{
    sl_dem_wall *p = realloc(C->walls, (size_t)(C->nwalls + 1) * sizeof *p);
    if (!p) return -1;
    C->walls = p;
    C->walls[C->nwalls++] = w;
    return 0;
}

static int add_plane(sl_contacts *C, const sl_piece *p, int axis, double sign, double at)
{
    sl_dem_wall w;
    memset(&w, 0, sizeof w);
    w.kind = SL_DEM_PLANE;
    w.n[axis] = sign;
    w.d = sign * at;
    memcpy(w.lo, p->lo, sizeof w.lo);
    memcpy(w.hi, p->hi, sizeof w.hi);
    return add_wall(C, w);
}

static int walls_of_piece(sl_contacts *C, const sl_scene *sc, const sl_piece *p)
{
    int top = sc->dim - 1, rc = 0;
    if (p->kind == SL_PIECE_BOX) {
        for (int a = 0; a < sc->dim && rc == 0; a++) {
            rc = add_plane(C, p, a, 1.0, p->lo[a]);
            if (rc == 0 && !(a == top && p->open_top)) rc = add_plane(C, p, a, -1.0, p->hi[a]);
        }
    } else if (p->kind == SL_PIECE_CHANNEL) {
        rc = add_plane(C, p, 1, 1.0, p->lo[1]);
        if (rc == 0) rc = add_plane(C, p, 1, -1.0, p->hi[1]);
    } else if (p->kind == SL_PIECE_PIPE || p->kind == SL_PIECE_OBSTACLE) {
        sl_dem_wall w;
        memset(&w, 0, sizeof w);
        w.kind = p->kind == SL_PIECE_PIPE ? SL_DEM_PIPE : SL_DEM_BLOCK;
        memcpy(w.lo, p->lo, sizeof w.lo);
        memcpy(w.hi, p->hi, sizeof w.hi);
        memcpy(w.c, p->centre, sizeof w.c);
        w.r = p->radius;
        rc = add_wall(C, w);
    }
    return rc;
}

/* the surface particles of a body: fewer than 2 dim neighbours at one spacing (all of a sparse
 * cluster). Neighbours are found by a sweep along the body-frame x. */
typedef struct sweep_item { double x; int p; } sweep_item;
static int cmp_sweep(const void *a, const void *b)
{
    double xa = ((const sweep_item *)a)->x, xb = ((const sweep_item *)b)->x;
    return xa < xb ? -1 : xa > xb;
}

static int find_surfaces(sl_contacts *C, const sl_bodies *B)
{
    C->surface = malloc((size_t)(B->n + 1) * sizeof(int));
    C->surf = malloc((B->np > 0 ? B->np : 1) * sizeof(int));
    sweep_item *s = malloc((B->np > 0 ? B->np : 1) * sizeof *s);
    int *nb = malloc((B->np > 0 ? B->np : 1) * sizeof(int));
    if (!C->surface || !C->surf || !s || !nb) {
        free(s);
        free(nb);
        return -1;
    }
    const double reach = 1.01 * C->dp;
    int count = 0;
    for (int k = 0; k < B->n; k++) {
        int f = (int)B->first[k], e = (int)B->first[k + 1], np = e - f;
        C->surface[k] = count;
        for (int q = 0; q < np; q++) {
            s[q].x = B->r0[3 * (size_t)(f + q)];
            s[q].p = f + q;
            nb[q] = 0;
        }
        qsort(s, (size_t)np, sizeof *s, cmp_sweep);
        for (int q = 0; q < np; q++)
            for (int u = q + 1; u < np && s[u].x - s[q].x <= reach; u++) {
                const double *a = B->r0 + 3 * (size_t)s[q].p, *b = B->r0 + 3 * (size_t)s[u].p;
                double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
                if (dot3(d, d) <= reach * reach) {
                    nb[q]++;
                    nb[u]++;
                }
            }
        for (int q = 0; q < np; q++)
            if (nb[q] < 2 * B->dim) C->surf[count++] = s[q].p;
    }
    C->surface[B->n] = count;
    free(s);
    free(nb);
    return 0;
}

int sl_contacts_init(sl_contacts *C, const sl_scene *sc, const sl_bodies *B, char *err,
                     size_t errlen)
{
    memset(C, 0, sizeof *C);
    if (!sc->contacts.on || B->n == 0) return 0;
    C->on = 1;
    C->model = sc->contacts.model;
    C->stiffness = sc->contacts.stiffness;
    C->wall_material = sc->contacts.walls;
    C->dp = sc->dp;
    int rc = 0;
    for (int k = 0; k < sc->n_pieces && rc == 0; k++) rc = walls_of_piece(C, sc, &sc->pieces[k]);
    C->rot = malloc((size_t)B->n * 9 * sizeof(double));
    if (rc != 0 || !C->rot || find_surfaces(C, B) != 0) {
        sl_contacts_free(C);
        snprintf(err, errlen, "%s: out of memory for the contacts of %d bodies", sc->path, B->n);
        return -1;
    }
    return 0;
}

void sl_contacts_free(sl_contacts *C)
{
    free(C->walls);
    free(C->c);
    free(C->c_new);
    free(C->surface);
    free(C->surf);
    free(C->rot);
    memset(C, 0, sizeof *C);
}

/* the committed state only (walls, surfaces and scratch are shared set-up data) */
int sl_contacts_copy(sl_contacts *dst, const sl_contacts *src)
{
    if (dst->cap < src->n) {
        sl_contact *c = realloc(dst->c, (src->n ? src->n : 1) * sizeof(sl_contact));
        if (!c) return -1;
        dst->c = c;
        dst->cap = src->n;
    }
    if (src->n) memcpy(dst->c, src->c, src->n * sizeof(sl_contact));
    dst->n = src->n;
    return 0;
}

void sl_contacts_pack(const sl_contacts *C, double *out)
{
    for (size_t k = 0; k < C->n; k++) {
        double *o = out + SL_CONTACT_PACKED * k;
        o[0] = C->c[k].i;
        o[1] = C->c[k].j;
        memcpy(o + 2, C->c[k].xi, 3 * sizeof(double));
    }
}

int sl_contacts_unpack(sl_contacts *C, const double *in, size_t n)
{
    sl_contact *c = realloc(C->c, (n ? n : 1) * sizeof(sl_contact));
    if (!c) return -1;
    C->c = c;
    C->cap = n;
    C->n = n;
    for (size_t k = 0; k < n; k++) {
        const double *o = in + SL_CONTACT_PACKED * k;
        memset(&c[k], 0, sizeof c[k]);
        c[k].i = (int)o[0];
        c[k].j = (int)o[1];
        memcpy(c[k].xi, o + 2, 3 * sizeof(double));
    }
    return 0;
}
