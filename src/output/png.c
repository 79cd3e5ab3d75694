/* nutate — PNG files through libpng.
 *
 * Writing: RGBA8, an sRGB chunk (with the gAMA/cHRM fallback libpng derives from it), no tIME
 * chunk, and a fixed zlib level, strategy and row filter, so the same pixels always give the same
 * bytes. Level 3 with the "sub" filter, measured by bench_encode on a 1280x720 rendered-like
 * frame (2-core machine): 15 ms and 0.15 MiB; level 6 (sub or paeth) ~40 ms and 0.09 MiB;
 * level 9 ~310 ms; adaptive filtering (all five) doubles the time for no gain on this content.
 * Stills and PNG sequences favour speed here: a frame is written while the next renders.
 *
 * libpng reports errors by longjmp'ing out of the library; each function that calls setjmp keeps
 * everything it must release after the jump in a context struct reached through a pointer that
 * does not change after setjmp (so nothing depends on the values of non-volatile automatics). */
#include "nutate/png.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output_internal.h"

#define NT_PNG_ZLIB_LEVEL 3

typedef struct png_ctx {
    char message[256]; /* libpng's error text */
    png_bytep *rows;
    FILE *file;
    bool over_limit; /* read: the header's size is past the caller's limit */
} png_ctx;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_ctx *ctx = png_get_error_ptr(png);
    snprintf(ctx->message, sizeof ctx->message, "%s", msg ? msg : "libpng error");
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* warnings (e.g. a bad ancillary chunk) do not stop the read */
}

/* Writes img to the open file; false with ctx->message on a libpng error. */
static bool write_stream(png_ctx *ctx, const nt_image *img)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, ctx, on_png_error, on_png_warning);
    if (!png) {
        snprintf(ctx->message, sizeof ctx->message, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        snprintf(ctx->message, sizeof ctx->message, "out of memory");
        return false;
    }
    /* png and info are not modified after setjmp: safe to use after the jump. */
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, ctx->file);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_set_compression_level(png, NT_PNG_ZLIB_LEVEL);
    png_set_compression_strategy(png, 1 /* Z_FILTERED */);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_write_info(png, info);
    for (int y = 0; y < img->height; y++)
        ctx->rows[y] = nt_image_row(img, y);
    png_write_image(png, ctx->rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return true;
}

nt_result nt_png_write(const char *path, const nt_image *img, nt_error *err)
{
    if (!path || !*path)
        return nt_error_set(err, NT_ERR_INPUT, "PNG output: empty path");
    if (!img || !img->pixels || img->width <= 0 || img->height <= 0 || img->stride < 4 * (size_t)img->width)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: not a valid RGBA image", path);
    static _Thread_local nt_output_target target;
    nt_result tr = nt_output_target_resolve(path, &target, err);
    if (tr != NT_OK)
        return tr;
    char tmp[4200];
    tmp[0] = 0;
    if (!target.direct) {
        tr = nt_atomic_temp_path(target.path, tmp, sizeof tmp, err);
        if (tr != NT_OK)
            return tr;
    }

    png_ctx ctx = { .message = "" };
    ctx.rows = malloc(sizeof *ctx.rows * (size_t)img->height);
    if (!ctx.rows)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", path);
    /* A device, FIFO or descriptor is written in place (atomic_file.h). */
    ctx.file = target.direct ? nt_output_target_fopen(&target) : fopen(tmp, "wb");
    if (!ctx.file) {
        int e = errno;
        free(ctx.rows);
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(e));
    }
    static _Thread_local char buffer[1 << 16];
    setvbuf(ctx.file, buffer, _IOFBF, sizeof buffer);

    errno = 0;
    bool ok = write_stream(&ctx, img);
    free(ctx.rows);
    int write_errno = ferror(ctx.file) ? (errno ? errno : EIO) : 0;
    if (fclose(ctx.file) != 0 && ok && !write_errno) {
        ok = false;
        write_errno = errno ? errno : EIO;
    }
    if (!ok || write_errno) {
        if (tmp[0])
            remove(tmp);
        return nt_error_set(err, NT_ERR_IO, "%s: cannot write: %s", path,
                            write_errno ? strerror(write_errno) : ctx.message);
    }
    return target.direct ? NT_OK : nt_atomic_rename(tmp, target.path, err);
}

