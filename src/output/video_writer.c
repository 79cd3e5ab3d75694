/* nutate — the video writer: a bounded queue of frames between the caller (rendering)
 * and an encode thread, so rendering frame n+1 overlaps encoding frame n.
 *
 * One producer (the caller of add) and one consumer (the encode thread). A slot stays
 * "occupied" until the consumer has finished encoding it, so the producer never overwrites a
 * frame being encoded, and the copy into a free slot happens outside the lock (only the
 * producer touches a slot between "count < cap" and "count++"). add_swap queues without the
 * copy (3.7 MB a 1280x720 frame): the caller's buffer and the free slot's change places.
 * The first error on the encode thread stops it; the next add (or finish) returns it. */
#include "nutate/video.h"
#include "nutate/image.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdbool.h>
#include <string.h>
#include <strings.h>

#include "output_internal.h"

struct nt_video_writer {
    nt_video_def def;
    nt_video_format format;
    char path[4096];
    char tmp[4200];          /* the temporary the encoder writes (beside the target, or staged) */
    nt_output_target target; /* where it goes: renamed onto target.path, or copied when direct */
    nt_encoder *enc;

    pthread_mutex_t mu;
    pthread_cond_t not_empty, not_full;
    uint8_t **slots; /* cap frames of width * height * 4 bytes */
    size_t frame_bytes;
    int cap, head, count; /* ring: occupied slots head .. head + count - 1 */
    bool closing;         /* no more frames: the thread exits once the queue is empty */
    bool aborting;        /* destroy without finish: exit at once */
    bool failed;          /* the thread hit an error, in thread_err */
    nt_error thread_err;
    pthread_t thread;
    bool thread_running; /* started and not yet joined */
    bool done;           /* finish has run (successfully or not) */
    bool success;
};

nt_video_def nt_video_def_default(void)
{
    return (nt_video_def){
        .path = NULL,
        .format = NT_VIDEO_AUTO,
        .width = NT_FRAME_DEFAULT_WIDTH,
        .height = NT_FRAME_DEFAULT_HEIGHT,
        .fps = 30,
        .crf = -1,
        .preset = NULL,
        .queue_frames = 0,
    };
}

void nt_video_encoded_size(nt_video_format format, int width, int height, int *enc_width, int *enc_height)
{
    if (!enc_width || !enc_height)
        return;
    int pad = format == NT_VIDEO_MP4 ? 1 : 0;
    *enc_width = width + (width & pad);
    *enc_height = height + (height & pad);
}

void nt_video_default_size(nt_video_format format, int *width, int *height, int *fps)
{
    if (!width || !height || !fps)
        return;
    bool gif = format == NT_VIDEO_GIF;
    int w = gif ? NT_VIDEO_GIF_WIDTH : NT_FRAME_DEFAULT_WIDTH, h = gif ? NT_VIDEO_GIF_HEIGHT : NT_FRAME_DEFAULT_HEIGHT;
    if (*width <= 0)
        *width = w;
    if (*height <= 0)
        *height = h;
    if (*fps <= 0)
        *fps = gif ? NT_VIDEO_GIF_FPS : 30;
}

void nt_video_preview(int *width, int *height, int *msaa, const char **preset)
{
    if (preset && !*preset)
        *preset = "ultrafast";
    int *side[2] = { width, height };
    for (int i = 0; i < 2; i++)
        if (side[i] && *side[i] > 0) {
            int half = (*side[i] / 2 + 1) & ~1; /* even: H.264's 4:2:0 needs it */
            *side[i] = half < 16 ? (*side[i] < 16 ? *side[i] : 16) : half;
        }
    if (msaa)
        *msaa = 1;
}

