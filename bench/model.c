/* model.c: per-stage bytes and FLOPs (model.h), counted from the kernel bodies. */
#include <math.h>
#include "model.h"
#include "sluice/backend.h"
#include "params.h"

static const double U32 = 4.0;

/* sorted fields present in this model (they move with their particle on a sort) */
static int sorted_fields(const sl_model *m)
{
    int k = 0;
    for (int f = 0; f < SL_F_SORTED_COUNT; f++) k += sl_field_present(m, (sl_field)f);
    return k;
}

static double cells_per_particle(const sl_model *m)
{
    return (double)m->ncell[0] * m->ncell[1] * m->ncell[2] / (double)m->n;
}

/* what a pass reads to find its candidates: the cell tables, or a Verlet list's entries and
 * count */
static double search_bytes(const sl_model *m, double candidates)
{
    return m->verlet_list ? (candidates + 1.0) * U32 : 2.0 * U32 * cells_per_particle(m);
}

/* keys from positions and id, the permutation, the gather of every sorted field and of id and
 * kind (read perm, read source, write destination), and the two cell tables */
static sl_stage_cost sort_cost(const sl_model *m, double R)
{
    double keys = m->dim * R + U32 + U32;
    double gather = sorted_fields(m) * (2.0 * R + U32) + 2.0 * (3.0 * U32);
    sl_stage_cost c = {keys + gather + 2.0 * U32 * cells_per_particle(m), 10.0};
    return c;
}

/* the distance test of one pair candidate: image shift, dx, r^2, test */
static double candidate_flops(int d)
{
    return 2.0 * d + (2.0 * d - 1.0) + 1.0;
}

/* the build of a Verlet list after the sort: the cell search over the stencil's candidates,
 * each entry written, the count and the reference position */
static sl_stage_cost list_build_cost(const sl_model *m, double R, double stencil, double entries)
{
    sl_stage_cost c = {m->dim * R + 2.0 * U32 * cells_per_particle(m) + U32 +
                           (entries + 1.0) * U32 + m->dim * R,
                       10.0 + stencil * candidate_flops(m->dim)};
    return c;
}

/* the neighbour search of count_neighbours (kernels/cells.h): positions and cell tables in, three
 * counters out; per hit one count and two checksum updates */
static sl_stage_cost search_cost(const sl_model *m, double R, double neighbours,
                                 double candidates)
{
    sl_stage_cost c = {m->dim * R + search_bytes(m, candidates) + 3.0 * U32,
                       10.0 + candidates * candidate_flops(m->dim) + neighbours * 4.0};
    return c;
}

/* kernels/bodies.h per body particle, spread over all n: the sums read the position and the
 * acceleration (r x f, 6 sums); the placement reads the body-frame offset and writes position
 * and velocity (rotation, omega x r). The per-body host work is not counted. */
static sl_stage_cost bodies_cost(const sl_model *m, double R)
{
    double share = m->n ? (double)m->nbody_particles / (double)m->n : 0.0;
    int d = m->dim;
    sl_stage_cost c = {share * ((2.0 * d + 3.0 * d) * R + 3.0 * d * R + 2.0 * U32),
                       share * (2.0 * 6.0 + 15.0 + 12.0 + 2.0 * d)};
    return c;
}

/* the fluid interaction of one particle (kernels/fluid.h) and the EOS before it */
static sl_stage_cost interaction_cost(const sl_model *m, double R, double neighbours,
                                      double candidates)
{
    int d = m->dim;
    double own = (2.0 * d + 2.0) * R + U32;          /* x, v, rho, p, kind */
    double written = (d + 2.0) * R;                   /* a, drho, dtp */
    double eos = 2.0 * R;                             /* rho in, p out */
    double bytes = own + written + eos + search_bytes(m, candidates);
    if (m->rheology) bytes += R + (2.0 * d + 2.0) * R + U32 + 2.0 * R;   /* strain-rate pass */
    if (m->walls == SL_WALLS_MDBC) bytes += (2.0 * d + 1.0) * R + d * R + (d + 1.0) * R;
    /* the laminar-factor pass: x, rho, kind in, the factor out; the force pass reads it */
    const int pair_pass = m->visc == SL_VISC_LAMINAR && m->kernel_corr == SL_KC_PAIR;
    if (pair_pass) bytes += (d + 1.0) * R + U32 + R + R + search_bytes(m, candidates);

    double per_candidate = candidate_flops(d);
    double per_pair = 2.0 + 7.0                  /* q, kernel gradient */
                      + d + (2.0 * d - 1.0)       /* dv, v.r */
                      + 1.0 + 2.0 + 3.0 + 2.0     /* 1/rho_b, 1/(r^2+eta^2), mu, |mu| max */
                      + 3.0                       /* continuity */
                      + 3.0 + 2.0 * d + 1.0;      /* pressure coefficient, acceleration */
    if (m->use_delta) per_pair += 1.0 + 7.0;                    /* diffusion */
    if (m->hydrostatic) per_pair += 2.0 * d + 2.0 + 10.0;       /* hydrostatic part, series */
    if (m->visc == SL_VISC_ARTIFICIAL) per_pair += 0.5 * 14.0;  /* approaching pairs only */
    else per_pair += 8.0 + 2.0 * d + (m->kernel_corr == SL_KC_PARTICLE ? 6.0 : 0.0);
    /* the pair form: the moment in the factor pass (q, kernel, 7 more), the mean in the force pass */
    if (pair_pass) per_pair += 9.0 + 7.0 + 3.0;
    if (pair_pass) per_candidate *= 2.0;                        /* its own search */
    if (m->kernel == SL_KERNEL_CUBIC) per_pair += 1.0;          /* the division by q */
    double per_particle = 30.0;                                 /* cell, sound speed, dt limits */
    if (m->rheology) {                                          /* strain-rate pass */
        per_pair += 6.0 + 4.0 * d * d;
        per_particle += 60.0;
    }
    sl_stage_cost c = {bytes, per_particle + candidates * per_candidate + neighbours * per_pair};
    return c;
}

