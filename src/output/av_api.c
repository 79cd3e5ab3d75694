/* nutate — loading FFmpeg at run time (see av_api.h). */
#include "av_api.h"

#include <dlfcn.h>
#include <pthread.h>
#include <string.h>
#include <stdbool.h>
#include <stdio.h>

#include <libavutil/macros.h>

nt_av_api nt_av;

enum { NT_AV_UTIL, NT_AV_SWSCALE, NT_AV_CODEC, NT_AV_FORMAT, NT_AV_LIBS };

/* In dependency order (each needs the ones before it), as the headers' majors name them. */
static const char *const av_sonames[NT_AV_LIBS][2] = {
    { "libavutil.so." AV_STRINGIFY(LIBAVUTIL_VERSION_MAJOR), "libavutil.so" },
    { "libswscale.so." AV_STRINGIFY(LIBSWSCALE_VERSION_MAJOR), "libswscale.so" },
    { "libavcodec.so." AV_STRINGIFY(LIBAVCODEC_VERSION_MAJOR), "libavcodec.so" },
    { "libavformat.so." AV_STRINGIFY(LIBAVFORMAT_VERSION_MAJOR), "libavformat.so" },
};

static bool av_loaded;
static char av_failure[NT_ERROR_MESSAGE_MAX];

static void av_load_once(void)
{
    void *lib[NT_AV_LIBS];
    for (int i = 0; i < NT_AV_LIBS; i++) {
        lib[i] = dlopen(av_sonames[i][0], RTLD_NOW | RTLD_LOCAL);
        if (!lib[i]) {
            /* Keep the first message: it names the versioned library, the one expected. */
            snprintf(av_failure, sizeof av_failure, "%s", dlerror());
            lib[i] = dlopen(av_sonames[i][1], RTLD_NOW | RTLD_LOCAL);
        }
        if (!lib[i])
            return;
    }
    nt_av_api t;
    /* ISO C has no conversion from void * to a function pointer; POSIX guarantees dlsym's
     * result is one, and copying the object representation is the conversion POSIX itself
     * suggests. */
#define NT_AV_LOAD(l, name)                                                                                            \
    {                                                                                                                  \
        void *sym = dlsym(lib[l], #name);                                                                              \
        if (!sym) {                                                                                                    \
            snprintf(av_failure, sizeof av_failure, "%s: %s", av_sonames[l][0], dlerror());                            \
            return;                                                                                                    \
        }                                                                                                              \
        memcpy(&t.name, &sym, sizeof t.name);                                                                          \
    }
    NT_AV_FUNCTIONS(NT_AV_LOAD)
#undef NT_AV_LOAD
    nt_av = t;
    av_loaded = true;
}

nt_result nt_av_load(nt_error *err)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, av_load_once);
    if (av_loaded)
        return NT_OK;
    return nt_error_set(err, NT_ERR_ENCODE, "cannot load FFmpeg: %s", av_failure);
}