nt_video_format nt_video_format_from_path(const char *path)
{
    if (!path)
        return NT_VIDEO_AUTO;
    if (nt_frame_pattern_is_png(path))
        return NT_VIDEO_PNG_SEQUENCE;
    if (strchr(path, '%'))
        return NT_VIDEO_AUTO; /* a broken pattern, or one not ending in .png: not a file name */
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(slash ? slash + 1 : path, '.');
    if (!dot)
        return NT_VIDEO_AUTO;
    if (strcasecmp(dot, ".mp4") == 0)
        return NT_VIDEO_MP4;
    if (strcasecmp(dot, ".webm") == 0)
        return NT_VIDEO_WEBM;
    if (strcasecmp(dot, ".gif") == 0)
        return NT_VIDEO_GIF;
    return NT_VIDEO_AUTO;
}

nt_result nt_video_output_check(const char *path, nt_error *err)
{
    nt_video_format format = nt_video_format_from_path(path);
    if (format == NT_VIDEO_AUTO && path && strchr(path, '%'))
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s: a frame pattern needs exactly one %%d or %%0Nd in the file name, and a name "
                            "ending in .png (PNG frames are the only sequence written)",
                            path);
    if (format == NT_VIDEO_AUTO)
        return nt_error_set(err, NT_ERR_INPUT, "%s: unknown output type (use .mp4, .webm, .gif or a %%04d.png pattern)",
                            path ? path : "(none)");
    if (format == NT_VIDEO_PNG_SEQUENCE)
        return nt_png_sequence_check(path, err);
    nt_output_target *t = malloc(sizeof *t);
    if (!t)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    nt_result r = nt_output_target_resolve(path, t, err);
    free(t);
    return r;
}

nt_result nt_video_output_check_distinct(const char *path, const char *what, const char *other, nt_error *err)
{
    if (!path || !other)
        return NT_OK;
    what = what ? what : "output";
    if (nt_video_format_from_path(path) == NT_VIDEO_PNG_SEQUENCE) {
        if (nt_png_sequence_would_write(path, other))
            return nt_error_set(err, NT_ERR_INPUT, "%s %s is one of the frames of -o %s", what, other, path);
        return NT_OK;
    }
    return nt_output_check_distinct("-o", path, what, other, err);
}

static void *encode_thread(void *arg)
{
    nt_video_writer *w = arg;
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (w->count == 0 && !w->closing && !w->aborting)
            pthread_cond_wait(&w->not_empty, &w->mu);
        if (w->aborting || w->count == 0)
            break;
        uint8_t *frame = w->slots[w->head];
        pthread_mutex_unlock(&w->mu);

        nt_error err = { 0 };
        nt_result r = nt_encoder_write(w->enc, frame, (size_t)w->def.width * 4, &err);

        pthread_mutex_lock(&w->mu);
        w->head = (w->head + 1) % w->cap;
        w->count--;
        pthread_cond_signal(&w->not_full);
        if (r != NT_OK) {
            w->failed = true;
            w->thread_err = err;
            break;
        }
    }
    pthread_cond_signal(&w->not_full);
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