/* Verlet, or symplectic predictor + corrector (kernels/integrate.h), fluid particles */
static sl_stage_cost integration_cost(const sl_model *m, double R, int verlet)
{
    int d = m->dim;
    sl_stage_cost c;
    if (verlet) {
        c.bytes = U32 + (5.0 * d + 3.0) * R + (4.0 * d + 2.0) * R;
        c.flops = 6.0 * d + 4.0 + 4.0 * d;
    } else {
        c.bytes = U32 + (4.0 * d + 2.0) * R + (4.0 * d + 2.0) * R      /* predictor */
                  + U32 + (4.0 * d + 3.0) * R + (3.0 * d + 1.0) * R;   /* corrector */
        c.flops = (3.0 * d + 2.0 + 4.0 * d) + (3.0 * d + 6.0 + 4.0 * d);
    }
    return c;
}

/* mean particles in the (2 reach + 1)^dim stencil of cells, from the cell volume and the
 * support's */
static double stencil_candidates(const sl_model *m, double neighbours)
{
    const double pi = 3.14159265358979323846;
    double stencil = 1.0, support = m->support, width = 2.0 * sl_model_cell_reach(m) + 1.0;
    for (int a = 0; a < m->dim; a++) stencil *= width * m->cell_size[a];
    double ball = m->dim == 2 ? pi * support * support : 4.0 / 3.0 * pi * pow(support, 3.0);
    return (neighbours + 1.0) * stencil / ball;
}

/* mean entries of a Verlet list: the particles within 2h + skin */
static double list_entries(const sl_model *m, double neighbours)
{
    return (neighbours + 1.0) * pow((m->support + m->list_skin) / m->support, m->dim) - 1.0;
}

/* particle shifting (kernels/shifting.h), once per step: the grad C pass (x, rho, kind in; grad
 * C out), the shift (v in, grad C in and out), the density pass (x, kind, shift in; drho out)
 * and the application (kind, x, rho, shift, drho, compensation) */
static sl_stage_cost shifting_cost(const sl_model *m, double R, double neighbours,
                                   double candidates)
{
    int d = m->dim;
    double scan = 2.0 * search_bytes(m, candidates);
    double bytes = scan + (d + 1.0) * R + U32 + d * R          /* grad C */
                   + U32 + d * R + 2.0 * d * R                  /* shift */
                   + d * R + U32 + d * R + R                    /* density change */
                   + U32 + 2.0 * (d + 1.0) * R + (d + 1.0) * R + 2.0 * d * R;   /* apply */
    double per_pair = 2.0 + 7.0 + 2.0 + 2.0 * d + 2.0          /* q, F, V F, grad C, div r */
                      + 2.0 + 2.0 * d + 2.0 * d;                /* F m, shift difference, dot */
    double flops = 2.0 * (candidates * candidate_flops(d) + 20.0) + neighbours * per_pair +
                   (2.0 * d + 5.0) + (6.0 * d + 2.0);
    sl_stage_cost c = {bytes, flops};
    return c;
}

void sl_bench_cost(const sl_model *m, int verlet, double neighbours, sl_step_cost *out)
{
    double R = m->float64 ? 8.0 : 4.0;
    int d = m->dim;
    out->passes = verlet ? 1 : 2;
    double stencil = stencil_candidates(m, neighbours);
    out->candidates = m->verlet_list ? list_entries(m, neighbours) : stencil;
    out->sort = sort_cost(m, R);
    if (m->verlet_list) {   /* the bench's sort stage builds the list after each sort */
        sl_stage_cost b = list_build_cost(m, R, stencil, out->candidates);
        out->sort.bytes += b.bytes;
        out->sort.flops += b.flops;
    }
    out->interaction = interaction_cost(m, R, neighbours, out->candidates);
    out->search = search_cost(m, R, neighbours, out->candidates);
    out->bodies = bodies_cost(m, R);
    out->integration = integration_cost(m, R, verlet);
    /* health check (kind, x, v, rho), dt reduction (dtp per pass), last-good copy (sorted
     * fields and id/kind read and written) */
    double health = U32 + (2.0 * d + 1.0) * R;
    double backup = 2.0 * (sorted_fields(m) * R + 2.0 * U32);
    /* per pass the sort, or with a Verlet list the displacement check (position and reference
     * read); the list's builds, every few to few hundred passes, are left out */
    sl_stage_cost search = out->sort;
    if (m->verlet_list) {
        search.bytes = 2.0 * d * R;
        search.flops = 3.0 * d + 1.0;
    }
    out->step.bytes = out->passes * (search.bytes + out->interaction.bytes + R) +
                      out->integration.bytes + health + backup;
    out->step.flops = out->passes * (search.flops + out->interaction.flops + 1.0) +
                      out->integration.flops + 2.0 * d + 4.0;
    if (m->shifting) {
        sl_stage_cost sh = shifting_cost(m, R, neighbours, out->candidates);
        out->step.bytes += sh.bytes;
        out->step.flops += sh.flops;
    }
}
