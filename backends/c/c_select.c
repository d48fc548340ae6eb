/* c_select.c: precision dispatch for the C backend, the model's -D flags, and the choice of
 * backend for a run. */
#include <stdio.h>
#include <string.h>
#include <math.h>
#include "sluice/backend.h"
#include "sluice/scene.h"
#include "params.h"
#ifdef _OPENMP
#include <omp.h>
#endif

int sl_backend_c_create_f32(const sl_model *m, sl_backend **out, char *err, size_t errlen);
int sl_backend_c_create_f64(const sl_model *m, sl_backend **out, char *err, size_t errlen);

int sl_openmp_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

/* the CPU model from /proc/cpuinfo (Linux), for logs and bench rows */
const char *sl_host_cpu_name(void)
{
    static char name[128];
    if (name[0]) return name;
    snprintf(name, sizeof(name), "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f) return name;
    char line[256];
    while (fgets(line, sizeof(line), f)) {
        char *colon = strchr(line, ':');
        if (strncmp(line, "model name", 10) == 0 && colon) {
            snprintf(name, sizeof(name), "%s", colon + 2);
            name[strcspn(name, "\n")] = 0;
            break;
        }
    }
    fclose(f);
    return name;
}

int sl_backend_c_create(const sl_model *m, sl_backend **out, char *err, size_t errlen)
{
    return m->float64 ? sl_backend_c_create_f64(m, out, err, errlen)
                      : sl_backend_c_create_f32(m, out, err, errlen);
}

double sl_combine_min(const double *v, size_t n)
{
    double m = n ? v[0] : INFINITY;
    for (size_t i = 1; i < n; i++)
        if (m == m && !(v[i] >= m)) m = v[i];
    return m;
}

double sl_combine_max(const double *v, size_t n)
{
    double m = n ? v[0] : -INFINITY;
    for (size_t i = 1; i < n; i++)
        if (m == m && !(v[i] <= m)) m = v[i];
    return m;
}

double sl_combine_sum(const double *v, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++) s += v[i];
    return s;
}

size_t sl_vlist_grow(size_t need, size_t stride)
{
    return need <= stride ? stride : need + need / 8 + 8;
}

size_t sl_params_fill(const sl_model *m, void *blob)
{
    return m->float64 ? sl_params_fill_f64(m, blob) : sl_params_fill_f32(m, blob);
}

void sl_model_defines(const sl_model *m, char *buf, size_t len)
{
    snprintf(buf, len,
             "-DSL_CFG_dim=%d -DSL_CFG_kernel_kind=%d -DSL_CFG_visc=%d -DSL_CFG_use_delta=%d "
             "-DSL_CFG_hydrostatic=%d -DSL_CFG_periodic_x=%d -DSL_CFG_periodic_y=%d "
             "-DSL_CFG_periodic_z=%d -DSL_CFG_rheology=%d -DSL_CFG_walls=%d -DSL_CFG_kernel_corr=%d "
             "-DSL_CFG_bodies=%d -DSL_CFG_cell_reach=%d -DSL_CFG_verlet_list=%d%s",
             m->dim, m->kernel, m->visc, m->use_delta, m->hydrostatic, m->periodic[0],
             m->periodic[1], m->periodic[2], m->rheology, m->walls, m->kernel_corr,
             m->nbodies > 0, sl_model_cell_reach(m), m->verlet_list != 0,
             m->float64 ? " -DSL_DOUBLE" : "");
}

int sl_model_cell_reach(const sl_model *m)
{
    return m->cell_reach == 2 ? 2 : 1;
}

/* neighbour-list entries per particle: 1.25 x the neighbours of the initial lattice, plus 8
 * (the HB pipe and channel reach 83 of 100 and 20 of 35; a denser neighbourhood takes the cell
 * loop) */
/* lattice points within radius r of a lattice point, with a 25 % margin (a compressed or
 * disordered liquid holds more) */
