/* cuda_devices.cu: the CUDA devices of this machine (for 'sluice devices' and for tests that
 * need one) and the precision dispatch of the CUDA backend. */
#include <stdio.h>
#include <string.h>
#include <cuda_runtime.h>
extern "C" {
#include "sluice/backend.h"
}

extern "C" int sl_backend_cuda_create_f32(const sl_model *m, int device, sl_backend **out,
                                          char *err, size_t errlen);
extern "C" int sl_backend_cuda_create_f64(const sl_model *m, int device, sl_backend **out,
                                          char *err, size_t errlen);

extern "C" int sl_backend_cuda_create(const sl_model *m, int device, sl_backend **out, char *err,
                                      size_t errlen)
{
    return m->float64 ? sl_backend_cuda_create_f64(m, device, out, err, errlen)
                      : sl_backend_cuda_create_f32(m, device, out, err, errlen);
}

extern "C" int sl_cuda_device_count(char *why, size_t whylen)
{
    int count = 0, driver = 0;
    cudaError_t e = cudaGetDeviceCount(&count);
    if (e != cudaSuccess) {
        cudaDriverGetVersion(&driver);
        if (driver == 0)
            snprintf(why, whylen, "no NVIDIA driver on this machine: libcuda.so.1 not found (%s)",
                     cudaGetErrorName(e));
        else
            snprintf(why, whylen, "%s: %s", cudaGetErrorName(e), cudaGetErrorString(e));
        return 0;
    }
    if (count == 0) snprintf(why, whylen, "the driver reports 0 devices");
    return count;
}

extern "C" int sl_cuda_list_devices(void)
{
    char why[256];
    int count = sl_cuda_device_count(why, sizeof(why));
    int driver = 0, runtime = 0;
    cudaDriverGetVersion(&driver);
    cudaRuntimeGetVersion(&runtime);
    printf("CUDA (runtime %d.%d, driver %d.%d):", runtime / 1000, runtime % 1000 / 10,
           driver / 1000, driver % 1000 / 10);
    if (count == 0) {
        printf(" no device (%s)\n", why);
        return 0;
    }
    printf("\n");
    for (int d = 0; d < count; d++) {
        cudaDeviceProp p;
        if (cudaGetDeviceProperties(&p, d) != cudaSuccess) {
            printf("  device %d: properties unavailable\n", d);
            continue;
        }
        printf("  device %d: %s, sm_%d%d, %d SMs, %.1f GiB, float64 yes\n", d, p.name, p.major,
               p.minor, p.multiProcessorCount,
               (double)p.totalGlobalMem / (1024.0 * 1024.0 * 1024.0));
    }
    return count;
}
