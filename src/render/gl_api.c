/* nutate — loading the GL entry points through the backend. */
#include <string.h>

#include "gl_api.h"

const char *nt_gl_load(nt_gl *gl, nt_gl_get_proc_fn get_proc, void *backend_ctx)
{
    memset(gl, 0, sizeof *gl);
    /* A function pointer cannot be converted to another through void * in ISO C, but one
     * function pointer type converts to another; nt_gl_proc is the generic one. */
#define NT_GL_LOAD(type, name)                                                                                         \
    gl->name = (type)get_proc(backend_ctx, "gl" #name);                                                                \
    if (!gl->name)                                                                                                     \
        return "gl" #name;
    NT_GL_FUNCTIONS(NT_GL_LOAD)
#undef NT_GL_LOAD
    return NULL;
}
