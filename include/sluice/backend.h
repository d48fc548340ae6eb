/* backend.h: what the time loop asks of a backend (C loops, OpenCL or CUDA), one call per stage.
 * A backend owns the particle buffers in working precision (structure of arrays), runs the
 * kernel bodies of kernels/ on them and knows nothing about which physics they contain.
 * Promise: for the same model and input, every backend produces the same bytes. */
#ifndef SLUICE_BACKEND_H
#define SLUICE_BACKEND_H
#include <stddef.h>
#include <stdint.h>
#include "sluice/model.h"
#include "sluice/particles.h"

/* working-precision fields a backend holds; 3D-only fields are absent in 2D */
typedef enum {
    SL_F_X, SL_F_Y, SL_F_Z, SL_F_VX, SL_F_VY, SL_F_VZ, SL_F_RHO,     /* state */
    SL_F_VX0, SL_F_VY0, SL_F_VZ0, SL_F_RHO0,                         /* saved / previous step */
    SL_F_CX, SL_F_CY, SL_F_CZ,                                       /* position compensation */
    SL_F_GOX, SL_F_GOY, SL_F_GOZ,                                    /* mDBC ghost offset (walls) */
    SL_F_P, SL_F_AX, SL_F_AY, SL_F_AZ, SL_F_DRHO, SL_F_DTP,          /* derived each stage */
    SL_F_MU, SL_F_GDOT,                                              /* rheology: mu_eff, shear rate */
    SL_F_WVX, SL_F_WVY, SL_F_WVZ,                                    /* mDBC: wall no-slip velocity */
    SL_F_GCX, SL_F_GCY, SL_F_GCZ,                                    /* shifting: grad C, shift */
    SL_F_SDRHO,                                                      /* shifting: density change */
    SL_F_KC,                                                         /* kernel_correction: pair: laminar factor */
    SL_F_COUNT
} sl_field;
#define SL_F_SORTED_COUNT 17   /* fields SL_F_X .. SL_F_GOZ move with their particle on a sort */

typedef enum { SL_U_ID, SL_U_KIND, SL_U_COUNT } sl_ufield;

/* particles per work-item of every chunked reduction (kernels/reduce.h), on every backend: a
 * sum's bytes depend on it */
#define SL_CHUNK 256u

typedef struct sl_health {
    long first_bad;           /* index (sorted order) of the first bad particle, -1 if none */
    int code;                 /* SL_HEALTH_* of kernels/params.h */
    double max_rho_dev;       /* max |rho/rho0 - 1| over fluid */
} sl_health;

typedef struct sl_backend sl_backend;

