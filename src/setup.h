/* setup.h: from a validated scene to the numerical model and the initial particles. */
#ifndef SLUICE_SETUP_H
#define SLUICE_SETUP_H
#include <stddef.h>
#include "sluice/model.h"
#include "sluice/particles.h"
#include "sluice/scene.h"

/* Size limits, checked before anything is allocated: at most 2^31-1 particles (particle ids are
 * uint32 and the kernels index with int), at most 1e9 cells in the neighbour grid, no piece
 * longer than 2^31-1 dp along an axis, and the estimated memory (host arrays and one backend's
 * buffers) within the physical memory. */
#define SL_SETUP_MAX_PARTICLES 2147483647.0
#define SL_SETUP_MAX_CELLS 1.0e9

/* upper bound of the particles sl_setup_build generates for the scene, computed in floating
 * point from the lattice counts (inf or NaN for absurd inputs, never undefined behaviour) */
double sl_setup_estimate(const sl_scene *sc);
/* 0 when the scene fits the limits above with ram_bytes of memory (0: no memory check); else
 * -1 and a message naming the scene keys, the estimate and the limit. *count (may be NULL)
 * receives the estimate. */
int sl_setup_check_size(const sl_scene *sc, double ram_bytes, double *count, char *err,
                        size_t errlen);
/* physical memory of this machine in bytes (0 when unknown) */
double sl_setup_physical_memory(void);

/* Fills m and pt (pt is initialised here) after sl_setup_check_size with this machine's
 * physical memory. Fluid starts at rest; with gravity the fluid and the walls start at the
 * hydrostatic Tait density below the highest fluid surface. */
int sl_setup_build(const sl_scene *sc, sl_model *m, sl_particles *pt, char *err, size_t errlen);
/* time-step ceiling that does not depend on the flow: C h^2 / nu for laminar viscosity */
double sl_setup_viscous_dt(const sl_model *m);

#endif
