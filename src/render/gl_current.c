/* nutate — one current GL context per thread across the backends (backend.h says why).
 *
 * Proof of the failure this prevents (tests/test_render_backends.c): an EGL renderer made, an
 * OSMesa renderer made after it, the EGL renderer's next frame ran in OSMesa's context (Mesa's
 * libglapi reported OSMesa's gl_context as current during it); the two renderers' objects have
 * the same names, so it drew into the OSMesa renderer's framebuffers and gave the right bytes by
 * accident, until the OSMesa renderer was destroyed: then it drew with no context at all, every
 * GL call a no-op, no GL error, and returned its previous frame again. */
#include "backend.h"

/* The context this library made current on this thread last, and its backend; none after
 * either's release or destroy. */
static _Thread_local const nt_gl_backend_ops *current_ops;
static _Thread_local void *current_ctx;

nt_result nt_gl_make_current(const nt_gl_backend_ops *ops, void *ctx, nt_error *err)
{
    if (current_ops && current_ops != ops)
        current_ops->release();
    current_ops = NULL;
    current_ctx = NULL;
    nt_result res = ops->make_current(ctx, err);
    if (res == NT_OK) {
        current_ops = ops;
        current_ctx = ctx;
    }
    return res;
}

void nt_gl_context_destroy(const nt_gl_backend_ops *ops, void *ctx)
{
    if (current_ops == ops && current_ctx == ctx) {
        current_ops = NULL;
        current_ctx = NULL;
    }
    ops->destroy(ctx);
}
