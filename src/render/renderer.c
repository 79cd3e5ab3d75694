/* nutate — the OpenGL renderer: context, unit meshes, MSAA framebuffer, drawing, readback
 * (the programs: shaders.c; the background cache: bg_cache.c; what they share:
 * renderer_internal.h).
 * cglm (float) is used here only, at the boundary where the scene's double data enters GL;
 * nt_quat (w, x, y, z) becomes cglm's versor [x, y, z, w] in model_matrix() and nowhere else. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "backend.h"
#include "gl_api.h"
#include "nutate/mesh.h"
#include "renderer_internal.h"
#include "nutate/attitude.h"
#include "nutate/render.h"

nt_renderer_def nt_renderer_def_default(void)
{
    return (nt_renderer_def){ .width = NT_FRAME_DEFAULT_WIDTH,
                              .height = NT_FRAME_DEFAULT_HEIGHT,
                              .msaa_samples = 4,
                              .shader_dir = NULL,
                              .backend = NT_GL_AUTO };
}

/* ---------------------------------------------------------------- backends */

/* A context from backend b, current, with every GL entry point: a backend that lacks one has
 * failed as surely as one that gives no context (auto then tries the next). */
static nt_result open_backend(nt_renderer *r, nt_gl_backend b, nt_error *err)
{
    r->backend_id = b;
    r->backend = b == NT_GL_EGL ? &nt_gl_backend_egl : &nt_gl_backend_osmesa;
    nt_result res = r->backend->create(&r->backend_ctx, err);
    if (res != NT_OK)
        return res;
    const char *missing = nt_gl_load(&r->gl, r->backend->get_proc, r->backend_ctx);
    res = missing ? nt_error_set(err, NT_ERR_GL, "%s: GL entry point %s not found", r->backend->name, missing)
                  : nt_gl_make_current(r->backend, r->backend_ctx, err);
    if (res != NT_OK) {
        nt_gl_context_destroy(r->backend, r->backend_ctx);
        r->backend_ctx = NULL;
    }
    return res;
}

/* NT_GL_AUTO: EGL first, OSMesa second (docs/rendering.md: EGL is what Mesa keeps and what
 * reaches a GPU; on llvmpipe the two give the same bytes). When neither gives a context, the
 * error names both and why each failed. NUTATE_GL_DEVICE naming a device (anything but auto)
 * asks for EGL's device: no OSMesa in its place. */
static nt_result open_any_backend(nt_renderer *r, nt_gl_backend want, nt_error *err)
{
    const char *device = getenv("NUTATE_GL_DEVICE");
    if (want == NT_GL_AUTO && device && *device && strcmp(device, "auto") != 0)
        want = NT_GL_EGL;
    if (want != NT_GL_AUTO)
        return open_backend(r, want, err);
    nt_error egl_err = { 0 }, osm_err = { 0 };
    if (open_backend(r, NT_GL_EGL, &egl_err) == NT_OK || open_backend(r, NT_GL_OSMESA, &osm_err) == NT_OK)
        return NT_OK;
    return nt_error_set(err, NT_ERR_GL,
                        "no GL 3.3 core context from EGL or from OSMesa (NUTATE_GL=auto): %.360s; %.360s",
                        egl_err.message, osm_err.message);
}

/* ---------------------------------------------------------------- set-up */

static nt_result upload_meshes(nt_renderer *r, nt_error *err)
{
    nt_gl *gl = &r->gl;
    for (int k = 0; k < NT_MESH_ALL_COUNT; k++) {
        nt_mesh_data md;
        nt_result res = nt_mesh_build(k, &md, err);
        if (res != NT_OK)
            return res;
        gpu_mesh *m = &r->meshes[k];
        gl->GenVertexArrays(1, &m->vao);
        gl->BindVertexArray(m->vao);
        gl->GenBuffers(1, &m->vbo);
        gl->BindBuffer(GL_ARRAY_BUFFER, m->vbo);
        gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)md.count * 6 * sizeof(float)), md.vertices,
                       GL_STATIC_DRAW);
        gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)0);
        gl->EnableVertexAttribArray(0);
        gl->VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)(3 * sizeof(float)));
        gl->EnableVertexAttribArray(1);
        m->count = md.count;
        float *box = r->mesh_box[k];
        for (int c = 0; c < 3; c++) {
            box[c] = md.count > 0 ? md.vertices[c] : 0.0f;
            box[3 + c] = box[c];
        }
        for (int v = 0; v < md.count; v++)
            for (int c = 0; c < 3; c++) {
                box[c] = fminf(box[c], md.vertices[6 * v + c]);
                box[3 + c] = fmaxf(box[3 + c], md.vertices[6 * v + c]);
            }
        nt_mesh_data_free(&md);
    }
    gl->GenVertexArrays(1, &r->empty_vao);
    gl->GenVertexArrays(1, &r->line_vao);
    gl->BindVertexArray(r->line_vao);
    gl->GenBuffers(1, &r->line_vbo);
    gl->BindBuffer(GL_ARRAY_BUFFER, r->line_vbo);
    gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 4 * sizeof(float), (void *)0);
    gl->EnableVertexAttribArray(0);
    gl->VertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 4 * sizeof(float), (void *)(3 * sizeof(float)));
    gl->EnableVertexAttribArray(1);
    gl->BindVertexArray(0);
    return NT_OK;
}

