/* particles.c: growable host particle set (see include/sluice/particles.h). */
#include "sluice/particles.h"
#include <stdlib.h>
#include <string.h>

#define SL_PT_REALS(X) X(x) X(y) X(z) X(vx) X(vy) X(vz) X(rho) X(p) X(gox) X(goy) X(goz)

static int grow(sl_particles *pt, size_t cap)
{
#define GROW(f) { void *q = realloc(pt->f, cap * sizeof(*pt->f)); if (!q) return -1; pt->f = q; }
    SL_PT_REALS(GROW)
    GROW(kind) GROW(id)
#undef GROW
    pt->cap = cap;
    return 0;
}

int sl_particles_init(sl_particles *pt, int dim, size_t cap)
{
    memset(pt, 0, sizeof(*pt));
    pt->dim = dim;
    return grow(pt, cap > 0 ? cap : 16);
}

int sl_particles_push(sl_particles *pt, const double r[3], double rho, int32_t kind)
{
    if (pt->n == pt->cap && grow(pt, 2 * pt->cap) != 0) return -1;
    size_t i = pt->n++;
    pt->x[i] = r[0]; pt->y[i] = r[1]; pt->z[i] = r[2];
    pt->vx[i] = pt->vy[i] = pt->vz[i] = 0.0;
    pt->rho[i] = rho;
    pt->p[i] = 0.0;
    pt->gox[i] = pt->goy[i] = pt->goz[i] = 0.0;
    pt->kind[i] = kind;
    pt->id[i] = (uint32_t)i;
    return 0;
}

int sl_particles_resize(sl_particles *pt, size_t n)
{
    if (n > pt->cap && grow(pt, n) != 0) return -1;
    for (size_t i = pt->n; i < n; i++) {
        pt->x[i] = pt->y[i] = pt->z[i] = pt->vx[i] = pt->vy[i] = pt->vz[i] = 0.0;
        pt->rho[i] = pt->p[i] = 0.0;
        pt->gox[i] = pt->goy[i] = pt->goz[i] = 0.0;
        pt->kind[i] = 0;
        pt->id[i] = (uint32_t)i;
    }
    pt->n = n;
    return 0;
}

void sl_particles_free(sl_particles *pt)
{
#define FREE(f) free(pt->f);
    SL_PT_REALS(FREE)
    FREE(kind) FREE(id)
#undef FREE
    memset(pt, 0, sizeof(*pt));
}

size_t sl_particles_count_kind(const sl_particles *pt, int32_t kind)
{
    size_t c = 0;
    for (size_t i = 0; i < pt->n; i++) c += pt->kind[i] == kind;
    return c;
}
