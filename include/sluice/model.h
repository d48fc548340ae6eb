/* model.h: the numerical model of a run in double precision, derived once from the scene
 * (src/setup.c). Backends turn it into their working-precision parameter block
 * (kernels/params.h); the driver reads the switches to know which modules are on. */
#ifndef SLUICE_MODEL_H
#define SLUICE_MODEL_H
#include <stddef.h>

typedef struct sl_model {
    int dim, kernel, visc, use_delta, hydrostatic, float64;
    int rheology, walls;      /* HBP viscosity on; SL_WALLS_DBC | SL_WALLS_MDBC */
    int kernel_corr;          /* SL_KC_*: renormalised laminar viscosity (numerics.kernel_correction) */
    int periodic[3];
    int ncell[3];
    int cell_reach;           /* cells of edge >= (support + list_skin) / cell_reach, stencil
                               * +-cell_reach cells (1 or 2; 0 in a hand-made model means 1) */
    int verlet_list;          /* numerics.neighbour_list: verlet (kernels/cells.h) */
    double list_skin;         /* its skin [m] (0 without the list) */
    size_t list_stride;       /* its entries per particle (0: sl_model_vlist_stride) */
    size_t n;                 /* particles */
    int nbodies;              /* rigid bodies (sluice/bodies.h) */
    size_t body_id0, nbody_particles;  /* body particles: ids body_id0 .. body_id0 + count - 1 */
    double h, support, kernel_norm, eta2;
    double lo[3], len[3], cell_size[3];
    double rho0, c0, tait_b, mass, nu0, alpha, delta;
    double gravity[3], body_force[3];
    double rho_tol;
    double hbp_k, hbp_n, hbp_tau_y, hbp_m, hbp_mu_max; /* rheology (scene.h sl_rheology) */
    double mdbc_det_min;      /* mDBC: smallest |det A| for first-order extrapolation */
    int shifting;             /* particle shifting on (numerics.shifting > 0, kernels/shifting.h) */
    double shift_coef, shift_free_surface;   /* its A and its free-surface div r threshold */
    double cfl, viscous_dt_coef;   /* time step: dt = min(cfl * min_a dt_a, C h^2 / nu) */
} sl_model;

/* Fills the working-precision sl_params of kernels/params.h (float or double by
 * m->float64) into blob; returns its size in bytes. Compiled once per precision. */
size_t sl_params_fill_f32(const sl_model *m, void *blob);
size_t sl_params_fill_f64(const sl_model *m, void *blob);
size_t sl_params_fill(const sl_model *m, void *blob);
/* -D flags that specialise the OpenCL programs to this model (and the same switches the C
 * backend reads at run time) */
void sl_model_defines(const sl_model *m, char *buf, size_t len);
/* the stencil reach the kernels use: 2 for cells of h, else 1 (cells of 2h) */
int sl_model_cell_reach(const sl_model *m);
/* The C backend's stored neighbour list (kernels/cells.h; with rheology only): entries per
 * particle, and its bytes per particle (index, periodic image, count) */
size_t sl_model_nlist_stride(const sl_model *m);
size_t sl_model_nlist_bytes_per_particle(const sl_model *m);
/* The Verlet list (numerics.neighbour_list: verlet): the entries per particle it starts with
 * (backends grow it when a particle has more) and its bytes per particle at that stride (index
 * entries, count, reference position) */
size_t sl_model_vlist_stride(const sl_model *m);
size_t sl_model_vlist_bytes_per_particle(const sl_model *m);

#endif