static nt_result make_framebuffers(nt_renderer *r, nt_error *err)
{
    nt_gl *gl = &r->gl;
    GLint max_samples = 1;
    gl->GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (r->samples > max_samples)
        r->samples = max_samples;
    if (r->samples < 1)
        r->samples = 1;
    gl->GenFramebuffers(1, &r->fbo_ms);
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
    gl->GenRenderbuffers(1, &r->rb_color_ms);
    gl->BindRenderbuffer(GL_RENDERBUFFER, r->rb_color_ms);
    gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, r->samples, GL_RGBA8, r->width, r->height);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rb_color_ms);
    gl->GenRenderbuffers(1, &r->rb_depth_ms);
    gl->BindRenderbuffer(GL_RENDERBUFFER, r->rb_depth_ms);
    gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, r->samples, GL_DEPTH_COMPONENT24, r->width, r->height);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, r->rb_depth_ms);
    GLenum st = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE)
        return nt_error_set(err, NT_ERR_GL, "multisampled framebuffer %dx%d, %d samples, incomplete (0x%x)", r->width,
                            r->height, r->samples, (unsigned)st);
    gl->GenFramebuffers(1, &r->fbo_resolve);
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_resolve);
    gl->GenRenderbuffers(1, &r->rb_color_resolve);
    gl->BindRenderbuffer(GL_RENDERBUFFER, r->rb_color_resolve);
    gl->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, r->width, r->height);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rb_color_resolve);
    st = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE)
        return nt_error_set(err, NT_ERR_GL, "resolve framebuffer incomplete (0x%x)", (unsigned)st);
    return NT_OK;
}

nt_result nt_renderer_create(const nt_renderer_def *def, nt_renderer **out, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_renderer_create: %s is NULL", "out");
    *out = NULL;
    nt_renderer_def d = def ? *def : nt_renderer_def_default();
    if (d.msaa_samples == 0)
        d.msaa_samples = 4;
    if (nt_frame_size_resolve(&d.width, &d.height, err) != NT_OK)
        return err->code;
    nt_renderer *r = calloc(1, sizeof *r);
    if (!r)
        return nt_error_set(err, NT_ERR_NOMEM, "renderer: out of memory");
    r->width = d.width;
    r->height = d.height;
    r->samples = d.msaa_samples;
    r->readback = malloc((size_t)d.width * (size_t)d.height * 4);
    nt_result res = r->readback ? NT_OK : nt_error_set(err, NT_ERR_NOMEM, "renderer: out of memory");
    if (res == NT_OK && (unsigned)d.backend > NT_GL_EGL)
        res = nt_error_set(err, NT_ERR_INPUT, "renderer: unknown GL backend %d", (int)d.backend);
    if (res == NT_OK)
        res = open_any_backend(r, d.backend, err);
    if (res == NT_OK)
        res = nt_render_link_program(r, d.shader_dir, "mesh_vs", "mesh_fs", &r->mesh_prog, err);
    if (res == NT_OK)
        res = nt_render_link_program(r, d.shader_dir, "line_vs", "line_fs", &r->line_prog, err);
    if (res == NT_OK)
        res = nt_render_link_program(r, d.shader_dir, "background_vs", "background_fs", &r->bg_prog, err);
    if (res == NT_OK)
        res = upload_meshes(r, err);
    if (res == NT_OK)
        res = make_framebuffers(r, err);
    if (res == NT_OK) {
        nt_gl *gl = &r->gl;
        /* Wide lines: core profiles may refuse widths above 1 (forward-compatible ones must);
         * then the traces are drawn 1 px wide. */
        r->line_width = (float)fmax(1.0, 2.0 * d.height / 720.0);
        gl->LineWidth(r->line_width);
        if (gl->GetError() != GL_NO_ERROR) {
            r->line_width = 1.0f;
            gl->LineWidth(1.0f);
        }
        const char *ver = (const char *)gl->GetString(GL_VERSION);
        const char *ren = (const char *)gl->GetString(GL_RENDERER);
        snprintf(r->gl_version, sizeof r->gl_version, "%s", ver ? ver : "?");
        snprintf(r->gl_renderer, sizeof r->gl_renderer, "%s", ren ? ren : "?");
        snprintf(r->gl_device, sizeof r->gl_device, "%s", r->backend->device());
        snprintf(r->info, sizeof r->info, "OpenGL %s, %s, %dx MSAA, %s backend", r->gl_version, r->gl_renderer,
                 r->samples, r->backend->name);
        if (gl->GetError() != GL_NO_ERROR)
            res = nt_error_set(err, NT_ERR_GL, "GL error while setting up the renderer");
    }
    if (res != NT_OK) {
        nt_renderer_destroy(r);
        return res;
    }
    *out = r;
    return NT_OK;
}

void nt_renderer_destroy(nt_renderer *r)
{
    if (!r)
        return;
    if (r->backend_ctx && nt_gl_make_current(r->backend, r->backend_ctx, NULL) == NT_OK && r->gl.DeleteBuffers) {
        nt_gl *gl = &r->gl;
        for (int k = 0; k < NT_MESH_ALL_COUNT; k++) {
            if (r->meshes[k].vbo)
                gl->DeleteBuffers(1, &r->meshes[k].vbo);
            if (r->meshes[k].vao)
                gl->DeleteVertexArrays(1, &r->meshes[k].vao);
        }
        if (r->line_vbo)
            gl->DeleteBuffers(1, &r->line_vbo);
        if (r->line_vao)
            gl->DeleteVertexArrays(1, &r->line_vao);
        if (r->empty_vao)
            gl->DeleteVertexArrays(1, &r->empty_vao);
        if (r->mesh_prog.id)
            gl->DeleteProgram(r->mesh_prog.id);
        if (r->line_prog.id)
            gl->DeleteProgram(r->line_prog.id);
        if (r->bg_prog.id)
            gl->DeleteProgram(r->bg_prog.id);
        if (r->fbo_ms)
            gl->DeleteFramebuffers(1, &r->fbo_ms);
        if (r->fbo_resolve)
            gl->DeleteFramebuffers(1, &r->fbo_resolve);
        if (r->rb_color_ms)
            gl->DeleteRenderbuffers(1, &r->rb_color_ms);
        if (r->rb_depth_ms)
            gl->DeleteRenderbuffers(1, &r->rb_depth_ms);
        if (r->rb_color_resolve)
            gl->DeleteRenderbuffers(1, &r->rb_color_resolve);
        if (r->fbo_bg)
            gl->DeleteFramebuffers(1, &r->fbo_bg);
        if (r->rb_color_bg)
            gl->DeleteRenderbuffers(1, &r->rb_color_bg);
    }
    if (r->backend_ctx)
        nt_gl_context_destroy(r->backend, r->backend_ctx);
    free(r->line_data);
    free(r->readback);
    free(r);
}

