/* staging.c: see staging.h */
#include "staging.h"
#include "params.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sl_stage_upload_sources(const sl_particles *pt, const double *src[SL_F_SORTED_COUNT])
{
    const double *s[SL_F_SORTED_COUNT] = {pt->x, pt->y, pt->z, pt->vx, pt->vy, pt->vz, pt->rho,
                                          NULL, NULL, NULL, NULL, NULL, NULL, NULL,
                                          pt->gox, pt->goy, pt->goz};
    for (int f = 0; f < SL_F_SORTED_COUNT; f++) src[f] = s[f];
}

void sl_stage_download_targets(sl_particles *pt, double *dst[SL_STAGE_OUT_COUNT],
                               sl_field from[SL_STAGE_OUT_COUNT])
{
    double *d[SL_STAGE_OUT_COUNT] = {pt->x, pt->y, pt->z, pt->vx, pt->vy, pt->vz, pt->rho,
                                     pt->p, pt->gox, pt->goy, pt->goz};
    const sl_field f[SL_STAGE_OUT_COUNT] = {SL_F_X, SL_F_Y, SL_F_Z, SL_F_VX, SL_F_VY, SL_F_VZ,
                                            SL_F_RHO, SL_F_P, SL_F_GOX, SL_F_GOY, SL_F_GOZ};
    for (int k = 0; k < SL_STAGE_OUT_COUNT; k++) {
        dst[k] = d[k];
        from[k] = f[k];
    }
}

void sl_stage_to_real(void *dst, const double *src, size_t n, size_t rs)
{
    for (size_t i = 0; i < n; i++) {
        if (rs == 8) ((double *)dst)[i] = src[i];
        else ((float *)dst)[i] = (float)src[i];
    }
}

void sl_stage_from_real(double *dst, const void *src, size_t n, size_t rs)
{
    for (size_t i = 0; i < n; i++)
        dst[i] = rs == 8 ? ((const double *)src)[i] : (double)((const float *)src)[i];
}

void sl_stage_health(sl_health *h, const int32_t *first, const int32_t *code,
                     const double *maxdev, size_t nchunks)
{
    h->first_bad = -1;
    h->code = SL_HEALTH_OK;
    h->max_rho_dev = 0.0;
    for (size_t c = 0; c < nchunks; c++) {
        if (h->first_bad < 0 && first[c] >= 0) {
            h->first_bad = first[c];
            h->code = code[c];
        }
        if (maxdev[c] > h->max_rho_dev) h->max_rho_dev = maxdev[c];
    }
}

int sl_stage_upload(sl_backend *b, const sl_particles *pt, char *err, size_t errlen)
{
    size_t n = b->model.n, rs = b->real_size;
    if (pt->n != n) {
        snprintf(err, errlen, "%s backend: upload: particle count differs from the model", b->name);
        return -1;
    }
    void *tmp = malloc(n * 8 + 8);
    uint32_t *kind = malloc(n * 4 + 4);
    int rc = (!tmp || !kind) ? -1 : 0;
    if (rc) snprintf(err, errlen, "%s backend: upload: out of host memory", b->name);
    const double *src[SL_F_SORTED_COUNT];
    sl_stage_upload_sources(pt, src);
    for (int f = 0; f < SL_F_SORTED_COUNT && rc == 0; f++) {
        if (!src[f] || !sl_field_present(&b->model, (sl_field)f)) continue;
        sl_stage_to_real(tmp, src[f], n, rs);
        rc = b->ops->write_field(b, (sl_field)f, tmp, err, errlen);
    }
    for (size_t i = 0; rc == 0 && i < n; i++) kind[i] = (uint32_t)pt->kind[i];
    if (rc == 0) rc = b->ops->write_ufield(b, SL_U_ID, pt->id, err, errlen);
    if (rc == 0) rc = b->ops->write_ufield(b, SL_U_KIND, kind, err, errlen);
    free(tmp);
    free(kind);
    return rc;
}

int sl_stage_download(sl_backend *b, sl_particles *pt, char *err, size_t errlen)
{
    size_t n = b->model.n, rs = b->real_size;
    if (sl_particles_resize(pt, n) != 0) {
        snprintf(err, errlen, "%s backend: download: out of host memory", b->name);
        return -1;
    }
    void *tmp = malloc(n * 8 + 8);
    uint32_t *kind = malloc(n * 4 + 4);
    int rc = (!tmp || !kind) ? -1 : 0;
    if (rc) snprintf(err, errlen, "%s backend: download: out of host memory", b->name);
    double *dst[SL_STAGE_OUT_COUNT];
    sl_field from[SL_STAGE_OUT_COUNT];
    sl_stage_download_targets(pt, dst, from);
    for (int k = 0; k < SL_STAGE_OUT_COUNT && rc == 0; k++) {
        if (!sl_field_present(&b->model, from[k])) {
            memset(dst[k], 0, n * sizeof(double));
            continue;
        }
        rc = b->ops->read_field(b, from[k], tmp, err, errlen);
        if (rc == 0) sl_stage_from_real(dst[k], tmp, n, rs);
    }
    if (rc == 0) rc = b->ops->read_ufield(b, SL_U_ID, pt->id, err, errlen);
    if (rc == 0) rc = b->ops->read_ufield(b, SL_U_KIND, kind, err, errlen);
    for (size_t i = 0; rc == 0 && i < n; i++) pt->kind[i] = (int32_t)kind[i];
    free(tmp);
    free(kind);
    return rc;
}
