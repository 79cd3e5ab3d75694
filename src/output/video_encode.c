/* nutate — the encoder back ends behind the video writer: libavcodec + libavformat for MP4
 * (H.264), WebM (VP9) and GIF, and nt_png_write for a numbered PNG sequence.
 *
 * Choices, and why:
 * - H.264: libx264, yuv420p (what every player decodes), crf 18 (visually lossless for
 *   rendered content), preset from the def (default "veryfast", see below), x264's own
 *   threads (auto: frame threads on every core, beside the render thread). yuv420p needs even sizes and
 *   H.264 cannot crop a single pixel in 4:2:0 (its crop unit is 2 px), so an odd width or
 *   height is padded to even by repeating the last column / row: a 65x47 request gives a
 *   66x48 video whose extra column and row copy their neighbours.
 * - The default preset. Measured on the default animation (direct-vs-retrograde, 150 frames
 *   1280x720, 2 cores), each preset at crf 18 against a lossless FFV1 reference of the same
 *   RGBA frames (`nutate compare --json`; PSNR over RGB, worst frame / mean; SSIM on luma,
 *   worst frame); x264 CPU = user CPU seconds of the whole encode less that of decoding alone:
 *       preset      x264 CPU   size     PSNR worst/mean   SSIM worst
 *       medium      2.6 s      508 kB   38.06 / 38.79 dB  0.99468
 *       fast        2.3 s      515 kB   38.02 / 38.78 dB  0.99467
 *       faster      2.2 s      514 kB   37.82 / 38.56 dB  0.99449
 *       veryfast    1.3 s      510 kB   37.53 / 38.28 dB  0.99405
 *       superfast   1.05 s    1203 kB   38.31 / 39.00 dB  0.99491
 *       (lossless 4:2:0, crf 0: 38.87 / 39.63 dB, 0.99626: the ceiling chroma subsampling sets)
 *   veryfast is the knee: half the CPU of medium for the same file size and 0.5 dB less,
 *   a loss smaller than the 4:2:0 subsampling's own (0.8 dB below medium's figure is the
 *   ceiling) and invisible on this content (dark smooth background, thin lines, text);
 *   fast/faster save only 10-20 % and superfast doubles the file. When the encoder shares two
 *   cores with llvmpipe, its CPU is frame time: `render` runs ~15 % faster. Whoever wants
 *   medium's last half dB asks for --preset medium (or --crf 16 with veryfast: 37.89 / 38.62 dB,
 *   0.99460, 619 kB, still half medium's CPU).
 * - VP9: libvpx-vp9, constant quality (crf 32 with b=0), deadline "good" with cpu-used 5 (the
 *   fastest "good" setting) and row-mt. Measured by bench_encode at 1280x720 on 2 cores:
 *   ~40-55 ms/frame; "realtime" (cpu-used 6-8) is ~7 ms/frame but makes files 1.5-2x larger at
 *   the same crf, a poor trade for a file meant to be kept. VP9 codes odd sizes natively, so
 *   no padding.
 * - GIF: the fixed 6x7x6 palette with ordered dithering (gif_palette.c); frame delays come from
 *   the pts in the muxer's 1/100 s time base; the muxer's loop=0 (forever).
 * - Colour: frames are sRGB; RGB->YUV with BT.709 coefficients to limited ("MPEG") range, and
 *   the stream is tagged BT.709 primaries / transfer / matrix, limited range, so players do not
 *   guess BT.601. The conversion is nt_rgba_to_yuv420 (yuv420.c): libswscale's bilinear 4:2:0
 *   at a quarter of its CPU.
 * - Time: encoder time base 1/fps, pts = frame index, every packet lasts one frame (so the
 *   last frame has a duration and ffprobe reports frames / fps as the duration). */
#include "output_internal.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "av_api.h"

#include "nutate/png.h"

#define NT_VIDEO_DEFAULT_PRESET "veryfast" /* see "The default preset" above */

struct nt_encoder {
    nt_video_format format;
    int width, height;         /* px, of the input frames */
    int enc_width, enc_height; /* px, as encoded (even for H.264) */
    char target[4096];
    char tmp[4096];
    bool finished;