const char *nt_renderer_info(const nt_renderer *r)
{
    return r ? r->info : "";
}
nt_gl_backend nt_renderer_backend(const nt_renderer *r)
{
    return r ? r->backend_id : NT_GL_AUTO;
}
const char *nt_renderer_gl_renderer(const nt_renderer *r)
{
    return r ? r->gl_renderer : "";
}
const char *nt_renderer_gl_version(const nt_renderer *r)
{
    return r ? r->gl_version : "";
}
const char *nt_renderer_gl_device(const nt_renderer *r)
{
    return r ? r->gl_device : "";
}
int nt_renderer_samples(const nt_renderer *r)
{
    return r ? r->samples : 0;
}

/* ---------------------------------------------------------------- frames */

nt_result nt_renderer_begin(nt_renderer *r, nt_error *err)
{
    if (!r)
        return nt_error_set(err, NT_ERR_INPUT, "nt_renderer_begin: %s is NULL", "r");
    nt_result res = nt_gl_make_current(r->backend, r->backend_ctx, err);
    if (res != NT_OK)
        return res;
    nt_gl *gl = &r->gl;
    gl->Disable(GL_SCISSOR_TEST);
    gl->ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    r->frames_begun++;
    nt_bg_cache_begin(r);
    /* Until this frame ends in nt_renderer_end_bgra, the frame buffer is no longer the last
     * frame's: a frame left unfinished (an error) breaks the chain. */
    r->chain_begun = r->resolve_chain;
    r->resolve_chain = false;
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
    gl->Viewport(0, 0, r->width, r->height);
    GLbitfield bits = (r->frame_from_cache ? 0u : GL_COLOR_BUFFER_BIT) | (r->depth_known ? 0u : GL_DEPTH_BUFFER_BIT);
    if (bits)
        gl->Clear(bits);
    const int *d = r->depth_dirty;
    if (r->depth_known && d[2] > d[0] && d[3] > d[1]) {
        gl->Scissor(d[0], d[1], d[2] - d[0], d[3] - d[1]);
        gl->Enable(GL_SCISSOR_TEST);
        gl->Clear(GL_DEPTH_BUFFER_BIT);
        gl->Disable(GL_SCISSOR_TEST);
    }
    r->depth_known = true;
    r->depth_dirty[0] = r->depth_dirty[1] = r->depth_dirty[2] = r->depth_dirty[3] = 0;
    r->color_dirty[0] = r->color_dirty[1] = r->color_dirty[2] = r->color_dirty[3] = 0;
    return NT_OK;
}

static void model_matrix(nt_vec3 pos, nt_quat q, nt_vec3 scale, mat4 model, mat3 normal)
{
    versor v = { (float)q.x, (float)q.y, (float)q.z, (float)q.w }; /* cglm: [x, y, z, w] */
    mat4 rot;
    glm_quat_mat4(v, rot);
    glm_mat4_identity(model);
    glm_translate(model, (vec3){ (float)pos.x, (float)pos.y, (float)pos.z });
    glm_mat4_mul(model, rot, model);
    glm_scale(model, (vec3){ (float)scale.x, (float)scale.y, (float)scale.z });
    /* Normals go through R S^-1 (the inverse transpose of R S); renormalised in the shader. */
    mat3 r3;
    glm_mat4_pick3(rot, r3);
    double s[3] = { scale.x, scale.y, scale.z };
    for (int c = 0; c < 3; c++) {
        float inv = fabs(s[c]) > 1e-12 ? (float)(1.0 / s[c]) : 0.0f;
        for (int k = 0; k < 3; k++)
            normal[c][k] = r3[c][k] * inv;
    }
}

static void set_color(nt_gl *gl, GLint loc, nt_color c)
{
    float v[4] = { c.r, c.g, c.b, c.a };
    gl->Uniform4fv(loc, 1, v);
}

static bool closed_mesh(int kind)
{
    return kind == NT_MESH_BOX || kind == NT_MESH_CYLINDER || kind == NT_MESH_SPHERE || kind == NT_MESH_HEAD ||
           kind == NT_MESH_SHAFT;
}

/* Depth clear. Clearing the 4x multisampled depth buffer of a 1280 x 720 frame (14.7 MB) was
 * the dearest single step of a frame on llvmpipe: 11.7 % of `render`'s CPU (perf), ~7 ms a
 * frame on the 2-core machine, more than the drawing of all lines. Only meshes write depth
 * (lines and the cones' fills are drawn with DepthMask(GL_FALSE)), and every mesh goes through
 * draw_mesh, which widens depth_dirty by the window rectangle its unit mesh's bounds project
 * to (conservative: the bounding box's eight corners, 2 px more on each side for rasterisation
 * and rounding; the whole pane when a corner lies behind the eye). The next frame clears
 * depth inside that rectangle only, so every sample again starts at the clear depth: the bytes
 * are those of a whole clear (tests/test_render_bg_cache.c compares with a fresh renderer).
 * The rectangle describes this renderer's own depth buffer, so it holds only while the
 * renderer's calls reach its own context: with an OSMesa and an EGL renderer in one process
 * they once did not (src/render/gl_current.c), the two drew into one buffer, and one frame of
 * tests/test_render_backends.c kept depth that the other renderer had left there. */
