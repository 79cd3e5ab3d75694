/* nutate — the seam between the renderer and whatever provides a GL 3.3 core context.
 *
 * The renderer only ever draws into framebuffer objects of its own, so a backend needs to give
 * nothing but a current context and its entry points: no window, no default framebuffer of any
 * useful size. OSMesa (Mesa's llvmpipe, no GPU, no display) is the backend today. EGL
 * surfaceless (EGL_MESA_platform_surfaceless + eglGetProcAddress, the replacement since Mesa 25.1
 * dropped OSMesa, and the road to GPUs) fits the same four operations: create a context, make it
 * current on the calling thread, look entry points up, destroy. */
#ifndef NUTATE_RENDER_BACKEND_H
#define NUTATE_RENDER_BACKEND_H

#include "nutate/result.h"

/* A generic function pointer: any entry point, cast to its own type by the loader. */
typedef void (*nt_gl_proc)(void);

typedef struct nt_gl_backend_ops {
    const char *name;
    /* Creates a GL >= 3.3 core context; *ctx is the backend's own state. */
    nt_result (*create)(void **ctx, nt_error *err);
    /* Makes the context current on the calling thread (cheap when it already is). */
    nt_result (*make_current)(void *ctx, nt_error *err);
    nt_gl_proc (*get_proc)(void *ctx, const char *name);
    /* Releases the context (making it not current first); NULL is a no-op. */
    void (*destroy)(void *ctx);
} nt_gl_backend_ops;

extern const nt_gl_backend_ops nt_gl_backend_osmesa;

#endif