    /* libav* outputs */
    AVFormatContext *fmt;
    AVCodecContext *enc;
    AVStream *stream;
    AVFrame *frame;
    AVPacket *pkt;
    int32_t *yuv_scratch; /* nt_rgba_to_yuv420's row of sums, 2 * enc_width */
    uint8_t *pad;         /* RGBA scratch for odd sizes padded to even */
    bool file_open;       /* fmt->pb opened: the temp file exists */
    bool header_written;
    int64_t next_pts;

    /* PNG sequence */
    nt_png_sequence *seq;
    long stale_removed;
};

static nt_result av_fail(nt_error *err, nt_result code, const char *target, const char *what, int av)
{
    char buf[256];
    return nt_error_set(err, code, "%s: %s: %s", target, what, nt_output_av_err(av, buf, sizeof buf));
}

static nt_result open_av(nt_encoder *e, const nt_video_def *def, nt_error *err)
{
    const char *muxer = e->format == NT_VIDEO_MP4 ? "mp4" : e->format == NT_VIDEO_WEBM ? "webm" : "gif";
    const char *codec = e->format == NT_VIDEO_MP4 ? "libx264" : e->format == NT_VIDEO_WEBM ? "libvpx-vp9" : "gif";
    enum AVPixelFormat pix = e->format == NT_VIDEO_GIF ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
    int ret;

    nt_video_encoded_size(e->format, e->width, e->height, &e->enc_width, &e->enc_height);

    /* The temp name has no extension: name the muxer. */
    ret = nt_av.avformat_alloc_output_context2(&e->fmt, NULL, muxer, e->tmp);
    if (ret < 0 || !e->fmt)
        return av_fail(err, NT_ERR_ENCODE, e->target, "cannot create the muxer", ret);
    const AVCodec *c = nt_av.avcodec_find_encoder_by_name(codec);
    if (!c)
        return nt_error_set(err, NT_ERR_ENCODE, "%s: this FFmpeg has no %s encoder", e->target, codec);
    e->stream = nt_av.avformat_new_stream(e->fmt, NULL);
    e->enc = nt_av.avcodec_alloc_context3(c);
    e->frame = nt_av.av_frame_alloc();
    e->pkt = nt_av.av_packet_alloc();
    if (!e->stream || !e->enc || !e->frame || !e->pkt)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", e->target);

    AVCodecContext *enc = e->enc;
    enc->width = e->enc_width;
    enc->height = e->enc_height;
    enc->pix_fmt = pix;
    enc->time_base = (AVRational){ 1, def->fps };
    enc->framerate = (AVRational){ def->fps, 1 };
    enc->sample_aspect_ratio = (AVRational){ 1, 1 };
    if (def->part)
        enc->max_b_frames = 0; /* parts join by stream copy: dts must run on across them */
    if (pix == AV_PIX_FMT_YUV420P) {
        enc->color_primaries = AVCOL_PRI_BT709;
        enc->color_trc = AVCOL_TRC_BT709;
        enc->colorspace = AVCOL_SPC_BT709;
        enc->color_range = AVCOL_RANGE_MPEG;
    }
    if (e->fmt->oformat->flags & AVFMT_GLOBALHEADER)
        enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

    char crf[16];
    if (e->format == NT_VIDEO_MP4) {
        snprintf(crf, sizeof crf, "%d", def->lossless ? 0 : def->crf > 0 ? def->crf : 18);
        nt_av.av_opt_set(enc->priv_data, "crf", crf, 0);
        ret = nt_av.av_opt_set(enc->priv_data, "preset", def->preset ? def->preset : NT_VIDEO_DEFAULT_PRESET, 0);
        if (ret < 0)
            return nt_error_set(err, NT_ERR_INPUT, "%s: unknown x264 preset \"%s\"", e->target, def->preset);
    } else if (e->format == NT_VIDEO_WEBM) {
        snprintf(crf, sizeof crf, "%d", def->lossless ? 0 : def->crf > 0 ? def->crf : 32);
        enc->bit_rate = 0;
        nt_av.av_opt_set(enc->priv_data, "crf", crf, 0);
        nt_av.av_opt_set(enc->priv_data, "deadline", "good", 0);
        nt_av.av_opt_set_int(enc->priv_data, "cpu-used", 5, 0);
        nt_av.av_opt_set_int(enc->priv_data, "row-mt", 1, 0);
        enc->thread_count = 0; /* auto */
    }

    ret = nt_av.avcodec_open2(enc, c, NULL);
    if (ret < 0)
        return av_fail(err, NT_ERR_ENCODE, e->target, "cannot open the encoder", ret);
    ret = nt_av.avcodec_parameters_from_context(e->stream->codecpar, enc);
    if (ret < 0)
        return av_fail(err, NT_ERR_ENCODE, e->target, "encoder parameters", ret);
    e->stream->time_base = enc->time_base;
    e->stream->avg_frame_rate = enc->framerate;

    e->frame->format = pix;
    e->frame->width = e->enc_width;
    e->frame->height = e->enc_height;
    ret = nt_av.av_frame_get_buffer(e->frame, 0);
    if (ret < 0)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory for a frame", e->target);

    if (pix == AV_PIX_FMT_YUV420P) {
        e->yuv_scratch = malloc((size_t)e->enc_width * 2 * sizeof *e->yuv_scratch);
        if (!e->yuv_scratch)
            return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", e->target);
        if (e->enc_width != e->width || e->enc_height != e->height) {
            e->pad = malloc((size_t)e->enc_width * (size_t)e->enc_height * 4);
            if (!e->pad)
                return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", e->target);
        }
    }

    if (e->format == NT_VIDEO_MP4)
        nt_av.av_opt_set(e->fmt->priv_data, "movflags", "+faststart", 0);
    if (e->format == NT_VIDEO_GIF)
        nt_av.av_opt_set_int(e->fmt->priv_data, "loop", 0, 0);

    ret = nt_av.avio_open(&e->fmt->pb, e->tmp, AVIO_FLAG_WRITE);
    if (ret < 0)
        return av_fail(err, NT_ERR_INPUT, e->target, "cannot write", ret);
    e->file_open = true;
    ret = nt_av.avformat_write_header(e->fmt, NULL);
    if (ret < 0)
        return av_fail(err, NT_ERR_ENCODE, e->target, "cannot write the header", ret);
    e->header_written = true;
    return NT_OK;
}