/* d (x0, y0, x1, y1, half-open; empty when x1 <= x0 or y1 <= y0) grows to hold rc. */
static void rect_union(int d[4], const int rc[4])
{
    if (rc[2] <= rc[0] || rc[3] <= rc[1])
        return;
    if (d[2] <= d[0] || d[3] <= d[1]) {
        memcpy(d, rc, 4 * sizeof *d);
        return;
    }
    d[0] = rc[0] < d[0] ? rc[0] : d[0];
    d[1] = rc[1] < d[1] ? rc[1] : d[1];
    d[2] = rc[2] > d[2] ? rc[2] : d[2];
    d[3] = rc[3] > d[3] ? rc[3] : d[3];
}

static void mark_depth(nt_renderer *r, int kind, mat4 model)
{
    const int *vpt = r->draw_viewport;
    mat4 mvp;
    glm_mat4_mul(r->draw_vp, model, mvp);
    const float *b = r->mesh_box[kind];
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    bool whole = false;
    for (int c = 0; c < 8 && !whole; c++) {
        vec4 corner = { b[(c & 1) ? 3 : 0], b[(c & 2) ? 4 : 1], b[(c & 4) ? 5 : 2], 1.0f }, clip;
        glm_mat4_mulv(mvp, corner, clip);
        if (!(clip[3] > 1e-6f) || !isfinite(clip[0]) || !isfinite(clip[1])) {
            whole = true;
            break;
        }
        double wx = vpt[0] + 0.5 * ((double)clip[0] / clip[3] + 1.0) * vpt[2];
        double wy = vpt[1] + 0.5 * ((double)clip[1] / clip[3] + 1.0) * vpt[3];
        x0 = fmin(x0, wx);
        x1 = fmax(x1, wx);
        y0 = fmin(y0, wy);
        y1 = fmax(y1, wy);
    }
    int rc[4] = { vpt[0], vpt[1], vpt[0] + vpt[2], vpt[1] + vpt[3] }; /* the pane: its scissor */
    if (!whole) {
        rc[0] = (int)fmax(rc[0], fmin(rc[2], floor(x0) - 2.0));
        rc[1] = (int)fmax(rc[1], fmin(rc[3], floor(y0) - 2.0));
        rc[2] = (int)fmin(rc[2], fmax(rc[0], ceil(x1) + 2.0));
        rc[3] = (int)fmin(rc[3], fmax(rc[1], ceil(y1) + 2.0));
    }
    rect_union(r->depth_dirty, rc);
    rect_union(r->color_dirty, rc); /* a mesh also writes colour there, and only there */
}

/* Partial resolve. Resolving the 4x multisampled frame into the single-sampled buffer that is
 * read back cost ~7 ms of CPU a 1280 x 720 frame on llvmpipe (measured by resolving twice),
 * about a fifth of `render retrograde`'s CPU, though most of a frame is background that the
 * cache (bg_cache.c) gives unchanged every frame. So each frame records the window rectangle
 * of everything it drew over the background (color_dirty: the meshes' rectangles from
 * mark_depth, and those of every vertex of the line buffer, 2 px and the line width wider;
 * the whole pane when a vertex lies behind the eye), and resolves only that rectangle and the
 * last frame's: outside both, the multisampled frame holds the cache's background, and the
 * resolve buffer holds it already, resolved by an earlier frame. That holds only in a chain of
 * frames that all followed the cache whole (every cached pane drawn from it, no pane drawn
 * anew); any other frame resolves whole and starts a new chain. The bytes are those of a whole
 * resolve (the same per-pixel average; tests/test_render_bg_cache.c: a renderer's frames equal
 * a fresh renderer's). */
static void mark_lines(nt_renderer *r, const float *data, size_t vertices)
{
    const int *vpt = r->draw_viewport;
    const float(*m)[4] = (const float(*)[4])r->draw_vp;
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    bool whole = false;
    for (size_t i = 0; i < vertices && !whole; i++) {
        const float *p = data + 4 * i;
        float cx = m[0][0] * p[0] + m[1][0] * p[1] + m[2][0] * p[2] + m[3][0];
        float cy = m[0][1] * p[0] + m[1][1] * p[1] + m[2][1] * p[2] + m[3][1];
        float cw = m[0][3] * p[0] + m[1][3] * p[1] + m[2][3] * p[2] + m[3][3];
        if (!(cw > 1e-6f) || !isfinite(cx) || !isfinite(cy)) {
            whole = true;
            break;
        }
        double wx = 0.5 * ((double)cx / cw + 1.0), wy = 0.5 * ((double)cy / cw + 1.0);
        x0 = fmin(x0, wx);
        x1 = fmax(x1, wx);
        y0 = fmin(y0, wy);
        y1 = fmax(y1, wy);
    }
    if (vertices == 0)
        return;
    int rc[4] = { vpt[0], vpt[1], vpt[0] + vpt[2], vpt[1] + vpt[3] }; /* the pane: its scissor */
    if (!whole) {
        double margin = ceil(r->line_width) + 2.0;
        rc[0] = (int)fmax(rc[0], fmin(rc[2], floor(vpt[0] + x0 * vpt[2]) - margin));
        rc[1] = (int)fmax(rc[1], fmin(rc[3], floor(vpt[1] + y0 * vpt[3]) - margin));
        rc[2] = (int)fmin(rc[2], fmax(rc[0], ceil(vpt[0] + x1 * vpt[2]) + margin));
        rc[3] = (int)fmin(rc[3], fmax(rc[1], ceil(vpt[1] + y1 * vpt[3]) + margin));
    }
    rect_union(r->color_dirty, rc);
}

