/* setup.c: geometry generators (box tanks, fluid blocks, 2D channels) on a lattice of spacing dp,
 * and the derived model constants. Particles sit at lo + (i + 1/2) dp, so that a wall's inner
 * face lies half a spacing from its first layer (the DBC interface of thesis 3.4.1). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "setup.h"
#include "params.h"
#include "sph_kernel.h"

static long lattice_count(double len, double dp)
{
    double q = len / dp;
    double r = floor(q + 0.5);
    return fabs(q - r) < 1e-6 * (q > 1.0 ? q : 1.0) ? (long)r : (long)floor(q);
}

static void derive_model(const sl_scene *sc, sl_model *m)
{
    memset(m, 0, sizeof(*m));
    m->dim = sc->dim;
    m->kernel = sc->kernel;
    m->visc = sc->visc;
    m->float64 = sc->float64;
    m->h = sc->h_over_dp * sc->dp;
    m->support = 2.0 * m->h;
    m->kernel_norm = sl_kernel_norm_host(sc->kernel, sc->dim, m->h);
    m->eta2 = 0.01 * m->h * m->h;
    for (int a = 0; a < 3; a++) {
        m->periodic[a] = a < sc->dim ? sc->periodic[a] : 0;
        m->lo[a] = a < sc->dim ? sc->domain_lo[a] : 0.0;
        m->len[a] = a < sc->dim ? sc->domain_hi[a] - sc->domain_lo[a] : 1.0;
        long nc = a < sc->dim ? (long)floor(m->len[a] / m->support) : 1;
        m->ncell[a] = (int)(nc < 1 ? 1 : nc);
        m->cell_size[a] = m->len[a] / m->ncell[a];
        m->gravity[a] = sc->gravity[a];
        m->body_force[a] = sc->body_force[a];
    }
    m->rho0 = sc->rho0;
    m->c0 = sc->c0;
    m->tait_b = sc->c0 * sc->c0 * sc->rho0 / 7.0;
    m->mass = sc->rho0 * pow(sc->dp, sc->dim);
    m->nu0 = sc->nu;
    m->alpha = sc->alpha;
    m->delta = sc->delta;
    m->use_delta = sc->delta > 0.0;
    double g2 = m->gravity[0] * m->gravity[0] + m->gravity[1] * m->gravity[1] +
                m->gravity[2] * m->gravity[2];
    m->hydrostatic = m->use_delta && g2 > 0.0;
    m->rho_tol = sc->rho_tol;
    m->cfl = sc->cfl;
    m->viscous_dt_coef = sc->viscous_dt_coef;
}

double sl_setup_viscous_dt(const sl_model *m)
{
    if (m->visc != SL_VISC_LAMINAR || m->nu0 <= 0.0) return INFINITY;
    return m->viscous_dt_coef * m->h * m->h / m->nu0;
}

static int inside(const double r[3], const double lo[3], const double hi[3], int dim)
{
    for (int a = 0; a < dim; a++)
        if (r[a] < lo[a] || r[a] > hi[a]) return 0;
    return 1;
}

/* every lattice point of [lo, hi] (spacing dp, offset dp/2) that keep() accepts */
typedef int (*keep_fn)(const double r[3], const sl_piece *p, int dim);

static int fill_lattice(sl_particles *pt, const double lo[3], const double hi[3], double dp,
                        int dim, const sl_piece *p, keep_fn keep, int32_t kind)
{
    long n[3] = {1, 1, 1};
    for (int a = 0; a < dim; a++) n[a] = lattice_count(hi[a] - lo[a], dp);
    for (long k = 0; k < n[2]; k++)
        for (long j = 0; j < n[1]; j++)
            for (long i = 0; i < n[0]; i++) {
                double r[3] = {lo[0] + (i + 0.5) * dp, lo[1] + (j + 0.5) * dp,
                               dim == 3 ? lo[2] + (k + 0.5) * dp : 0.0};
                if (keep && !keep(r, p, dim)) continue;
                if (sl_particles_push(pt, r, 0.0, kind) != 0) return -1;
            }
    return 0;
}

static int outside_interior(const double r[3], const sl_piece *p, int dim)
{
    return !inside(r, p->lo, p->hi, dim);
}

