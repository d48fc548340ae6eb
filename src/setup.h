/* setup.h: from a validated scene to the numerical model and the initial particles. */
#ifndef SLUICE_SETUP_H
#define SLUICE_SETUP_H
#include <stddef.h>
#include "sluice/model.h"
#include "sluice/particles.h"
#include "sluice/scene.h"

/* Fills m and pt (pt is initialised here). Fluid starts at rest; with gravity the fluid and the
 * walls start at the hydrostatic Tait density below the highest fluid surface. */
int sl_setup_build(const sl_scene *sc, sl_model *m, sl_particles *pt, char *err, size_t errlen);
/* time-step ceiling that does not depend on the flow: C h^2 / nu for laminar viscosity */
double sl_setup_viscous_dt(const sl_model *m);

#endif
