/* nutate — the seam between the renderer and whatever provides a GL 3.3 core context.
 *
 * The renderer only ever draws into framebuffer objects of its own, so a backend needs to give
 * nothing but a current context and its entry points: no window, no default framebuffer of any
 * useful size. Two backends fit the same six operations (create a context, make it current
 * on the calling thread, release it, look entry points up, destroy, name the device): OSMesa (backend_osmesa.c:
 * Mesa's llvmpipe, no GPU, no display; gone from Mesa >= 25.1) and EGL without a window system
 * (backend_egl.c: EGL_MESA_platform_surfaceless, else EGL_EXT_platform_device; llvmpipe or a
 * GPU). Both libraries are dlopen'ed on the first context, so one binary runs with either;
 * renderer.c picks one per nt_renderer_def.backend (docs/rendering.md). */
#ifndef NUTATE_RENDER_BACKEND_H
#define NUTATE_RENDER_BACKEND_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/result.h"

/* A generic function pointer: any entry point, cast to its own type by the loader. */
typedef void (*nt_gl_proc)(void);

typedef struct nt_gl_backend_ops {
    const char *name;
    /* Creates a GL >= 3.3 core context, not current yet; *ctx is the backend's own state. */
    nt_result (*create)(void **ctx, nt_error *err);
    /* Makes the context current on the calling thread (cheap when the backend's library says
     * it already is). Called through nt_gl_make_current only (gl_current.c). */
    nt_result (*make_current)(void *ctx, nt_error *err);
    /* Makes no context of this backend current on the calling thread. */
    void (*release)(void);
    nt_gl_proc (*get_proc)(void *ctx, const char *name);
    /* Releases the context (making it not current first); NULL is a no-op. Called through
     * nt_gl_context_destroy only. */
    void (*destroy)(void *ctx);
    /* Which device draws, once a context was created ("hardware: EGL device 0 of 2
     * (/dev/dri/renderD128)", "EGL surfaceless platform (...)"): for reports. */
    const char *(*device)(void);
} nt_gl_backend_ops;

/* The current context across the backends (gl_current.c). Both libraries set the one current
 * context that Mesa's GL dispatch has per thread, but each remembers only its own: once OSMesa
 * has made a context current, libglvnd's EGL still reports its last context as current and
 * treats eglMakeCurrent of it as a no-op, so the GL calls would run in OSMesa's context. So a
 * context is made current only through nt_gl_make_current, which first releases the context of
 * the other backend when that one was current here; nt_gl_context_destroy forgets it. */
nt_result nt_gl_make_current(const nt_gl_backend_ops *ops, void *ctx, nt_error *err);
void nt_gl_context_destroy(const nt_gl_backend_ops *ops, void *ctx);

/* Loading a backend's library (backend_dl.c). nt_backend_dlopen opens the file the environment
 * variable `env` names when it is set (that one only), else the first of `names` (NULL-ended)
 * that opens; NULL with the reason in why. Never dlclose'd: the GL state lives until exit.
 * nt_backend_dlsym copies symbol `name` into the function pointer at dest (size bytes). */
void *nt_backend_dlopen(const char *env, const char *const *names, char *why, size_t why_size);
bool nt_backend_dlsym(void *lib, const char *name, void *dest, size_t size, char *why, size_t why_size);

/* Whether NUTATE_GL_DEVICE's value is one backend_egl.c knows: unset, empty, auto, hardware,
 * software, a device number from 0, or a path (gl_backend.c). */
bool nt_gl_device_name_valid(const char *name);

extern const nt_gl_backend_ops nt_gl_backend_osmesa;
extern const nt_gl_backend_ops nt_gl_backend_egl;

#endif