nt_result nt_encoder_open(const nt_video_def *def, nt_video_format format, const char *target, const char *tmp,
                          nt_encoder **out, nt_error *err)
{
    *out = NULL;
    /* A PNG sequence is written with libpng: it needs no FFmpeg, nor does its destroy. */
    if (format != NT_VIDEO_PNG_SEQUENCE) {
        nt_result loaded = nt_output_av_init(err);
        if (loaded != NT_OK)
            return loaded;
    }
    nt_encoder *e = calloc(1, sizeof *e);
    if (!e)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    e->format = format;
    e->width = def->width;
    e->height = def->height;
    snprintf(e->target, sizeof e->target, "%s", target);
    snprintf(e->tmp, sizeof e->tmp, "%s", tmp ? tmp : "");
    e->next_pts = def->first_frame;
    nt_result r = format == NT_VIDEO_PNG_SEQUENCE
                      ? nt_png_sequence_open(def->path, def->first_frame, def->part, &e->seq, err)
                      : open_av(e, def, err);
    if (r != NT_OK) {
        nt_encoder_destroy(e);
        return r;
    }
    *out = e;
    return NT_OK;
}

/* Sends one frame (NULL: flush) and writes every packet the encoder has ready. */
static nt_result encode(nt_encoder *e, AVFrame *frame, nt_error *err)
{
    int ret = nt_av.avcodec_send_frame(e->enc, frame);
    if (ret < 0)
        return av_fail(err, NT_ERR_ENCODE, e->target, "encoding failed", ret);
    for (;;) {
        ret = nt_av.avcodec_receive_packet(e->enc, e->pkt);
        if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF)
            return NT_OK;
        if (ret < 0)
            return av_fail(err, NT_ERR_ENCODE, e->target, "encoding failed", ret);
        if (e->pkt->duration <= 0)
            e->pkt->duration = 1; /* one frame, in the encoder's 1/fps time base */
        nt_av.av_packet_rescale_ts(e->pkt, e->enc->time_base, e->stream->time_base);
        e->pkt->stream_index = e->stream->index;
        ret = nt_av.av_interleaved_write_frame(e->fmt, e->pkt); /* takes the packet's reference */
        if (ret < 0)
            return av_fail(err, NT_ERR_IO, e->target, "cannot write", ret);
    }
}

