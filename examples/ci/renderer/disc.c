/* disc — a stand-in for *your* renderer in this example project: draws a shaded, antialiased disc
 * on a gradient and writes it as an RGB PNG, with no library at all (the PNG's deflate stream
 * is "stored", uncompressed). The image tests in ../CMakeLists.txt run it and compare its PNG
 * with a baseline through nutate_add_image_test(IMAGE ... COMMAND disc ...).
 *
 *   disc OUT.png [WIDTH HEIGHT]     (default 256 x 160)
 * The environment variable DISC_SHIFT=PX moves the disc (how the example shows a failure). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static uint32_t crc_table[256];

static void crc_init(void)
{
    for (uint32_t n = 0; n < 256; n++) {
        uint32_t c = n;
        for (int k = 0; k < 8; k++)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        crc_table[n] = c;
    }
}

static uint32_t crc(uint32_t c, const unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        c = crc_table[(c ^ p[i]) & 0xff] ^ (c >> 8);
    return c;
}

static void be32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24), p[1] = (unsigned char)(v >> 16), p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static int chunk(FILE *f, const char *type, const unsigned char *data, uint32_t n)
{
    unsigned char len[4], tail[4];
    be32(len, n);
    uint32_t c = crc(0xffffffffu, (const unsigned char *)type, 4);
    c = crc(c, data, n) ^ 0xffffffffu;
    be32(tail, c);
    return fwrite(len, 1, 4, f) == 4 && fwrite(type, 1, 4, f) == 4 && (n == 0 || fwrite(data, 1, n, f) == n) &&
           fwrite(tail, 1, 4, f) == 4;
}

int main(int argc, char **argv)
{
    if (argc != 2 && argc != 4) {
        fprintf(stderr, "usage: disc OUT.png [WIDTH HEIGHT]\n");
        return 2;
    }
    int w = argc == 4 ? atoi(argv[2]) : 256, h = argc == 4 ? atoi(argv[3]) : 160;
    if (w < 1 || h < 1 || w > 4096 || h > 4096) {
        fprintf(stderr, "disc: size 1..4096 px a side\n");
        return 2;
    }
    const char *shift_env = getenv("DISC_SHIFT");
    double shift = shift_env ? atof(shift_env) : 0;
    size_t stride = 1 + 3 * (size_t)w, raw_size = stride * (size_t)h;
    unsigned char *raw = malloc(raw_size);
    /* zlib header, stored blocks of at most 65535 bytes (5 bytes each), Adler-32. */
    size_t blocks = raw_size / 65535 + 1, z_size = 2 + raw_size + 5 * blocks + 4;
    unsigned char *z = malloc(z_size);
    if (!raw || !z)
        return 3;
    double cx = 0.5 * w + shift, cy = 0.5 * h, r = 0.35 * (w < h ? w : h);
    for (int y = 0; y < h; y++) {
        unsigned char *row = raw + (size_t)y * stride;
        row[0] = 0; /* filter: none */
        for (int x = 0; x < w; x++) {
            double cover = 0, shade = 0;
            for (int s = 0; s < 16; s++) { /* 4 x 4 supersampling: antialiased edge */
                double px = x + (s % 4 + 0.5) / 4, py = y + (s / 4 + 0.5) / 4;
                double dx = (px - cx) / r, dy = (py - cy) / r, d2 = dx * dx + dy * dy;
                if (d2 <= 1) {
                    cover += 1.0 / 16;
                    shade += (0.35 + 0.65 * fmax(0, -0.5 * dx - 0.6 * dy + 0.62 * sqrt(1 - d2))) / 16;
                }
            }
            double bg = 30 + 40.0 * y / h;
            double k = cover > 0 ? shade / cover : 0;
            row[1 + 3 * x] = (unsigned char)lround((1 - cover) * bg + cover * 230 * k);
            row[2 + 3 * x] = (unsigned char)lround((1 - cover) * bg + cover * 120 * k);
            row[3 + 3 * x] = (unsigned char)lround((1 - cover) * (bg + 30) + cover * 40 * k);
        }
    }
    size_t o = 0;
    z[o++] = 0x78, z[o++] = 0x01;
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < raw_size || i == 0;) {
        size_t n = raw_size - i > 65535 ? 65535 : raw_size - i;
        z[o++] = i + n == raw_size ? 1 : 0;
        z[o++] = (unsigned char)n, z[o++] = (unsigned char)(n >> 8);
        z[o++] = (unsigned char)~n, z[o++] = (unsigned char)(~n >> 8);
        for (size_t k = 0; k < n; k++) {
            z[o++] = raw[i + k];
            a = (a + raw[i + k]) % 65521, b = (b + a) % 65521;
        }
        i += n;
        if (n == 0)
            break;
    }
    be32(z + o, b << 16 | a);
    o += 4;
    crc_init();
    unsigned char ihdr[13] = { 0 };
    be32(ihdr, (uint32_t)w), be32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8, ihdr[9] = 2; /* 8 bits, RGB */
    FILE *f = fopen(argv[1], "wb");
    static const unsigned char sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
    int ok = f && fwrite(sig, 1, 8, f) == 8 && chunk(f, "IHDR", ihdr, 13) && chunk(f, "IDAT", z, (uint32_t)o) &&
             chunk(f, "IEND", NULL, 0);
    if (f && fclose(f) != 0)
        ok = 0;
    free(raw);
    free(z);
    if (!ok) {
        fprintf(stderr, "disc: cannot write %s\n", argv[1]);
        return 3;
    }
    return 0;
}