/* Reads the whole image into img (allocated here); false with ctx->message. */
static bool read_stream(png_ctx *ctx, nt_image *img, long long max_pixels)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, ctx, on_png_error, on_png_warning);
    if (!png) {
        snprintf(ctx->message, sizeof ctx->message, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        snprintf(ctx->message, sizeof ctx->message, "out of memory");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        return false;
    }
    png_init_io(png, ctx->file);
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    png_uint_32 width = 0, height = 0;
    int depth = 0, color = 0, interlace = 0;
    png_get_IHDR(png, info, &width, &height, &depth, &color, &interlace, NULL, NULL);
    /* The header alone gives the size: refuse before any pixel is inflated (a 1 MB file can
     * decode to 16384 x 16384, 1 GiB). */
    if (width > 16384 || height > 16384)
        png_error(png, "image larger than 16384 px on a side");
    if (max_pixels > 0 && (long long)width * (long long)height > max_pixels) {
        snprintf(ctx->message, sizeof ctx->message,
                 "%ux%u is %lld pixels, over the limit of %lld (--no-limits to go beyond)", (unsigned)width,
                 (unsigned)height, (long long)width * (long long)height, max_pixels);
        ctx->over_limit = true;
        png_longjmp(png, 1);
    }

    /* Everything to RGBA8: palette -> RGB, grey < 8 bit -> 8 bit, tRNS -> alpha, 16 -> 8 bit
     * (scaled, rounding, rather than stripping the low byte), grey -> RGB, opaque alpha added. */
    png_set_expand(png);
    if (depth == 16)
        png_set_scale_16(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if (!(color & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != 4 * (size_t)width || png_get_channels(png, info) != 4)
        png_error(png, "unsupported pixel layout");

    nt_error ierr;
    if (nt_image_create(img, (int)width, (int)height, &ierr) != NT_OK)
        png_error(png, ierr.message);
    ctx->rows = malloc(sizeof *ctx->rows * height);
    if (!ctx->rows)
        png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < height; y++)
        ctx->rows[y] = nt_image_row(img, (int)y);
    png_read_image(png, ctx->rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    return true;
}

nt_result nt_png_read(const char *path, nt_image *img, nt_error *err)
{
    if (!path || !img)
        return nt_error_set(err, NT_ERR_INPUT, "nt_png_read: %s is NULL", !path ? "path" : "img");
    return nt_png_read_limit(path, NT_PNG_READ_MAX_PIXELS, img, err);
}

nt_result nt_png_read_limit(const char *path, long long max_pixels, nt_image *img, nt_error *err)
{
    if (!path || !img)
        return nt_error_set(err, NT_ERR_INPUT, "nt_png_read_limit: %s is NULL", !path ? "path" : "img");
    *img = (nt_image){ 0 };
    png_ctx ctx = { .message = "" };
    ctx.file = fopen(path, "rb");
    if (!ctx.file)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot open: %s", path, strerror(errno));
    png_byte sig[8];
    size_t got = fread(sig, 1, sizeof sig, ctx.file);
    if (got != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
        fclose(ctx.file);
        return nt_error_set(err, NT_ERR_INPUT, "%s: not a PNG file", path);
    }
    bool ok = read_stream(&ctx, img, max_pixels);
    free(ctx.rows);
    fclose(ctx.file);
    if (!ok) {
        nt_image_destroy(img);
        if (ctx.over_limit)
            return nt_error_set(err, NT_ERR_INPUT, "%s: %s", path, ctx.message);
        return nt_error_set(err, NT_ERR_INPUT, "%s: corrupt or truncated PNG: %s", path, ctx.message);
    }
    return NT_OK;
}
