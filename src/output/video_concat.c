/* nutate — joining the chunks of one render without re-encoding (see nutate/video.h,
 * nt_video_concat): every part is read through, its codec parameters held against the first
 * part's and its time span against the one before, and only then are the packets copied, in
 * order, to a temporary beside the output that is renamed into place. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "av_api.h"
#include "output_internal.h"

#include "nutate/atomic_file.h"
#include "nutate/video.h"

typedef struct part_info {
    AVFormatContext *in;
    int stream;
    AVRational tb;
    int64_t start, end; /* the span of pts, in tb: [first pts, last pts + duration) */
    long packets;
} part_info;

static nt_result open_part(const char *path, int index, part_info *p, nt_error *err)
{
    char buf[256];
    int ret = nt_av.avformat_open_input(&p->in, path, NULL, NULL);
    if (ret < 0)
        return nt_error_set(err, NT_ERR_INPUT, "part %d, %s: cannot read: %s", index, path,
                            nt_output_av_err(ret, buf, sizeof buf));
    if (nt_av.avformat_find_stream_info(p->in, NULL) < 0 ||
        (p->stream = nt_av.av_find_best_stream(p->in, AVMEDIA_TYPE_VIDEO, -1, -1, NULL, 0)) < 0 ||
        p->in->nb_streams != 1)
        return nt_error_set(err, NT_ERR_INPUT, "part %d, %s: not a video of one stream", index, path);
    p->tb = p->in->streams[p->stream]->time_base;
    return NT_OK;
}

/* Reads the part through for its span, checking that it begins with a keyframe. */
static nt_result scan_part(const char *path, int index, part_info *p, AVPacket *pkt, nt_error *err)
{
    bool first = true;
    p->start = p->end = 0;
    while (nt_av.av_read_frame(p->in, pkt) >= 0) {
        if (pkt->stream_index == p->stream && pkt->pts != AV_NOPTS_VALUE) {
            if (first && !(pkt->flags & AV_PKT_FLAG_KEY)) {
                nt_av.av_packet_unref(pkt);
                return nt_error_set(err, NT_ERR_INPUT,
                                    "part %d, %s: does not begin with a keyframe (render it "
                                    "with --frames or --chunk)",
                                    index, path);
            }
            int64_t end = pkt->pts + (pkt->duration > 0 ? pkt->duration : 1);
            p->start = first || pkt->pts < p->start ? pkt->pts : p->start;
            p->end = first || end > p->end ? end : p->end;
            first = false;
            p->packets++;
        }
        nt_av.av_packet_unref(pkt);
    }
    if (p->packets == 0)
        return nt_error_set(err, NT_ERR_INPUT, "part %d, %s: holds no frames", index, path);
    return NT_OK;
}

/* Why part b cannot follow part a (a's parameters are the join's), or NULL. */
static const char *mismatch(const AVStream *a, const AVStream *b)
{
    const AVCodecParameters *x = a->codecpar, *y = b->codecpar;
    if (x->codec_id != y->codec_id)
        return "another codec";
    if (x->width != y->width || x->height != y->height)
        return "another frame size";
    if (x->format != y->format)
        return "another pixel format";
    if (x->color_primaries != y->color_primaries || x->color_trc != y->color_trc || x->color_space != y->color_space ||
        x->color_range != y->color_range)
        return "other colour tags";
    if (a->avg_frame_rate.num * (int64_t)b->avg_frame_rate.den !=
        b->avg_frame_rate.num * (int64_t)a->avg_frame_rate.den)
        return "another frame rate";
    if (x->extradata_size != y->extradata_size ||
        (x->extradata_size > 0 && memcmp(x->extradata, y->extradata, (size_t)x->extradata_size) != 0))
        return "another codec configuration (encoder settings: crf, preset, B-frames)";
    return NULL;
}

static double seconds(int64_t ts, AVRational tb)
{
    return (double)ts * tb.num / tb.den;
}

static nt_result check_parts(const char *const *parts, int count, part_info *p, AVPacket *pkt, nt_error *err)
{
    for (int i = 0; i < count; i++) {
        if (open_part(parts[i], i + 1, &p[i], err) != NT_OK || scan_part(parts[i], i + 1, &p[i], pkt, err) != NT_OK)
            return err ? err->code : NT_ERR_INPUT;
        const char *why = i ? mismatch(p[0].in->streams[p[0].stream], p[i].in->streams[p[i].stream]) : NULL;
        if (why)
            return nt_error_set(err, NT_ERR_INPUT,
                                "part %d, %s: %s than part 1 (%s): parts must come from one "
                                "render with the same options",
                                i + 1, parts[i], why, parts[0]);
    }
    for (int i = 1; i < count; i++)
        if (nt_av.av_compare_ts(p[i].start, p[i].tb, p[i - 1].start, p[i - 1].tb) < 0)
            return nt_error_set(err, NT_ERR_INPUT,
                                "part %d, %s: starts at %.6g s, before part %d (%s, at %.6g s): "
                                "the wrong order",
                                i + 1, parts[i], seconds(p[i].start, p[i].tb), i, parts[i - 1],
                                seconds(p[i - 1].start, p[i - 1].tb));
    if (p[0].start != 0)
        return nt_error_set(err, NT_ERR_INPUT,
                            "part 1, %s: starts at %.6g s, not 0: the frames before it are "
                            "missing (a gap)",
                            parts[0], seconds(p[0].start, p[0].tb));
    for (int i = 1; i < count; i++) {
        int c = nt_av.av_compare_ts(p[i].start, p[i].tb, p[i - 1].end, p[i - 1].tb);
        if (c != 0)
            return nt_error_set(err, NT_ERR_INPUT, "part %d, %s: starts at %.6g s, %s part %d ends (%.6g s): %s", i + 1,
                                parts[i], seconds(p[i].start, p[i].tb), c > 0 ? "after" : "before", i,
                                seconds(p[i - 1].end, p[i - 1].tb), c > 0 ? "a gap" : "an overlap");
    }
    return NT_OK;
}

