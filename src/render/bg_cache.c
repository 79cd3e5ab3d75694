/* nutate — the renderer's background cache (renderer_internal.h).
 *
 * The background of a pane depends on nothing but its rectangle, yet drawing it was the dearest single pass on llvmpipe (~9 ms of CPU a 1280 x 720 frame at 4x MSAA: 1152
 * small triangles a pane, all edge, no interior). So it is drawn once per pane rectangle into a
 * second multisampled buffer, and each frame starts as a copy of that buffer instead of a clear:
 * a same-size, same-format multisampled blit, which llvmpipe does as a plain copy of every
 * sample, costing what the colour clear did. The frame's bytes stay exactly those of clearing
 * and drawing the background: the cache holds the very samples that drawing gave, and black
 * (the clear colour) outside the cached panes. A frame whose panes differ from the cached ones
 * falls back to clearing what the cache put there and drawing backgrounds itself, and the cache
 * then learns the new panes. A still never makes the cache: it starts with the second frame. */
#include <string.h>

#include "renderer_internal.h"

/* Clears the frame's colour to the clear colour inside x, y, w, h (scissored). */
static void clear_rect(nt_gl *gl, const int rc[4])
{
    gl->Scissor(rc[0], rc[1], rc[2], rc[3]);
    gl->Enable(GL_SCISSOR_TEST);
    gl->Clear(GL_COLOR_BUFFER_BIT);
    gl->Disable(GL_SCISSOR_TEST);
}

/* The frame no longer follows the cache: what the cache put into panes not drawn yet this frame
 * goes back to the clear colour. */
void nt_bg_cache_leave(nt_renderer *r)
{
    if (!r->frame_from_cache)
        return;
    for (int i = 0; i < r->bg_count; i++)
        if (!r->bg_drawn[i])
            clear_rect(&r->gl, r->bg_rects[i]);
    r->frame_from_cache = false;
}

static bool color_equal(nt_color a, nt_color b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b;
}

/* Cached pane i is this rectangle with the current pane's gradient. */
static bool bg_equal(const nt_renderer *r, int i, int x, int y, int w, int h)
{
    const int *a = r->bg_rects[i];
    return a[0] == x && a[1] == y && a[2] == w && a[3] == h && color_equal(r->bg_colors[i][0], r->bg_top) &&
           color_equal(r->bg_colors[i][1], r->bg_bottom);
}

static bool rect_overlap(const int a[4], int x, int y, int w, int h)
{
    return a[0] < x + w && x < a[0] + a[2] && a[1] < y + h && y < a[1] + a[3];
}

void nt_bg_cache_begin(nt_renderer *r)
{
    nt_gl *gl = &r->gl;
    r->frame_from_cache = r->bg_count > 0;
    for (int i = 0; i < r->bg_count; i++)
        r->bg_drawn[i] = false;
    if (r->frame_from_cache) {
        /* After a frame that followed the cache whole ("Partial resolve" in renderer.c), the
         * frame differs from the cache only where that frame drew: copy that back, not all. */
        int rc[4] = { 0, 0, r->width, r->height };
        if (r->resolve_chain)
            memcpy(rc, r->color_dirty_last, sizeof rc);
        gl->BindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo_bg);
        gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, r->fbo_ms);
        if (rc[2] > rc[0] && rc[3] > rc[1])
            gl->BlitFramebuffer(rc[0], rc[1], rc[2], rc[3], rc[0], rc[1], rc[2], rc[3], GL_COLOR_BUFFER_BIT,
                                GL_NEAREST);
    }
}

/* Sets up and draws the background of the viewport x, y, w, h into the bound framebuffer. */
static void draw_background(nt_renderer *r, int x, int y, int w, int h)
{
    nt_gl *gl = &r->gl;
    gl->UseProgram(r->bg_prog.id);
    gl->Uniform4fv(r->bg_prog.u_viewport, 1, (float[4]){ (float)x, (float)y, (float)w, (float)h });
    gl->Uniform3fv(r->bg_prog.u_top, 1, (float[3]){ r->bg_top.r, r->bg_top.g, r->bg_top.b });
    gl->Uniform3fv(r->bg_prog.u_bottom, 1, (float[3]){ r->bg_bottom.r, r->bg_bottom.g, r->bg_bottom.b });
    gl->BindVertexArray(r->empty_vao);
    gl->DrawArrays(GL_TRIANGLES, 0, 6 * 32 * 18); /* background_vs.glsl: a 32 x 18 grid */
}

/* The background of pane x, y, w, h into the frame: from the cache when begin copied it there,
 * else drawn, and then also drawn into the cache. Viewport and scissor are the pane's. */
nt_result nt_bg_cache_pane(nt_renderer *r, int x, int y, int w, int h, nt_error *err)
{
    nt_gl *gl = &r->gl;
    for (int i = 0; i < r->bg_count; i++) {
        if (bg_equal(r, i, x, y, w, h)) {
            if (r->frame_from_cache && !r->bg_drawn[i]) {
                r->bg_drawn[i] = true;
                return NT_OK;
            }
            break;
        }
    }
    nt_bg_cache_leave(r);
    gl->Scissor(x, y, w, h);
    gl->Enable(GL_SCISSOR_TEST);
    draw_background(r, x, y, w, h);
    int known = -1, overlap = 0;
    for (int i = 0; i < r->bg_count; i++) {
        if (bg_equal(r, i, x, y, w, h))
            known = i;
        else if (rect_overlap(r->bg_rects[i], x, y, w, h))
            overlap = 1;
    }
    if (known >= 0)
        return NT_OK; /* drawn twice in one frame: the cache has it already */
    /* A single frame (a still) would pay for the cache (a multisampled buffer's fresh pages, its
     * clear, a second drawing) and never copy from it: it starts with the second frame. */
    if (r->frames_begun < 2)
        return NT_OK;
    if (!r->fbo_bg) {
        gl->GenFramebuffers(1, &r->fbo_bg);
        gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_bg);
        gl->GenRenderbuffers(1, &r->rb_color_bg);
        gl->BindRenderbuffer(GL_RENDERBUFFER, r->rb_color_bg);
        gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, r->samples, GL_RGBA8, r->width, r->height);
        gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rb_color_bg);
        if (gl->CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            return nt_error_set(err, NT_ERR_GL, "background cache framebuffer incomplete");
        overlap = 1; /* start from black */
    }
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_bg);
    if (overlap || r->bg_count == BG_MAX_RECTS) {
        gl->Disable(GL_SCISSOR_TEST);
        gl->Clear(GL_COLOR_BUFFER_BIT);
        gl->Enable(GL_SCISSOR_TEST);
        r->bg_count = 0;
    }
    draw_background(r, x, y, w, h);
    r->bg_drawn[r->bg_count] = true;
    r->bg_colors[r->bg_count][0] = r->bg_top;
    r->bg_colors[r->bg_count][1] = r->bg_bottom;
    int *rc = r->bg_rects[r->bg_count++];
    rc[0] = x;
    rc[1] = y;
    rc[2] = w;
    rc[3] = h;
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
    return NT_OK;
}