static void draw_mesh(nt_renderer *r, int kind, nt_vec3 pos, nt_quat q, nt_vec3 scale, nt_color color, int pattern,
                      float emissive)
{
    nt_gl *gl = &r->gl;
    const program *p = &r->mesh_prog;
    mat4 model;
    mat3 normal;
    model_matrix(pos, q, scale, model, normal);
    mark_depth(r, kind, model);
    gl->UniformMatrix4fv(p->u_model, 1, GL_FALSE, &model[0][0]);
    gl->UniformMatrix3fv(p->u_normal_matrix, 1, GL_FALSE, &normal[0][0]);
    set_color(gl, p->u_color, color);
    gl->Uniform1i(p->u_pattern, pattern);
    gl->Uniform1f(p->u_emissive, emissive);
    gl->BindVertexArray(r->meshes[kind].vao);
    gl->DrawArrays(GL_TRIANGLES, 0, r->meshes[kind].count);
}

/* m per px at distance `depth` from the eye, for a pane `h` px high. */
static double world_per_px(const nt_camera *cam, double depth, int h)
{
    return 2.0 * depth * tan(0.5 * cam->fov_y) / h;
}

static void draw_arrow_body(nt_renderer *r, nt_vec3 origin, nt_vec3 u, double len, double radius, double head_r,
                            double head_len, nt_color c)
{
    double shaft = len - head_len;
    nt_quat q = nt_quat_z_to(u);
    if (shaft > 0.0)
        draw_mesh(r, NT_MESH_SHAFT, nt_vec3_madd(origin, u, 0.5 * shaft), q, (nt_vec3){ radius, radius, shaft }, c,
                  NT_PATTERN_NONE, 0.5f);
    draw_mesh(r, NT_MESH_HEAD, nt_vec3_madd(origin, u, shaft), q, (nt_vec3){ head_r, head_r, head_len }, c,
              NT_PATTERN_NONE, 0.5f);
}

static void draw_arrow(nt_renderer *r, const nt_scene_arrow *a, const nt_camera *cam, int pane_h)
{
    nt_vec3 d = nt_vec3_sub(a->tip, a->origin);
    double len = nt_vec3_norm(d);
    if (!(len > 0.0))
        return;
    nt_vec3 u = nt_vec3_scale(d, 1.0 / len);
    /* Small frames: keep shafts at least 0.8 px thick so they do not dissolve into the MSAA. */
    nt_vec3 mid = nt_vec3_madd(a->origin, d, 0.5);
    double radius = fmax(a->radius, 0.8 * world_per_px(cam, nt_vec3_norm(nt_vec3_sub(mid, cam->eye)), pane_h));
    nt_color c = a->color;
    c.a = 1.0f;
    nt_vec3 towards = nt_vec3_normalize(nt_vec3_sub(cam->eye, cam->target));
    if (a->outline) {
        /* A dark rim: an arrow 1.35 x as thick whose head starts 0.5 radius before the arrow's
         * and ends 0.9 beyond, lifted 1.5 radii less, so its front lies between the arrow's
         * and that of a coaxial arrow up to 1.6 radii thick (scene.c sets the lift). */
        double hl = nt_scene_arrow_head_length(len, radius);
        nt_vec3 oo = nt_vec3_madd(a->origin, towards, fmax(a->lift - 1.5 * radius, 0.0));
        draw_arrow_body(r, oo, u, len + 0.9 * radius, 1.35 * radius, NT_SCENE_ARROW_HEAD_WIDTH * radius + 0.9 * radius,
                        hl + 1.4 * radius, (nt_color){ 0.02f, 0.04f, 0.09f, 1.0f });
    }
    draw_arrow_body(r, nt_vec3_madd(a->origin, towards, a->lift), u, len, radius, NT_SCENE_ARROW_HEAD_WIDTH * radius,
                    nt_scene_arrow_head_length(len, radius), c);
}

static nt_result ensure_lines(nt_renderer *r, size_t floats, nt_error *err)
{
    if (floats <= r->line_capacity)
        return NT_OK;
    size_t cap = floats < 4096 ? 4096 : floats * 2;
    float *p = realloc(r->line_data, cap * sizeof *p);
    if (!p)
        return nt_error_set(err, NT_ERR_NOMEM, "renderer: out of memory for lines");
    r->line_data = p;
    r->line_capacity = cap;
    nt_gl *gl = &r->gl;
    gl->BindBuffer(GL_ARRAY_BUFFER, r->line_vbo);
    gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(cap * sizeof(float)), NULL, GL_DYNAMIC_DRAW);
    return NT_OK;
}

typedef struct sort_item {
    double key;
    int index;
} sort_item;

/* The cones' fills. They share their apex and touch or nest, so one cone's far side may lie
 * behind another's near side, and per-cone sorting alone would draw a near face under a far
 * one. So every cone's triangles are split by facing on the CPU: first the far (back-facing)
 * triangles of all cones, far cone first, then the near ones. Each layer is at most two deep
 * for these convex cones and the fills are faint, so what order remains within a layer moves a
 * pixel by a few levels at most. They go through the line program (flat colour, the vertex's
 * fade scaling alpha): the lit mesh shader over the cones' large, doubly covered area cost
 * ~20 ms of llvmpipe CPU a 1280 x 720 frame. The fade, 0.55 + 0.45 |n . v| (0.75 of that for the
 * far side), keeps the cones reading as surfaces. */