/* rgba (width x height) -> rgba (enc_width x enc_height), repeating the last column / row. */
static const uint8_t *pad_even(nt_encoder *e, const uint8_t *rgba, size_t stride)
{
    size_t out_stride = (size_t)e->enc_width * 4;
    for (int y = 0; y < e->enc_height; y++) {
        const uint8_t *src = rgba + (size_t)(y < e->height ? y : e->height - 1) * stride;
        uint8_t *dst = e->pad + (size_t)y * out_stride;
        memcpy(dst, src, (size_t)e->width * 4);
        if (e->enc_width > e->width)
            memcpy(dst + (size_t)e->width * 4, src + (size_t)(e->width - 1) * 4, 4);
    }
    return e->pad;
}

nt_result nt_encoder_write(nt_encoder *e, const uint8_t *rgba, size_t stride, nt_error *err)
{
    if (e->format == NT_VIDEO_PNG_SEQUENCE) {
        nt_image img = { .width = e->width, .height = e->height, .stride = stride, .pixels = (uint8_t *)rgba };
        return nt_png_sequence_write(e->seq, &img, err);
    }
    int ret = nt_av.av_frame_make_writable(e->frame); /* the encoder may still hold the last one */
    if (ret < 0)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory for a frame", e->target);
    if (e->format == NT_VIDEO_GIF) {
        nt_gif_quantize(rgba, stride, e->width, e->height, e->frame->data[0], (size_t)e->frame->linesize[0]);
        nt_gif_palette((uint32_t *)e->frame->data[1]);
    } else {
        if (e->pad) {
            rgba = pad_even(e, rgba, stride);
            stride = (size_t)e->enc_width * 4;
        }
        nt_rgba_to_yuv420(rgba, stride, e->enc_width, e->enc_height, e->frame->data, e->frame->linesize,
                          e->yuv_scratch);
        e->frame->color_primaries = AVCOL_PRI_BT709;
        e->frame->color_trc = AVCOL_TRC_BT709;
        e->frame->colorspace = AVCOL_SPC_BT709;
        e->frame->color_range = AVCOL_RANGE_MPEG;
    }
    e->frame->pts = e->next_pts++;
    return encode(e, e->frame, err);
}

nt_result nt_encoder_finish(nt_encoder *e, nt_error *err)
{
    if (e->format == NT_VIDEO_PNG_SEQUENCE) {
        nt_result r = nt_png_sequence_commit(e->seq, &e->stale_removed, err);
        e->finished = r == NT_OK;
        return r;
    }
    nt_result r = encode(e, NULL, err);
    if (r != NT_OK)
        return r;
    /* The trailer is written once, whatever it returns: a second av_write_trailer after a
     * failed one (destroy's, below) touches what the first freed. */
    e->header_written = false;
    int ret = nt_av.av_write_trailer(e->fmt); /* with +faststart, moves moov ahead of mdat here */
    if (ret < 0)
        return av_fail(err, NT_ERR_IO, e->target, "cannot finish the file", ret);
    ret = nt_av.avio_closep(&e->fmt->pb);
    e->file_open = false;
    if (ret < 0)
        return av_fail(err, NT_ERR_IO, e->target, "cannot close the file", ret);
    e->finished = true;
    return NT_OK;
}

void nt_encoder_destroy(nt_encoder *e)
{
    if (!e)
        return;
    if (e->format != NT_VIDEO_PNG_SEQUENCE) {
        if (e->fmt) {
            /* FFmpeg 5.1's GIF muxer frees the packet it holds back only in its trailer (it has
             * no deinit): write one into the doomed temp file rather than leak it (only when
             * finish has not: header_written is cleared before its trailer). */
            if (e->header_written && e->format == NT_VIDEO_GIF)
                nt_av.av_write_trailer(e->fmt);
            if (e->file_open)
                nt_av.avio_closep(&e->fmt->pb);
            nt_av.avformat_free_context(e->fmt);
        }
        nt_av.avcodec_free_context(&e->enc);
        nt_av.av_frame_free(&e->frame);
        nt_av.av_packet_free(&e->pkt);
    }
    free(e->pad);
    free(e->yuv_scratch);
    nt_png_sequence_destroy(e->seq); /* not committed: its temporary directory goes */
    if (!e->finished && e->format != NT_VIDEO_PNG_SEQUENCE && e->tmp[0])
        remove(e->tmp);
    free(e);
}

long nt_encoder_stale_removed(const nt_encoder *e)
{
    return e ? e->stale_removed : 0;
}