nt_result nt_video_writer_create(const nt_video_def *def, nt_video_writer **out, nt_error *err)
{
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_video_writer_create: %s is NULL", "out");
    *out = NULL;
    if (!def || !def->path || !*def->path)
        return nt_error_set(err, NT_ERR_INPUT, "video output: no path given");
    nt_video_format format = def->format != NT_VIDEO_AUTO ? def->format : nt_video_format_from_path(def->path);
    if (format == NT_VIDEO_AUTO)
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s: unknown output format (use .mp4, .webm, .gif, or a pattern with one "
                            "%%d or %%0Nd ending in .png for PNG frames)",
                            def->path);
    if (def->width <= 0 || def->height <= 0 || def->width > 16384 || def->height > 16384)
        return nt_error_set(err, NT_ERR_INPUT, "%s: frame size %dx%d: must be 1..16384 px on each side", def->path,
                            def->width, def->height);
    if (def->fps <= 0 || def->fps > 1000)
        return nt_error_set(err, NT_ERR_INPUT, "%s: fps %d: must be 1..1000", def->path, def->fps);
    if (format == NT_VIDEO_GIF && def->fps > NT_VIDEO_GIF_MAX_FPS)
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s: fps %d: a GIF's frame delays are whole hundredths of a second, and browsers "
                            "slow a delay under 2/100 s to 1/10 s, so a GIF plays at most %d fps: lower --fps, "
                            "or write .mp4 or .webm",
                            def->path, def->fps, NT_VIDEO_GIF_MAX_FPS);
    int max_crf = format == NT_VIDEO_WEBM ? 63 : 51;
    if ((format == NT_VIDEO_MP4 || format == NT_VIDEO_WEBM) && def->crf > max_crf)
        return nt_error_set(err, NT_ERR_INPUT, "%s: crf %d: must be 0..%d", def->path, def->crf, max_crf);
    if (format == NT_VIDEO_MP4 && def->preset) {
        static const char *const presets[] = { "ultrafast", "superfast", "veryfast", "faster",   "fast",
                                               "medium",    "slow",      "slower",   "veryslow", "placebo" };
        bool known = false;
        for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++)
            known = known || strcmp(def->preset, presets[i]) == 0;
        if (!known)
            return nt_error_set(err, NT_ERR_INPUT,
                                "%s: unknown x264 preset \"%s\" (ultrafast, superfast, "
                                "veryfast, faster, fast, medium, slow, slower, veryslow, placebo)",
                                def->path, def->preset);
    }
    if (strlen(def->path) >= 4000)
        return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", def->path);

    nt_video_writer *w = calloc(1, sizeof *w);
    if (!w)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    w->def = *def;
    w->format = format;
    snprintf(w->path, sizeof w->path, "%s", def->path);
    w->def.path = w->path;
    w->def.preset = NULL; /* not kept: used only while opening */
    w->cap = def->queue_frames > 0 ? def->queue_frames : 8;
    w->frame_bytes = (size_t)def->width * (size_t)def->height * 4;
    pthread_mutex_init(&w->mu, NULL);
    pthread_cond_init(&w->not_empty, NULL);
    pthread_cond_init(&w->not_full, NULL);

    nt_result r = NT_OK;
    if (format != NT_VIDEO_PNG_SEQUENCE) {
        /* A device, FIFO or descriptor cannot be renamed onto: the file is made in $TMPDIR and
         * copied there when complete (an MP4 is rewritten at its end for +faststart). */
        r = nt_output_target_resolve(w->path, &w->target, err);
        if (r == NT_OK)
            r = w->target.direct ? nt_output_stage_path(w->tmp, sizeof w->tmp, err)
                                 : nt_atomic_temp_path(w->target.path, w->tmp, sizeof w->tmp, err);
    }
    if (r == NT_OK)
        r = nt_encoder_open(def, format, w->path, w->tmp, &w->enc, err);
    if (r == NT_OK) {
        w->slots = calloc((size_t)w->cap, sizeof *w->slots);
        if (!w->slots)
            r = nt_error_set(err, NT_ERR_NOMEM, "out of memory");
        for (int i = 0; r == NT_OK && i < w->cap; i++)
            if (!(w->slots[i] = malloc(w->frame_bytes)))
                r = nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory for the frame queue", w->path);
    }
    if (r == NT_OK) {
        if (pthread_create(&w->thread, NULL, encode_thread, w) != 0)
            r = nt_error_set(err, NT_ERR_INTERNAL, "%s: cannot start the encode thread", w->path);
        else
            w->thread_running = true;
    }
    if (r != NT_OK) {
        nt_video_writer_destroy(w);
        return r;
    }
    *out = w;
    return NT_OK;
}