typedef struct sl_backend_ops {
    /* ids must be unique (0..n-1 from the generators): the sort order (cell, id) is then a
     * function of the positions alone, identical on every backend */
    int  (*upload)(sl_backend *b, const sl_particles *pt, char *err, size_t errlen);
    int  (*download)(sl_backend *b, sl_particles *pt, char *err, size_t errlen);
    /* raw working-precision access, for tests: n elements of 4 or 8 bytes */
    int  (*read_field)(sl_backend *b, sl_field f, void *dst, char *err, size_t errlen);
    int  (*write_field)(sl_backend *b, sl_field f, const void *src, char *err, size_t errlen);
    int  (*read_ufield)(sl_backend *b, sl_ufield f, uint32_t *dst, char *err, size_t errlen);
    /* restart: the integer fields back in, in the same (sorted) order as the real ones */
    int  (*write_ufield)(sl_backend *b, sl_ufield f, const uint32_t *src, char *err, size_t errlen);
    /* stages */
    int  (*sort)(sl_backend *b, char *err, size_t errlen);       /* keys, sort, reorder, cells */
    int  (*walls)(sl_backend *b, char *err, size_t errlen);      /* mDBC: wall rho and velocity */
    int  (*eos)(sl_backend *b, char *err, size_t errlen);        /* p from rho */
    int  (*rheology)(sl_backend *b, char *err, size_t errlen);   /* shear rate, mu_eff */
    int  (*forces)(sl_backend *b, char *err, size_t errlen);     /* ax.., drho, dtp */
    int  (*min_dtp)(sl_backend *b, double *dt, char *err, size_t errlen);
    int  (*sym_predict)(sl_backend *b, double dt, char *err, size_t errlen);
    int  (*sym_correct)(sl_backend *b, double dt, char *err, size_t errlen);
    int  (*verlet)(sl_backend *b, double dt, int euler, char *err, size_t errlen);
    int  (*health)(sl_backend *b, sl_health *h, char *err, size_t errlen);
    /* copy the state fields aside / write them back (last good state on a failure) */
    int  (*backup)(sl_backend *b, char *err, size_t errlen);
    int  (*restore)(sl_backend *b, char *err, size_t errlen);
    int  (*count_neighbours)(sl_backend *b, uint32_t *count, uint32_t *idsum, uint32_t *idsq,
                             char *err, size_t errlen);
    int  (*finish)(sl_backend *b, char *err, size_t errlen);     /* wait for queued work */
    void (*destroy)(sl_backend *b);
    /* Rigid bodies (sluice/bodies.h, kernels/bodies.h), called only when model.nbodies > 0.
     * bodies_upload: the body table once (first: nbodies + 1 offsets; r0: 3 per body particle,
     * body frame, id order). body_place: the SL_BODY_STATE doubles per body in, the body
     * particles placed. body_sums: SL_BODY_SUMS doubles per body out (fluid force and torque of
     * the last forces stage, summed with the rotation of the last body_place). */
    int  (*bodies_upload)(sl_backend *b, const uint32_t *first, const double *r0, char *err,
                          size_t errlen);
    int  (*body_place)(sl_backend *b, const double *state, char *err, size_t errlen);
    int  (*body_sums)(sl_backend *b, double *sums, char *err, size_t errlen);
    /* The Verlet list (model.verlet_list, kernels/cells.h; src/sim.c decides when to build).
     * list_drift: the largest squared displacement [m^2] of a particle since the last list_build
     * (NaN where a position is NaN), or +inf where no list holds (none built since the last sort,
     * upload, id/kind write or restore; a position written with write_field is a displacement
     * like any other, which the next list_drift measures). list_build: right after sort (before anything moves the
     * particles), every particle's list and reference position; the stride grows until the
     * longest list fits. With a Verlet list the pair passes (walls, rheology, forces,
     * count_neighbours) fail until a list is built. */
    int  (*list_drift)(sl_backend *b, double *d2, char *err, size_t errlen);
    int  (*list_build)(sl_backend *b, char *err, size_t errlen);
    /* the list's reference positions along axis a (n working-precision values), for a
     * checkpoint; *valid = 0 (and nothing copied) where no list holds */
    int  (*list_reference)(sl_backend *b, int a, void *dst, int *valid, char *err, size_t errlen);
    /* Particle shifting (model.shifting, kernels/shifting.h; src/sim.c decides when). Both
     * pair passes use the neighbour search of the last rates (the cells of the last sort, or the
     * Verlet list). shift_prepare: grad C of every fluid particle at the current positions, its
     * shift -A h |v| dt grad C with the current velocity, and every particle's density change
     * from the shifts. shift_apply: the fluid particles take their shifts, and the particles
     * their density changes. */
    int  (*shift_prepare)(sl_backend *b, double dt, char *err, size_t errlen);
    int  (*shift_apply)(sl_backend *b, char *err, size_t errlen);
    /* The flow-rate drive (src/drive.c). fluid_sum: the sum of field f (a velocity) over the
     * fluid particles, chunk sums in working precision in index order added in chunk order in
     * double (the same bits on every backend). set_body_force: the body force of the next
     * stages [m/s^2], rounded to working precision as the model's is. */
    int  (*fluid_sum)(sl_backend *b, sl_field f, double *sum, char *err, size_t errlen);
    int  (*set_body_force)(sl_backend *b, const double force[3], char *err, size_t errlen);
} sl_backend_ops;

struct sl_backend {
    const sl_backend_ops *ops;
    char name[32];            /* "c", "opencl" or "cuda" */
    char device[256];         /* device description for logs */
    sl_model model;
    size_t real_size;         /* 4 or 8 */
    void *impl;
};

typedef struct sl_backend_request {
    int kind;                 /* SL_BACKEND_* of scene.h */
    int platform, device;     /* -1: first available */
} sl_backend_request;

/* the C backend always exists; OpenCL and CUDA when built with them */
int sl_backend_create(const sl_backend_request *req, const sl_model *m, sl_backend **out,
                      char *err, size_t errlen);
int sl_backend_c_create(const sl_model *m, sl_backend **out, char *err, size_t errlen);
int sl_backend_opencl_create(const sl_model *m, int platform, int device, sl_backend **out,
                             char *err, size_t errlen);
int sl_backend_cuda_create(const sl_model *m, int device, sl_backend **out, char *err,
                           size_t errlen);
/* prints OpenCL platforms and devices; returns the number of devices */
int sl_opencl_list_devices(void);
/* number of OpenCL devices on all platforms; when 0, why says why (no platform, no device) */
int sl_opencl_device_count(char *why, size_t whylen);
/* prints the CUDA devices (or why there is none); returns their number */
int sl_cuda_list_devices(void);
/* number of CUDA devices; when 0, why says why (no driver, no device) */
int sl_cuda_device_count(char *why, size_t whylen);
int sl_field_present(const sl_model *m, sl_field f);
int sl_openmp_threads(void);
/* the host side of every min reduction over chunk results: NaN-sticky, in chunk order */
double sl_combine_min(const double *v, size_t n);
/* the largest of chunk maxima; NaN if any is NaN */
double sl_combine_max(const double *v, size_t n);
/* the sum of chunk sums, in chunk order */
double sl_combine_sum(const double *v, size_t n);
/* the Verlet list's stride for a longest list of `need` entries: `stride` while it fits, else
 * need plus an eighth plus 8 (so that a slowly growing list is not rebuilt at every build) */
size_t sl_vlist_grow(size_t need, size_t stride);
const char *sl_host_cpu_name(void);
const char *sl_field_name(sl_field f);

#endif
