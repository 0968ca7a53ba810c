/* The backend table: one entry per public backend, NULL where not compiled in. */
#include <stdio.h>
#include <string.h>

#include "internal.h"

#ifdef WRC_HAVE_OPENMP
extern const wrc_backend_ops wrc__openmp_backend;
#endif
#ifdef WRC_HAVE_OPENCL
extern const wrc_backend_ops wrc__opencl_backend;
#endif
extern const wrc_backend_ops wrc__fpgaemu_backend;

static const char *const backend_names[WRC_BACKEND_COUNT] = {"serial", "openmp", "opencl",
                                                             "fpgaemu"};

static const wrc_backend_ops *const backends[WRC_BACKEND_COUNT] = {
    &wrc__serial_backend,
#ifdef WRC_HAVE_OPENMP
    &wrc__openmp_backend,
#else
    NULL,
#endif
#ifdef WRC_HAVE_OPENCL
    &wrc__opencl_backend,
#else
    NULL,
#endif
    &wrc__fpgaemu_backend,
};

const wrc_backend_ops *wrc__backend(wrc_backend_id id)
{
    return id >= 0 && id < WRC_BACKEND_COUNT ? backends[id] : NULL;
}

int wrc__backend_id(const char *name)
{
    for (int i = 0; i < WRC_BACKEND_COUNT; i++)
        if (strcmp(name, backend_names[i]) == 0)
            return i;
    return -1;
}

size_t wrc_backend_count(void)
{
    return WRC_BACKEND_COUNT;
}

wrc_status wrc_backend_query(size_t index, wrc_backend_info *info)
{
    if (!info)
        return WRC_NULL_POINTER;
    if (index >= WRC_BACKEND_COUNT)
        return WRC_INVALID_ARGUMENT;
    const wrc_backend_ops *ops = backends[index];
    info->name = backend_names[index];
    info->compiled = ops != NULL;
    info->description = ops ? ops->description : "not compiled into this build";
    info->reason[0] = '\0';
    if (!ops) {
        snprintf(info->reason, sizeof info->reason, "libwrc was built without the %s backend",
                 backend_names[index]);
        info->available = 0;
    } else {
        info->available = ops->probe ? ops->probe(info->reason, sizeof info->reason) : 1;
    }
    return WRC_OK;
}