/* Queues frame by a copy, or, when swap is frame itself, by exchanging its buffer with a free slot's. */
static nt_result writer_add(nt_video_writer *w, const nt_image *frame, nt_image *swap, nt_error *err)
{
    if (!w || w->done)
        return nt_error_set(err, NT_ERR_INTERNAL, "video writer: add after finish");
    if (!frame || !frame->pixels || frame->width != w->def.width || frame->height != w->def.height)
        return nt_error_set(err, NT_ERR_INTERNAL, "%s: frame is %dx%d, the video %dx%d", w->path,
                            frame ? frame->width : 0, frame ? frame->height : 0, w->def.width, w->def.height);
    pthread_mutex_lock(&w->mu);
    while (w->count == w->cap && !w->failed)
        pthread_cond_wait(&w->not_full, &w->mu);
    if (w->failed) {
        if (err)
            *err = w->thread_err;
        pthread_mutex_unlock(&w->mu);
        return w->thread_err.code;
    }
    uint8_t **slot = &w->slots[(w->head + w->count) % w->cap];
    pthread_mutex_unlock(&w->mu);

    size_t row = (size_t)w->def.width * 4;
    if (swap && frame->stride == row) {
        /* The image's buffer becomes the slot and the free slot's buffer the image's: both are
         * width * height * 4 bytes from malloc (nt_image_create), so either side frees either. */
        uint8_t *mine = *slot;
        *slot = swap->pixels;
        swap->pixels = mine;
    } else if (frame->stride == row) {
        memcpy(*slot, frame->pixels, w->frame_bytes);
    } else {
        for (int y = 0; y < frame->height; y++)
            memcpy(*slot + (size_t)y * row, nt_image_row(frame, y), row);
    }

    pthread_mutex_lock(&w->mu);
    w->count++;
    pthread_cond_signal(&w->not_empty);
    pthread_mutex_unlock(&w->mu);
    return NT_OK;
}

nt_result nt_video_writer_add(nt_video_writer *w, const nt_image *frame, nt_error *err)
{
    return writer_add(w, frame, NULL, err);
}

nt_result nt_video_writer_add_swap(nt_video_writer *w, nt_image *frame, nt_error *err)
{
    return writer_add(w, frame, frame, err);
}

static void stop_thread(nt_video_writer *w, bool abort)
{
    if (!w->thread_running)
        return;
    pthread_mutex_lock(&w->mu);
    w->closing = true;
    if (abort)
        w->aborting = true;
    pthread_cond_signal(&w->not_empty);
    pthread_mutex_unlock(&w->mu);
    pthread_join(w->thread, NULL);
    w->thread_running = false;
}

nt_result nt_video_writer_finish(nt_video_writer *w, nt_error *err)
{
    if (!w || w->done)
        return nt_error_set(err, NT_ERR_INTERNAL, "video writer: finish called twice");
    w->done = true;
    stop_thread(w, false);
    if (w->failed) {
        if (err)
            *err = w->thread_err;
        return w->thread_err.code;
    }
    nt_result r = nt_encoder_finish(w->enc, err);
    if (r != NT_OK)
        return r;
    if (w->format != NT_VIDEO_PNG_SEQUENCE) {
        r = w->target.direct ? nt_output_copy_to(w->tmp, &w->target, w->path, err)
                             : nt_atomic_rename(w->tmp, w->target.path, err);
        w->tmp[0] = '\0';
        if (r != NT_OK)
            return r;
    }
    w->success = true;
    return NT_OK;
}

long nt_video_writer_stale_removed(const nt_video_writer *w)
{
    return w ? nt_encoder_stale_removed(w->enc) : 0;
}

void nt_video_writer_destroy(nt_video_writer *w)
{
    if (!w)
        return;
    stop_thread(w, true);
    /* Not finished successfully: the encoder removes its temp file or the frames it wrote. */
    nt_encoder_destroy(w->enc);
    if (w->success) {
        /* already renamed; nothing to remove */
    } else if (w->tmp[0] && w->format != NT_VIDEO_PNG_SEQUENCE) {
        remove(w->tmp);
    }
    if (w->slots)
        for (int i = 0; i < w->cap; i++)
            free(w->slots[i]);
    free(w->slots);
    pthread_cond_destroy(&w->not_full);
    pthread_cond_destroy(&w->not_empty);
    pthread_mutex_destroy(&w->mu);
    free(w);
}
