/* particles.h: the host-side particle set, in double precision, structure of arrays.
 * Used to build the initial state, to read results back from a backend, and for output and
 * analysis. The hot loops never see it: backends keep their own working-precision buffers. */
#ifndef SLUICE_PARTICLES_H
#define SLUICE_PARTICLES_H
#include <stddef.h>
#include <stdint.h>

typedef struct sl_particles {
    size_t n, cap;
    int dim;
    double *x, *y, *z;      /* position [m] (z unused in 2D, still allocated) */
    double *vx, *vy, *vz;   /* velocity [m/s] */
    double *rho;            /* density [kg/m^3] */
    double *p;              /* pressure [Pa] */
    double *gox, *goy, *goz;/* walls: offset to the mDBC ghost node [m] (0 for fluid) */
    int32_t *kind;          /* SL_KIND_FLUID, SL_KIND_BOUNDARY */
    uint32_t *id;           /* persistent id 0..n-1 */
} sl_particles;

int  sl_particles_init(sl_particles *pt, int dim, size_t cap);
int  sl_particles_push(sl_particles *pt, const double r[3], double rho, int32_t kind);
/* sets n, growing the arrays if needed (new entries are zero) */
int  sl_particles_resize(sl_particles *pt, size_t n);
void sl_particles_free(sl_particles *pt);
size_t sl_particles_count_kind(const sl_particles *pt, int32_t kind);

#endif
