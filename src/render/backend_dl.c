/* nutate — loading a backend's library at run time: dlopen with an override from the
 * environment, and dlsym into typed function pointers. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "backend.h"

void *nt_backend_dlopen(const char *env, const char *const *names, char *why, size_t why_size)
{
    const char *given = getenv(env);
    if (given && *given) {
        void *lib = dlopen(given, RTLD_NOW | RTLD_LOCAL);
        if (!lib)
            snprintf(why, why_size, "%s (%s)", dlerror(), env);
        return lib;
    }
    /* The first name's failure is the one worth reading (the later ones are fallbacks). */
    why[0] = 0;
    for (; *names; names++) {
        void *lib = dlopen(*names, RTLD_NOW | RTLD_LOCAL);
        if (lib)
            return lib;
        if (!why[0])
            snprintf(why, why_size, "%s", dlerror());
    }
    return NULL;
}

bool nt_backend_dlsym(void *lib, const char *name, void *dest, size_t size, char *why, size_t why_size)
{
    void *sym = dlsym(lib, name);
    if (!sym || size != sizeof sym) {
        snprintf(why, why_size, "%s", sym ? "function pointers are not the size of void *" : dlerror());
        return false;
    }
    /* ISO C has no conversion from void * to a function pointer; POSIX guarantees dlsym's
     * result is one, and copying the representation is that conversion. */
    memcpy(dest, &sym, size);
    return true;
}
