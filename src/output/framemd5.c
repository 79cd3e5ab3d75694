/* nutate render --framemd5: per-frame MD5 lines, FFmpeg framemd5 style (see nutate/framemd5.h). */
#include "nutate/framemd5.h"

#include <errno.h>
#include <inttypes.h>
#include <string.h>
#include <stdlib.h>

#include "av_api.h"

#include "nutate/atomic_file.h"

struct nt_framemd5 {
    nt_atomic_file file;
    int fps_num, fps_den;
    int width, height; /* px, of the first frame; 0 before it */
    int64_t index;     /* frames written */
    int64_t first;     /* the dts / pts of the first (a chunk's global frame index) */
};

nt_result nt_framemd5_set_first_frame(nt_framemd5 *f, long first, nt_error *err)
{
    if (!f || first < 0 || f->index > 0)
        return nt_error_set(err, NT_ERR_INPUT, "nt_framemd5_set_first_frame: %s",
                            !f          ? "NULL file"
                            : first < 0 ? "a negative frame"
                                        : "after the first frame");
    f->first = first;
    return NT_OK;
}

void nt_framemd5_hash(const nt_image *frame, char hex[33])
{
    if (!frame || !hex)
        return;
    /* Without FFmpeg (nt_framemd5_open reports that) the sum stays zero. */
    struct AVMD5 *md5 = nt_av_load(NULL) == NT_OK ? nt_av.av_md5_alloc() : NULL;
    uint8_t sum[16] = { 0 };
    if (md5) {
        nt_av.av_md5_init(md5);
        for (int y = 0; y < frame->height; y++)
            nt_av.av_md5_update(md5, nt_image_row(frame, y), (size_t)frame->width * 4);
        nt_av.av_md5_final(md5, sum);
        nt_av.av_free(md5);
    }
    for (int i = 0; i < 16; i++)
        snprintf(hex + 2 * i, 3, "%02x", sum[i]);
}

nt_result nt_framemd5_open(const char *path, int fps_num, int fps_den, nt_framemd5 **out, nt_error *err)
{
    if (!path || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_framemd5_open: %s is NULL", !path ? "path" : "out");
    *out = NULL;
    if (fps_num <= 0 || fps_den <= 0)
        return nt_error_set(err, NT_ERR_INPUT, "%s: frame rate %d/%d must be positive", path, fps_num, fps_den);
    nt_result loaded = nt_av_load(err); /* the MD5 is FFmpeg's */
    if (loaded != NT_OK)
        return loaded;
    nt_framemd5 *f = calloc(1, sizeof *f);
    if (!f)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", path);
    nt_result r = nt_atomic_file_open(&f->file, path, err);
    if (r != NT_OK) {
        free(f);
        return r;
    }
    f->fps_num = fps_num;
    f->fps_den = fps_den;
    *out = f;
    return NT_OK;
}

nt_result nt_framemd5_add(nt_framemd5 *f, const nt_image *frame, nt_error *err)
{
    if (!f || !frame)
        return nt_error_set(err, NT_ERR_INPUT, "nt_framemd5_add: %s is NULL", !f ? "f" : "frame");
    if (f->index == 0) {
        f->width = frame->width;
        f->height = frame->height;
        /* The header of libavformat's framehash muxer (hashenc.c), version 2. */
        fprintf(f->file.fp,
                "#format: frame checksums\n#version: 2\n#hash: MD5\n"
                "#tb 0: %d/%d\n#media_type 0: video\n#codec_id 0: rawvideo\n"
                "#dimensions 0: %dx%d\n#sar 0: 1/1\n"
                "#stream#, dts,        pts, duration,     size, hash\n",
                f->fps_den, f->fps_num, f->width, f->height);
    } else if (frame->width != f->width || frame->height != f->height) {
        return nt_error_set(err, NT_ERR_INPUT, "%s: frame %" PRId64 " is %dx%d, the first was %dx%d", f->file.path,
                            f->index, frame->width, frame->height, f->width, f->height);
    }
    char hex[33];
    nt_framemd5_hash(frame, hex);
    long long size = (long long)frame->width * frame->height * 4;
    /* "%d, %10"PRId64", %10"PRId64", %8"PRId64", %8d, " then the hash, as hashenc.c. */
    errno = 0;
    if (fprintf(f->file.fp, "0, %10" PRId64 ", %10" PRId64 ", %8d, %8lld, %s\n", f->first + f->index,
                f->first + f->index, 1, size, hex) < 0)
        return nt_error_set(err, NT_ERR_IO, "%s: write failed: %s", f->file.path, strerror(errno ? errno : EIO));
    f->index++;
    return NT_OK;
}

nt_result nt_framemd5_close(nt_framemd5 *f, nt_error *err)
{
    if (!f)
        return NT_OK;
    nt_result r = nt_atomic_file_commit(&f->file, err);
    free(f);
    return r;
}

void nt_framemd5_abort(nt_framemd5 *f)
{
    if (!f)
        return;
    nt_atomic_file_abort(&f->file);
    free(f);
}