static nt_result copy_parts(const char *const *parts, int count, part_info *p, const char *tmp, const char *out,
                            nt_video_format format, AVPacket *pkt, nt_error *err)
{
    char buf[256];
    AVFormatContext *o = NULL;
    int ret = nt_av.avformat_alloc_output_context2(&o, NULL, format == NT_VIDEO_MP4 ? "mp4" : "webm", tmp);
    AVStream *os = ret >= 0 && o ? nt_av.avformat_new_stream(o, NULL) : NULL;
    const AVStream *is = p[0].in->streams[p[0].stream];
    nt_result r = NT_OK;
    if (!os || nt_av.avcodec_parameters_copy(os->codecpar, is->codecpar) < 0)
        r = nt_error_set(err, NT_ERR_NOMEM, "%s: cannot create the muxer", out);
    if (r == NT_OK) {
        os->codecpar->codec_tag = 0;
        os->time_base = is->time_base;
        os->avg_frame_rate = is->avg_frame_rate;
        if (format == NT_VIDEO_MP4)
            nt_av.av_opt_set(o->priv_data, "movflags", "+faststart", 0);
        if ((ret = nt_av.avio_open(&o->pb, tmp, AVIO_FLAG_WRITE)) < 0)
            r = nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", out, nt_output_av_err(ret, buf, sizeof buf));
    }
    if (r == NT_OK && (ret = nt_av.avformat_write_header(o, NULL)) < 0)
        r = nt_error_set(err, NT_ERR_ENCODE, "%s: cannot write the header: %s", out,
                         nt_output_av_err(ret, buf, sizeof buf));
    for (int i = 0; r == NT_OK && i < count; i++) {
        nt_av.avformat_close_input(&p[i].in);
        part_info fresh = { 0 };
        if (open_part(parts[i], i + 1, &fresh, err) != NT_OK) {
            nt_av.avformat_close_input(&fresh.in);
            r = err ? err->code : NT_ERR_INPUT;
            break;
        }
        p[i].in = fresh.in;
        while (r == NT_OK && nt_av.av_read_frame(p[i].in, pkt) >= 0) {
            if (pkt->stream_index == fresh.stream) {
                nt_av.av_packet_rescale_ts(pkt, fresh.tb, os->time_base);
                pkt->stream_index = 0;
                pkt->pos = -1;
                if ((ret = nt_av.av_interleaved_write_frame(o, pkt)) < 0)
                    r = nt_error_set(err, NT_ERR_IO, "%s: cannot write (part %d): %s", out, i + 1,
                                     nt_output_av_err(ret, buf, sizeof buf));
            }
            nt_av.av_packet_unref(pkt);
        }
    }
    if (r == NT_OK && (ret = nt_av.av_write_trailer(o)) < 0)
        r = nt_error_set(err, NT_ERR_IO, "%s: cannot finish the file: %s", out, nt_output_av_err(ret, buf, sizeof buf));
    if (o && o->pb && nt_av.avio_closep(&o->pb) < 0 && r == NT_OK)
        r = nt_error_set(err, NT_ERR_IO, "%s: cannot close the file", out);
    nt_av.avformat_free_context(o);
    return r;
}

nt_result nt_video_concat(const char *const *parts, int count, const char *out, nt_error *err)
{
    if (!parts || !out || count < 1)
        return nt_error_set(err, NT_ERR_INPUT, "nt_video_concat: %s", !out || !parts ? "NULL argument" : "no parts");
    for (int i = 0; i < count; i++)
        if (!parts[i])
            return nt_error_set(err, NT_ERR_INPUT, "nt_video_concat: part %d is NULL", i + 1);
    nt_video_format format = nt_video_format_from_path(out);
    if (format != NT_VIDEO_MP4 && format != NT_VIDEO_WEBM)
        return nt_error_set(err, NT_ERR_INPUT, "%s: concat joins MP4 or WebM (the extension .mp4 or .webm)", out);
    for (int i = 0; i < count; i++)
        if (nt_video_format_from_path(parts[i]) != format)
            return nt_error_set(err, NT_ERR_INPUT, "part %d, %s: not %s like the output", i + 1, parts[i],
                                format == NT_VIDEO_MP4 ? "an .mp4" : "a .webm");
    if (nt_video_output_check(out, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    for (int i = 0; i < count; i++)
        if (nt_output_check_distinct("the output", out, "a part", parts[i], err) != NT_OK)
            return err ? err->code : NT_ERR_INPUT;
    nt_result r = nt_output_av_init(err);
    if (r != NT_OK)
        return r;
    part_info *p = calloc((size_t)count, sizeof *p);
    AVPacket *pkt = nt_av.av_packet_alloc();
    char tmp[4200];
    if (!p || !pkt)
        r = nt_error_set(err, NT_ERR_NOMEM, "concat: out of memory");
    if (r == NT_OK)
        r = check_parts(parts, count, p, pkt, err);
    if (r == NT_OK)
        r = nt_atomic_temp_path(out, tmp, sizeof tmp, err);
    if (r == NT_OK) {
        r = copy_parts(parts, count, p, tmp, out, format, pkt, err);
        if (r == NT_OK)
            r = nt_atomic_rename(tmp, out, err);
        else
            remove(tmp);
    }
    for (int i = 0; p && i < count; i++)
        nt_av.avformat_close_input(&p[i].in);
    nt_av.av_packet_free(&pkt);
    free(p);
    return r;
}