#define CONE_FILL_SEGMENTS 64

typedef struct cone_draw {
    GLint first;
    GLsizei count;
    nt_color color;
} cone_draw;

static int cone_fills(const nt_scene *s, const sort_item *items, int n, nt_vec3 eye, GLint first, float **dp,
                      cone_draw *draws)
{
    int nd = 0;
    float *d = *dp;
    for (int layer = 0; layer < 2; layer++) {
        for (int k = 0; k < n; k++) {
            const nt_scene_mesh *m = &s->meshes[items[k].index];
            if (m->kind != NT_MESH_CONE)
                continue;
            cone_draw *cd = &draws[nd];
            cd->first = first;
            cd->count = 0;
            cd->color = m->color;
            nt_vec3 apex = m->position;
            for (int i = 0; i < CONE_FILL_SEGMENTS; i++) {
                nt_vec3 p[2];
                for (int j = 0; j < 2; j++) {
                    double a = 2.0 * NT_PI * (i + j) / CONE_FILL_SEGMENTS;
                    nt_vec3 u = { m->scale.x * cos(a), m->scale.y * sin(a), m->scale.z };
                    p[j] = nt_vec3_add(apex, nt_quat_rotate(m->rotation, u));
                }
                /* Outward normal: the rim runs counter-clockwise about the axis, so
                 * (p0 - apex) x (p1 - apex) points inwards. */
                nt_vec3 nrm = nt_vec3_neg(nt_vec3_cross(nt_vec3_sub(p[0], apex), nt_vec3_sub(p[1], apex)));
                double nl = nt_vec3_norm(nrm);
                if (!(nl > 0.0))
                    continue;
                nrm = nt_vec3_scale(nrm, 1.0 / nl);
                nt_vec3 mid = nt_vec3_scale(nt_vec3_add(apex, nt_vec3_add(p[0], p[1])), 1.0 / 3.0);
                nt_vec3 view = nt_vec3_normalize(nt_vec3_sub(eye, mid));
                double facing = nt_vec3_dot(nrm, view);
                if ((facing < 0.0) != (layer == 0))
                    continue;
                float fade = (float)((0.55 + 0.45 * fabs(facing)) * (layer == 0 ? 0.75 : 1.0));
                nt_vec3 v[3] = { apex, p[0], p[1] };
                for (int t = 0; t < 3; t++) {
                    *d++ = (float)v[t].x;
                    *d++ = (float)v[t].y;
                    *d++ = (float)v[t].z;
                    *d++ = fade;
                }
                cd->count += 3;
            }
            first += cd->count;
            if (cd->count > 0)
                nd++;
        }
    }
    *dp = d;
    return nd;
}

static int cmp_far_first(const void *a, const void *b)
{
    const sort_item *x = a, *y = b;
    if (x->key > y->key)
        return -1;
    if (x->key < y->key)
        return 1;
    return x->index - y->index; /* stable: same input, same order */
}