static size_t entries_within(const sl_model *m, double r)
{
    const double pi = 3.14159265358979323846;
    double dp = pow(m->mass / m->rho0, 1.0 / m->dim), q = r / dp;
    double lattice = m->dim == 3 ? 4.0 / 3.0 * pi * q * q * q : pi * q * q;
    return (size_t)ceil(1.25 * lattice) + 8;
}

size_t sl_model_nlist_stride(const sl_model *m) { return entries_within(m, m->support); }

size_t sl_model_vlist_stride(const sl_model *m)
{
    if (!m->verlet_list) return 0;
    return m->list_stride ? m->list_stride : entries_within(m, m->support + m->list_skin);
}

size_t sl_model_vlist_bytes_per_particle(const sl_model *m)
{
    if (!m->verlet_list) return 0;
    return sl_model_vlist_stride(m) * 4 + 4 + (size_t)m->dim * (m->float64 ? 8 : 4);
}

size_t sl_model_nlist_bytes_per_particle(const sl_model *m)
{
    /* the Verlet list replaces the list of one rate evaluation (recorded by the strain-rate or
     * the laminar-factor pass) */
    if ((!m->rheology && m->kernel_corr != SL_KC_PAIR) || m->verlet_list) return 0;
    int periodic = m->periodic[0] || m->periodic[1] || m->periodic[2];
    return sl_model_nlist_stride(m) * (periodic ? 5 : 4) + 4;
}

int sl_field_present(const sl_model *m, sl_field f)
{
    if (m->dim == 2 && (f == SL_F_Z || f == SL_F_VZ || f == SL_F_VZ0 || f == SL_F_AZ ||
                        f == SL_F_CZ || f == SL_F_GOZ || f == SL_F_WVZ || f == SL_F_GCZ))
        return 0;
    if (f == SL_F_GCX || f == SL_F_GCY || f == SL_F_GCZ || f == SL_F_SDRHO) return m->shifting;
    if (f == SL_F_MU || f == SL_F_GDOT) return m->rheology;
    if (f == SL_F_KC) return m->kernel_corr == SL_KC_PAIR;
    if (f == SL_F_GOX || f == SL_F_GOY || f == SL_F_GOZ || f == SL_F_WVX || f == SL_F_WVY ||
        f == SL_F_WVZ)
        return m->walls == SL_WALLS_MDBC;
    return 1;
}

const char *sl_field_name(sl_field f)
{
    static const char *names[SL_F_COUNT] = {"x", "y", "z", "vx", "vy", "vz", "rho", "vx0", "vy0",
                                            "vz0", "rho0", "cx", "cy", "cz", "gox", "goy", "goz",
                                            "p", "ax", "ay",
                                            "az", "drho", "dtp", "mu", "gdot", "wvx", "wvy",
                                            "wvz", "gcx", "gcy", "gcz", "sdrho", "kc"};
    return (unsigned)f < SL_F_COUNT ? names[f] : "?";
}

int sl_backend_create(const sl_backend_request *req, const sl_model *m, sl_backend **out,
                      char *err, size_t errlen)
{
    if (req->kind == SL_BACKEND_C) return sl_backend_c_create(m, out, err, errlen);
    if (req->kind == SL_BACKEND_CUDA) {
#ifdef SLUICE_HAVE_CUDA
        return sl_backend_cuda_create(m, req->device, out, err, errlen);
#else
        snprintf(err, errlen, "this sluice was built without CUDA (nvcc was not found, or "
                 "SLUICE_CUDA=OFF)");
        return -1;
#endif
    }
#ifdef SLUICE_HAVE_OPENCL
    return sl_backend_opencl_create(m, req->platform, req->device, out, err, errlen);
#else
    if (req->kind == SL_BACKEND_OPENCL) {
        snprintf(err, errlen, "this sluice was built without OpenCL (SLUICE_OPENCL=OFF)");
        return -1;
    }
    return sl_backend_c_create(m, out, err, errlen);
#endif
}
