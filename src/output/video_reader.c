/* nutate — reading videos back frame by frame as RGBA8 (for compare and the tests).
 * The decode loop is FFmpeg's send/receive state machine: receive until EAGAIN, then feed the
 * next packet of our stream; at the end of the file send NULL once (drain) and receive until
 * AVERROR_EOF. */
#include "nutate/video_reader.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "av_api.h"
#include "output_internal.h"

struct nt_video_reader {
    char path[4096];
    AVFormatContext *fmt;
    AVCodecContext *dec;
    int stream;
    AVPacket *pkt;
    AVFrame *frame;
    struct SwsContext *sws;
    AVFrame *rgba; /* swscale's output, rows padded and aligned (see convert) */
    int sws_w, sws_h, sws_fmt, sws_cs, sws_range;
    bool draining; /* NULL packet sent */
    bool at_end;
    nt_video_info info;
};

static nt_result av_fail(nt_error *err, const char *path, const char *what, int av)
{
    char buf[256];
    return nt_error_set(err, NT_ERR_INPUT, "%s: %s: %s", path, what, nt_output_av_err(av, buf, sizeof buf));
}

nt_result nt_video_reader_open(const char *path, nt_video_reader **out, nt_error *err)
{
    if (!path || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_video_reader_open: %s is NULL", !path ? "path" : "out");
    return nt_video_reader_open_limit(path, 0, out, err);
}

nt_result nt_video_reader_open_limit(const char *path, long long max_pixels, nt_video_reader **out, nt_error *err)
{
    if (!path || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_video_reader_open_limit: %s is NULL", !path ? "path" : "out");
    *out = NULL;
    nt_result loaded = nt_output_av_init(err);
    if (loaded != NT_OK)
        return loaded;
    nt_video_reader *r = calloc(1, sizeof *r);
    if (!r)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    snprintf(r->path, sizeof r->path, "%s", path);
    r->sws_fmt = -1;
    nt_result res = NT_OK;
    int ret = nt_av.avformat_open_input(&r->fmt, path, NULL, NULL);
    if (ret < 0) {
        res = av_fail(err, path, "cannot open as a video", ret);
        goto fail;
    }
    /* Most demuxers know the frame size from the container's header; checked here, before
     * find_stream_info decodes a first frame of whatever size the header claims. */
    for (unsigned k = 0; max_pixels > 0 && k < r->fmt->nb_streams; k++) {
        const AVCodecParameters *par = r->fmt->streams[k]->codecpar;
        long long px = (long long)par->width * par->height;
        if (par->codec_type == AVMEDIA_TYPE_VIDEO && px > max_pixels) {
            res = nt_error_set(err, NT_ERR_INPUT,
                               "%s: %dx%d frames are %lld pixels, over the limit of %lld "
                               "(--no-limits to go beyond)",
                               path, par->width, par->height, px, max_pixels);
            goto fail;
        }
    }
    ret = nt_av.avformat_find_stream_info(r->fmt, NULL);
    if (ret < 0) {
        res = av_fail(err, path, "cannot read the stream information", ret);
        goto fail;
    }
    const AVCodec *codec = NULL;
    ret = nt_av.av_find_best_stream(r->fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
    if (ret < 0 || !codec) {
        res = nt_error_set(err, NT_ERR_INPUT, "%s: no video stream that this FFmpeg can decode", path);
        goto fail;
    }
    r->stream = ret;
    AVStream *st = r->fmt->streams[r->stream];
    r->dec = nt_av.avcodec_alloc_context3(codec);
    r->pkt = nt_av.av_packet_alloc();
    r->frame = nt_av.av_frame_alloc();
    if (!r->dec || !r->pkt || !r->frame) {
        res = nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", path);
        goto fail;
    }
    ret = nt_av.avcodec_parameters_to_context(r->dec, st->codecpar);
    if (ret >= 0)
        ret = nt_av.avcodec_open2(r->dec, codec, NULL);
    if (ret < 0) {
        res = av_fail(err, path, "cannot open the decoder", ret);
        goto fail;
    }

    nt_video_info *info = &r->info;
    info->width = st->codecpar->width;
    info->height = st->codecpar->height;
    AVRational fr = st->avg_frame_rate.num > 0 ? st->avg_frame_rate : st->r_frame_rate;
    if (fr.num > 0 && fr.den > 0) {
        info->fps_num = fr.num;
        info->fps_den = fr.den;
    } else {
        info->fps_num = 0;
        info->fps_den = 1;
    }
    if (st->duration > 0 && st->time_base.den > 0)
        info->duration = (double)st->duration * av_q2d(st->time_base);
    else if (r->fmt->duration > 0)
        info->duration = (double)r->fmt->duration / AV_TIME_BASE;
    info->frame_count = st->nb_frames > 0 ? st->nb_frames : 0;
    snprintf(info->codec, sizeof info->codec, "%s", codec->name);
    *out = r;
    return NT_OK;
fail:
    nt_video_reader_destroy(r);
    return res;
}

const nt_video_info *nt_video_reader_info(const nt_video_reader *r)
{
    return r ? &r->info : NULL;
}

/* The swscale matrix for a frame's tagged colour space. Untagged (or tagged with something
 * swscale has no matrix for) is BT.601, as FFmpeg itself decodes it (vf_scale's "auto" matrix
 * goes through sws_getCoefficients, whose SWS_CS_DEFAULT is BT.601): `ffmpeg -i x.mp4 ... -c:v
 * libx264` from RGB frames writes BT.601 and tags nothing, and nutate tags what it writes. */
static int sws_colorspace(enum AVColorSpace cs)
{
    switch (cs) {
    case AVCOL_SPC_BT709: return SWS_CS_ITU709;
    case AVCOL_SPC_FCC: return SWS_CS_FCC;
    case AVCOL_SPC_SMPTE240M: return SWS_CS_SMPTE240M;
    case AVCOL_SPC_BT2020_NCL:
    case AVCOL_SPC_BT2020_CL: return SWS_CS_BT2020;
    default: return SWS_CS_ITU601; /* BT470BG, SMPTE170M, unspecified */
    }
}

static nt_result convert(nt_video_reader *r, nt_image *img, nt_error *err)
{
    AVFrame *f = r->frame;
    if (img->pixels == NULL || img->width != f->width || img->height != f->height) {
        nt_image_destroy(img);
        nt_result res = nt_image_create(img, f->width, f->height, err);
        if (res != NT_OK)
            return res;
    }
    const AVPixFmtDescriptor *desc = nt_av.av_pix_fmt_desc_get(f->format);
    bool yuv = desc && !(desc->flags & AV_PIX_FMT_FLAG_RGB) && !(desc->flags & AV_PIX_FMT_FLAG_PAL) &&
               desc->nb_components >= 3;
    int cs = sws_colorspace(f->colorspace);
    /* Full range when tagged so, or for the "J" formats that imply it. */
    int range = f->color_range == AVCOL_RANGE_JPEG || f->format == AV_PIX_FMT_YUVJ420P ||
                f->format == AV_PIX_FMT_YUVJ422P || f->format == AV_PIX_FMT_YUVJ444P;
    if (!r->sws || r->sws_w != f->width || r->sws_h != f->height || r->sws_fmt != f->format || r->sws_cs != cs ||
        r->sws_range != range) {
        nt_av.sws_freeContext(r->sws);
        /* The flags FFmpeg's own decode uses (ffmpeg's auto-inserted scale filter: bicubic, no
         * accurate_rnd, no full_chroma_int), so that RGB from here equals `ffmpeg -i X -pix_fmt
         * rgba`: for yuv420p/422p with an even height swscale then takes its unscaled yuv2rgb
         * path, which gives each chroma sample to its 2x2 (2x1) block of pixels. SWS_ACCURATE_RND
         * (as this file had) disables that path: the generic scaler interpolates the chroma
         * (bilinear, centre-sited), which blends the colours across every sharp edge and, with
         * clipping at saturated edges, differed from FFmpeg by up to 251 levels (PSNR 22 dB on
         * testsrc2; flat areas agreed within 2). Checked by tests/test_video_colour.c. */
        r->sws = nt_av.sws_getContext(f->width, f->height, f->format, f->width, f->height, AV_PIX_FMT_RGBA, SWS_BICUBIC,
                                      NULL, NULL, NULL);
        if (!r->sws)
            return nt_error_set(err, NT_ERR_INPUT, "%s: cannot convert pixel format %s to RGBA", r->path,
                                desc ? desc->name : "?");
        if (yuv) {
            /* inv_table: the source YUV's YUV->RGB matrix, srcRange 1 = full ("JPEG") / 0 =
             * limited ("MPEG"); table and dstRange describe the destination, ignored for RGB. */
            const int *coef = nt_av.sws_getCoefficients(cs);
            nt_av.sws_setColorspaceDetails(r->sws, coef, range, coef, 1, 0, 1 << 16, 1 << 16);
        }
        /* swscale's unscaled yuv2rgb (SIMD) writes whole groups of 8 pixels per row: into rows of
         * exactly width * 4 bytes, a width not a multiple of 8 spills into the next row and past
         * the end of the image (measured: 66x48 came back 21 dB off, and the last row overran).
         * So it writes into a frame of av_frame_get_buffer's padded, 64-byte aligned rows, as
         * FFmpeg's filters do, and the rows are copied out. */
        nt_av.av_frame_free(&r->rgba);
        r->rgba = nt_av.av_frame_alloc();
        if (!r->rgba)
            return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", r->path);
        r->rgba->format = AV_PIX_FMT_RGBA;
        r->rgba->width = f->width;
        r->rgba->height = f->height;
        if (nt_av.av_frame_get_buffer(r->rgba, 64) < 0)
            return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory for a frame", r->path);
        r->sws_w = f->width;
        r->sws_h = f->height;
        r->sws_fmt = f->format;
        r->sws_cs = cs;
        r->sws_range = range;
    }
    nt_av.sws_scale(r->sws, (const uint8_t *const *)f->data, f->linesize, 0, f->height, r->rgba->data,
                    r->rgba->linesize);
    for (int y = 0; y < img->height; y++)
        memcpy(nt_image_row(img, y), r->rgba->data[0] + (size_t)y * (size_t)r->rgba->linesize[0],
               (size_t)img->width * 4);
    if (!desc || !(desc->flags & AV_PIX_FMT_FLAG_ALPHA)) {
        if (!(desc && (desc->flags & AV_PIX_FMT_FLAG_PAL)))
            for (int y = 0; y < img->height; y++) {
                uint8_t *p = nt_image_row(img, y);
                for (int x = 0; x < img->width; x++)
                    p[4 * x + 3] = 255;
            }
    }
    return NT_OK;
}

nt_result nt_video_reader_next(nt_video_reader *r, nt_image *img, bool *eof, nt_error *err)
{
    if (!r || !img || !eof)
        return nt_error_set(err, NT_ERR_INPUT, "nt_video_reader_next: %s is NULL", !r ? "r" : !img ? "img" : "eof");
    *eof = false;
    if (r->at_end) {
        *eof = true;
        return NT_OK;
    }
    for (;;) {
        int ret = nt_av.avcodec_receive_frame(r->dec, r->frame);
        if (ret >= 0) {
            nt_result res = convert(r, img, err);
            nt_av.av_frame_unref(r->frame);
            return res;
        }
        if (ret == AVERROR_EOF) {
            r->at_end = true;
            *eof = true;
            return NT_OK;
        }
        if (ret != AVERROR(EAGAIN))
            return av_fail(err, r->path, "decoding failed", ret);
        if (r->draining) { /* EAGAIN after the drain: nothing more will come */
            r->at_end = true;
            *eof = true;
            return NT_OK;
        }
        /* The decoder wants input: the next packet of our stream, or the drain signal. */
        for (;;) {
            ret = nt_av.av_read_frame(r->fmt, r->pkt);
            if (ret < 0) {
                if (ret != AVERROR_EOF && !(r->fmt->pb && nt_av.avio_feof(r->fmt->pb)))
                    return av_fail(err, r->path, "cannot read", ret);
                nt_av.avcodec_send_packet(r->dec, NULL);
                r->draining = true;
                break;
            }
            if (r->pkt->stream_index != r->stream) {
                nt_av.av_packet_unref(r->pkt);
                continue;
            }
            ret = nt_av.avcodec_send_packet(r->dec, r->pkt);
            nt_av.av_packet_unref(r->pkt);
            if (ret < 0 && ret != AVERROR(EAGAIN) && ret != AVERROR_INVALIDDATA)
                return av_fail(err, r->path, "decoding failed", ret);
            break;
        }
    }
}

void nt_video_reader_destroy(nt_video_reader *r)
{
    if (!r)
        return;
    nt_av.sws_freeContext(r->sws);
    nt_av.av_frame_free(&r->rgba);
    nt_av.av_frame_free(&r->frame);
    nt_av.av_packet_free(&r->pkt);
    nt_av.avcodec_free_context(&r->dec);
    nt_av.avformat_close_input(&r->fmt);
    free(r);
}