nt_result nt_renderer_draw(nt_renderer *r, const nt_scene *s, int x, int y, int w, int h, nt_error *err)
{
    if (!r || !s)
        return nt_error_set(err, NT_ERR_INPUT, "nt_renderer_draw: %s is NULL", !r ? "r" : "s");
    nt_gl *gl = &r->gl;
    if (w < 1 || h < 1 || x < 0 || y < 0 || x + w > r->width || y + h > r->height)
        return nt_error_set(err, NT_ERR_INTERNAL, "pane %d,%d %dx%d outside the %dx%d frame", x, y, w, h, r->width,
                            r->height);
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
    /* Rows from the top: the projection below is flipped in y, so GL's y = 0 is the top row. */
    gl->Viewport(x, y, w, h);
    gl->Scissor(x, y, w, h);
    gl->Enable(GL_SCISSOR_TEST);
    /* No depth clear here: nt_renderer_begin cleared the depth meshes left and panes never
     * overlap. A scissored clear is no cheap memset on llvmpipe (st/mesa draws it as a quad over
     * the 4x multisampled depth buffer): it cost ~4.7 ms of CPU a 1280 x 720 frame. */
    gl->FrontFace(GL_CW); /* the y flip mirrors the winding */

    /* Background. */
    gl->Disable(GL_DEPTH_TEST);
    gl->Disable(GL_BLEND);
    gl->Disable(GL_CULL_FACE);
    r->bg_top = s->background_top;
    r->bg_bottom = s->background_bottom;
    if (s->background_top.a == 0.0f && s->background_bottom.a == 0.0f) { /* a scene built by hand */
        r->bg_top = (nt_color){ 0.105f, 0.125f, 0.175f, 1.0f };
        r->bg_bottom = (nt_color){ 0.020f, 0.024f, 0.038f, 1.0f };
    }
    nt_result bres = nt_bg_cache_pane(r, x, y, w, h, err);
    if (bres != NT_OK)
        return bres;

    /* Camera, double to float here. */
    double view[16], proj[16];
    nt_camera_view_matrix(&s->camera, view);
    nt_camera_projection_matrix(&s->camera, (double)w / (double)h, proj);
    mat4 v4, p4, vp;
    for (int i = 0; i < 16; i++) {
        v4[i / 4][i % 4] = (float)view[i];
        p4[i / 4][i % 4] = (float)proj[i];
    }
    for (int c = 0; c < 4; c++)
        p4[c][1] = -p4[c][1];
    glm_mat4_mul(p4, v4, vp);
    glm_mat4_copy(vp, r->draw_vp);
    r->draw_viewport[0] = x;
    r->draw_viewport[1] = y;
    r->draw_viewport[2] = w;
    r->draw_viewport[3] = h;
    nt_vec3 eye = s->camera.eye;
    nt_vec3 fwd = nt_vec3_normalize(nt_vec3_sub(s->camera.target, eye));
    nt_vec3 right = nt_vec3_normalize(nt_vec3_cross(fwd, s->camera.up));
    nt_vec3 up = nt_vec3_cross(right, fwd);
    /* Key light from the upper left, in front; fill from the right, below. */
    nt_vec3 key = nt_vec3_normalize(
        nt_vec3_add(nt_vec3_add(nt_vec3_scale(right, -0.55), nt_vec3_scale(up, 0.75)), nt_vec3_scale(fwd, -0.55)));
    nt_vec3 fill = nt_vec3_normalize(
        nt_vec3_add(nt_vec3_add(nt_vec3_scale(right, 0.8), nt_vec3_scale(up, -0.2)), nt_vec3_scale(fwd, -0.3)));

    gl->Enable(GL_DEPTH_TEST);
    gl->DepthFunc(GL_LESS);
    gl->DepthMask(GL_TRUE);
    gl->UseProgram(r->mesh_prog.id);
    const program *mp = &r->mesh_prog;
    gl->UniformMatrix4fv(mp->u_view_proj, 1, GL_FALSE, &vp[0][0]);
    gl->Uniform3fv(mp->u_eye, 1, (float[3]){ (float)eye.x, (float)eye.y, (float)eye.z });
    gl->Uniform3fv(mp->u_key_dir, 1, (float[3]){ (float)key.x, (float)key.y, (float)key.z });
    gl->Uniform3fv(mp->u_fill_dir, 1, (float[3]){ (float)fill.x, (float)fill.y, (float)fill.z });

    /* Opaque meshes and arrows. */
    for (int i = 0; i < s->mesh_count; i++) {
        const nt_scene_mesh *m = &s->meshes[i];
        if (m->translucent)
            continue;
        if (closed_mesh(m->kind))
            gl->Enable(GL_CULL_FACE);
        else
            gl->Disable(GL_CULL_FACE);
        draw_mesh(r, m->kind, m->position, m->rotation, m->scale, m->color, m->pattern, 0.0f);
    }
    gl->Enable(GL_CULL_FACE);
    for (int i = 0; i < s->arrow_count; i++)
        draw_arrow(r, &s->arrows[i], &s->camera, h);

    /* Translucent meshes, far to near by the distance to their centre (a cone's: three
     * quarters of the way from its apex to its base). */
    sort_item items[NT_SCENE_MAX_MESHES];
    int n = 0, ncones = 0;
    for (int i = 0; i < s->mesh_count; i++) {
        const nt_scene_mesh *m = &s->meshes[i];
        if (!m->translucent)
            continue;
        nt_vec3 c = m->position;
        if (m->kind == NT_MESH_CONE) {
            c = nt_vec3_add(c, nt_quat_rotate(m->rotation, (nt_vec3){ 0, 0, 0.75 * m->scale.z }));
            ncones++;
        }
        items[n++] = (sort_item){ nt_vec3_norm(nt_vec3_sub(c, eye)), i };
    }
    qsort(items, (size_t)n, sizeof items[0], cmp_far_first);

    /* Lines: ground grid, then traces, blended over, without writing depth; after them in the
     * same buffer the cones' fill triangles (cone_fills). */
    size_t nfloat = (size_t)s->grid.count * 4;
    for (int i = 0; i < s->line_count; i++)
        nfloat += (size_t)s->lines[i].count * 4;
    for (int i = 0; i < s->trace_count; i++)
        nfloat += (size_t)s->traces[i].count * 4;
    size_t line_floats = nfloat;
    nfloat += (size_t)ncones * CONE_FILL_SEGMENTS * 3 * 4;
    nt_result res = ensure_lines(r, nfloat, err);
    if (res != NT_OK)
        return res;
    GLint line_first[NT_SCENE_MAX_LINE_SETS] = { 0 };
    float *d = r->line_data;
    for (int i = 0; i < s->grid.count; i++) {
        nt_vec3 pt = s->grid.points[i];
        *d++ = (float)pt.x;
        *d++ = (float)pt.y;
        *d++ = (float)pt.z;
        *d++ = 1.0f;
    }
    for (int k = 0; k < s->line_count; k++)
        for (int i = 0; i < s->lines[k].count; i++) {
            nt_vec3 pt = s->lines[k].points[i];
            *d++ = (float)pt.x;
            *d++ = (float)pt.y;
            *d++ = (float)pt.z;
            *d++ = 1.0f;
        }
    for (int t = 0; t < s->trace_count; t++) {
        const nt_scene_trace *tr = &s->traces[t];
        for (int i = 0; i < tr->count; i++) {
            nt_vec3 pt = tr->points[i];
            double f = tr->count > 1 ? (double)i / (tr->count - 1) : 1.0;
            *d++ = (float)pt.x;
            *d++ = (float)pt.y;
            *d++ = (float)pt.z;
            *d++ = (float)(f * f);
        }
    }
    cone_draw draws[2 * NT_SCENE_MAX_MESHES];
    int ndraws = cone_fills(s, items, n, eye, (GLint)(line_floats / 4), &d, draws);
    gl->Disable(GL_CULL_FACE);
    gl->Enable(GL_BLEND);
    gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl->DepthMask(GL_FALSE);
    if (nfloat > 0) {
        gl->UseProgram(r->line_prog.id);
        gl->UniformMatrix4fv(r->line_prog.u_view_proj, 1, GL_FALSE, &vp[0][0]);
        gl->BindVertexArray(r->line_vao);
        gl->BindBuffer(GL_ARRAY_BUFFER, r->line_vbo);
        gl->BufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)((size_t)(d - r->line_data) * sizeof(float)), r->line_data);
        mark_lines(r, r->line_data, (size_t)(d - r->line_data) / 4);
        gl->LineWidth(1.0f);
        set_color(gl, r->line_prog.u_color, s->grid.color);
        if (s->grid.count > 0)
            gl->DrawArrays(GL_LINES, 0, s->grid.count);
        GLint first = s->grid.count;
        for (int k = 0; k < s->line_count; k++) {
            line_first[k] = first;
            if (s->lines[k].count > 1 && !s->lines[k].bold) {
                set_color(gl, r->line_prog.u_color, s->lines[k].color);
                gl->DrawArrays(GL_LINES, first, s->lines[k].count);
            }
            first += s->lines[k].count;
        }
        gl->LineWidth(r->line_width);
        for (int t = 0; t < s->trace_count; t++) {
            const nt_scene_trace *tr = &s->traces[t];
            if (tr->count > 1) {
                set_color(gl, r->line_prog.u_color, tr->color);
                gl->DrawArrays(GL_LINE_STRIP, first, tr->count);
            }
            first += tr->count;
        }
    }

    /* Translucent meshes (sorted above), inside faces first, then outside ones; then the
     * cones' fills in their two layers (cone_fills), flat-shaded through the line program. */
    if (n > 0) {
        gl->UseProgram(r->mesh_prog.id);
        gl->Enable(GL_CULL_FACE);
        for (int k = 0; k < n; k++) {
            const nt_scene_mesh *m = &s->meshes[items[k].index];
            if (m->kind == NT_MESH_CONE)
                continue;
            /* FrontFace(GL_CW) makes "front" the outside after the flip: culling the front
             * first draws the far, inside faces, then the near ones over them. */
            for (int pass = 0; pass < 2; pass++) {
                gl->CullFace(pass == 0 ? GL_FRONT : GL_BACK);
                draw_mesh(r, m->kind, m->position, m->rotation, m->scale, m->color, m->pattern, 0.0f);
            }
        }
        gl->CullFace(GL_BACK);
    }
    if (ndraws > 0) {
        gl->Disable(GL_CULL_FACE);
        gl->UseProgram(r->line_prog.id);
        gl->UniformMatrix4fv(r->line_prog.u_view_proj, 1, GL_FALSE, &vp[0][0]);
        gl->BindVertexArray(r->line_vao);
        for (int k = 0; k < ndraws; k++) {
            set_color(gl, r->line_prog.u_color, draws[k].color);
            gl->DrawArrays(GL_TRIANGLES, draws[k].first, draws[k].count);
        }
    }
    /* Outlines (cones' rims, generators, arcs) over the fills, so they stay crisp; depth-tested,
     * so the hull still hides what lies behind it. */
    bool any_bold = false;
    for (int k = 0; k < s->line_count; k++)
        any_bold = any_bold || (s->lines[k].bold && s->lines[k].count > 1);
    if (any_bold) {
        gl->Disable(GL_CULL_FACE);
        gl->UseProgram(r->line_prog.id);
        gl->UniformMatrix4fv(r->line_prog.u_view_proj, 1, GL_FALSE, &vp[0][0]);
        gl->BindVertexArray(r->line_vao);
        gl->LineWidth(r->line_width);
        for (int k = 0; k < s->line_count; k++) {
            if (s->lines[k].bold && s->lines[k].count > 1) {
                set_color(gl, r->line_prog.u_color, s->lines[k].color);
                gl->DrawArrays(GL_LINES, line_first[k], s->lines[k].count);
            }
        }
    }
    gl->DepthMask(GL_TRUE);
    gl->Disable(GL_BLEND);
    gl->Disable(GL_SCISSOR_TEST);
    gl->BindVertexArray(0);
    if (gl->GetError() != GL_NO_ERROR)
        return nt_error_set(err, NT_ERR_GL, "GL error while drawing a pane");
    return NT_OK;
}

