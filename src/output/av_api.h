/* nutate — the FFmpeg entry points nutate uses, loaded at run time (dlopen) by nt_av_load, so
 * that a process which never reads or writes a video does not pay for FFmpeg: linking
 * libavcodec/libavformat/libswscale/libavutil pulls in dozens of codec libraries and cost every
 * `nutate` process ~26 ms of dynamic linking before main (measured with an empty program).
 *
 * Call sites say `nt_av.avcodec_open2(...)`: the members have the functions' own names and
 * types (taken from FFmpeg's headers with __typeof__, so a signature cannot drift). Every
 * public entry point that needs FFmpeg calls nt_av_load first. Header macros and static inline
 * functions that only compute (AVERROR, av_q2d, av_make_q, av_inv_q) need nothing; ones that call
 * into the library (av_err2str -> av_strerror) must not be used: the link would fail, as
 * nutate_lib links no FFmpeg library. */
#ifndef NUTATE_AV_API_H
#define NUTATE_AV_API_H

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/md5.h>
#include <libavutil/mem.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>

#include "nutate/result.h"

/* X(library, function): the library (NT_AV_UTIL, _SWSCALE, _CODEC, _FORMAT) that exports it. */
#define NT_AV_FUNCTIONS(X)                                                                                             \
    X(NT_AV_UTIL, av_frame_alloc)                                                                                      \
    X(NT_AV_UTIL, av_frame_free)                                                                                       \
    X(NT_AV_UTIL, av_frame_get_buffer)                                                                                 \
    X(NT_AV_UTIL, av_frame_make_writable)                                                                              \
    X(NT_AV_UTIL, av_frame_unref)                                                                                      \
    X(NT_AV_UTIL, av_free)                                                                                             \
    X(NT_AV_UTIL, av_log_format_line2)                                                                                 \
    X(NT_AV_UTIL, av_log_set_callback)                                                                                 \
    X(NT_AV_UTIL, av_md5_alloc)                                                                                        \
    X(NT_AV_UTIL, av_md5_init)                                                                                         \
    X(NT_AV_UTIL, av_md5_update)                                                                                       \
    X(NT_AV_UTIL, av_md5_final)                                                                                        \
    X(NT_AV_UTIL, av_opt_set)                                                                                          \
    X(NT_AV_UTIL, av_opt_set_int)                                                                                      \
    X(NT_AV_UTIL, av_pix_fmt_desc_get)                                                                                 \
    X(NT_AV_UTIL, av_strerror)                                                                                         \
    X(NT_AV_UTIL, av_compare_ts)                                                                                       \
    X(NT_AV_SWSCALE, sws_getContext)                                                                                   \
    X(NT_AV_SWSCALE, sws_getCoefficients)                                                                              \
    X(NT_AV_SWSCALE, sws_setColorspaceDetails)                                                                         \
    X(NT_AV_SWSCALE, sws_scale)                                                                                        \
    X(NT_AV_SWSCALE, sws_freeContext)                                                                                  \
    X(NT_AV_CODEC, av_packet_alloc)                                                                                    \
    X(NT_AV_CODEC, av_packet_free)                                                                                     \
    X(NT_AV_CODEC, av_packet_unref)                                                                                    \
    X(NT_AV_CODEC, av_packet_rescale_ts)                                                                               \
    X(NT_AV_CODEC, avcodec_find_encoder_by_name)                                                                       \
    X(NT_AV_CODEC, avcodec_alloc_context3)                                                                             \
    X(NT_AV_CODEC, avcodec_free_context)                                                                               \
    X(NT_AV_CODEC, avcodec_open2)                                                                                      \
    X(NT_AV_CODEC, avcodec_parameters_from_context)                                                                    \
    X(NT_AV_CODEC, avcodec_parameters_to_context)                                                                      \
    X(NT_AV_CODEC, avcodec_parameters_copy)                                                                            \
    X(NT_AV_CODEC, avcodec_send_frame)                                                                                 \
    X(NT_AV_CODEC, avcodec_receive_packet)                                                                             \
    X(NT_AV_CODEC, avcodec_send_packet)                                                                                \
    X(NT_AV_CODEC, avcodec_receive_frame)                                                                              \
    X(NT_AV_FORMAT, avformat_alloc_output_context2)                                                                    \
    X(NT_AV_FORMAT, avformat_new_stream)                                                                               \
    X(NT_AV_FORMAT, avformat_write_header)                                                                             \
    X(NT_AV_FORMAT, av_interleaved_write_frame)                                                                        \
    X(NT_AV_FORMAT, av_write_trailer)                                                                                  \
    X(NT_AV_FORMAT, avformat_free_context)                                                                             \
    X(NT_AV_FORMAT, avformat_open_input)                                                                               \
    X(NT_AV_FORMAT, avformat_find_stream_info)                                                                         \
    X(NT_AV_FORMAT, av_find_best_stream)                                                                               \
    X(NT_AV_FORMAT, av_read_frame)                                                                                     \
    X(NT_AV_FORMAT, avformat_close_input)                                                                              \
    X(NT_AV_FORMAT, avio_open)                                                                                         \
    X(NT_AV_FORMAT, avio_closep)                                                                                       \
    X(NT_AV_FORMAT, avio_feof)

typedef struct nt_av_api {
#define NT_AV_MEMBER(lib, name) __typeof__(name) *name; /* NOLINT(bugprone-macro-parentheses): a declarator */
    NT_AV_FUNCTIONS(NT_AV_MEMBER)
#undef NT_AV_MEMBER
} nt_av_api;

/* The table; every member is NULL until nt_av_load has succeeded. */
extern nt_av_api nt_av;

/* Loads the four FFmpeg libraries (the sonames of the headers nutate was built with, e.g.
 * libavcodec.so.59 for FFmpeg 5.1, else the unversioned names) and every entry point above.
 * Once per process (later calls return the first outcome; thread-safe); never unloaded.
 * NT_ERR_ENCODE with the loader's message when a library or a symbol is missing. */
nt_result nt_av_load(nt_error *err);

#endif