static int add_box(sl_particles *pt, const sl_piece *p, double dp, int dim)
{
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int a = 0; a < dim; a++) {
        lo[a] = p->lo[a] - p->layers * dp;
        hi[a] = p->hi[a] + p->layers * dp;
    }
    if (p->open_top) hi[dim - 1] = p->hi[dim - 1];
    return fill_lattice(pt, lo, hi, dp, dim, p, outside_interior, SL_KIND_BOUNDARY);
}

static int add_channel(sl_particles *pt, const sl_piece *p, double dp)
{
    double lo[3] = {p->lo[0], p->lo[1] - p->layers * dp, 0};
    double hi[3] = {p->hi[0], p->lo[1], 0};
    if (fill_lattice(pt, lo, hi, dp, 2, p, NULL, SL_KIND_BOUNDARY) != 0) return -1;
    lo[1] = p->hi[1];
    hi[1] = p->hi[1] + p->layers * dp;
    if (fill_lattice(pt, lo, hi, dp, 2, p, NULL, SL_KIND_BOUNDARY) != 0) return -1;
    if (!p->fill) return 0;
    lo[1] = p->lo[1];
    hi[1] = p->hi[1];
    return fill_lattice(pt, lo, hi, dp, 2, p, NULL, SL_KIND_FLUID);
}

/* hydrostatic Tait density under the highest fluid surface along gravity */
static void hydrostatic_density(const sl_model *m, sl_particles *pt, double dp)
{
    double g = sqrt(m->gravity[0] * m->gravity[0] + m->gravity[1] * m->gravity[1] +
                    m->gravity[2] * m->gravity[2]);
    for (size_t i = 0; i < pt->n; i++) pt->rho[i] = m->rho0;
    if (g == 0.0) return;
    double up[3] = {-m->gravity[0] / g, -m->gravity[1] / g, -m->gravity[2] / g};
    double surface = -INFINITY;
    for (size_t i = 0; i < pt->n; i++) {
        if (pt->kind[i] != SL_KIND_FLUID) continue;
        double level = pt->x[i] * up[0] + pt->y[i] * up[1] + pt->z[i] * up[2];
        if (level > surface) surface = level;
    }
    if (surface == -INFINITY) return;
    surface += 0.5 * dp;
    for (size_t i = 0; i < pt->n; i++) {
        double depth = surface - (pt->x[i] * up[0] + pt->y[i] * up[1] + pt->z[i] * up[2]);
        if (depth > 0.0) pt->rho[i] = m->rho0 * pow(1.0 + m->rho0 * g * depth / m->tait_b, 1.0 / 7.0);
    }
}

int sl_setup_build(const sl_scene *sc, sl_model *m, sl_particles *pt, char *err, size_t errlen)
{
    derive_model(sc, m);
    for (int a = 0; a < sc->dim; a++)
        if (m->periodic[a] && m->ncell[a] < 3) {
            snprintf(err, errlen, "%s: domain: periodic axis %c holds %d cells of 2h, needs 3",
                     sc->path, "xyz"[a], m->ncell[a]);
            return -1;
        }
    if (sl_particles_init(pt, sc->dim, 1024) != 0) goto oom;
    for (int k = 0; k < sc->n_pieces; k++) {
        const sl_piece *p = &sc->pieces[k];
        int rc = 0;
        if (p->kind == SL_PIECE_BOX) rc = add_box(pt, p, sc->dp, sc->dim);
        else if (p->kind == SL_PIECE_FLUID_BLOCK)
            rc = fill_lattice(pt, p->lo, p->hi, sc->dp, sc->dim, p, NULL, SL_KIND_FLUID);
        else rc = add_channel(pt, p, sc->dp);
        if (rc != 0) goto oom;
    }
    if (pt->n == 0 || pt->n > 0x7fffffffu) {
        snprintf(err, errlen, "%s: geometry: the scene generates %zu particles", sc->path, pt->n);
        sl_particles_free(pt);
        return -1;
    }
    hydrostatic_density(m, pt, sc->dp);
    m->n = pt->n;
    return 0;
oom:
    snprintf(err, errlen, "%s: geometry: out of memory generating particles", sc->path);
    sl_particles_free(pt);
    return -1;
}