nt_result nt_renderer_end_bgra(nt_renderer *r, uint8_t **pixels, size_t *stride, nt_error *err)
{
    if (!r || !pixels || !stride)
        return nt_error_set(err, NT_ERR_INPUT, "nt_renderer_end_bgra: %s is NULL",
                            !r        ? "r"
                            : !pixels ? "pixels"
                                      : "stride");
    nt_gl *gl = &r->gl;
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
    bool cached_whole = r->frame_from_cache; /* "Partial resolve" above */
    for (int i = 0; i < r->bg_count; i++)
        cached_whole = cached_whole && r->bg_drawn[i];
    nt_bg_cache_leave(r); /* cached panes this frame did not draw: back to the clear colour */
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo_ms);
    gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, r->fbo_resolve);
    int rc[4] = { 0, 0, r->width, r->height };
    if (cached_whole && r->chain_begun) {
        memcpy(rc, r->color_dirty, sizeof rc);
        rect_union(rc, r->color_dirty_last);
    }
    if (rc[2] > rc[0] && rc[3] > rc[1])
        gl->BlitFramebuffer(rc[0], rc[1], rc[2], rc[3], rc[0], rc[1], rc[2], rc[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    r->resolve_chain = cached_whole;
    memcpy(r->color_dirty_last, r->color_dirty, sizeof rc);
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo_resolve);
    gl->ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl->PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl->ReadPixels(0, 0, r->width, r->height, GL_BGRA, GL_UNSIGNED_BYTE, r->readback);
    gl->BindFramebuffer(GL_FRAMEBUFFER, 0);
    if (gl->GetError() != GL_NO_ERROR)
        return nt_error_set(err, NT_ERR_GL, "GL error while reading the frame back");
    *pixels = r->readback;
    *stride = (size_t)r->width * 4;
    return NT_OK;
}
