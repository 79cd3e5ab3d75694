/* nutate — is a pixel an antialiased edge? The test of pixelmatch (Mapbox, ISC licence;
 * reimplemented from its description, after Vysniauskas 2009, "Anti-aliased pixel and intensity
 * slope detector"):
 *
 * A pixel P of image `img` is antialiased when, among its (up to) 8 neighbours,
 *   - at most 2 have the same luma as P (a flat region is not an edge), and
 *   - some neighbour is darker and some is brighter than P (P lies on a slope between two
 *     shades), and
 *   - the darkest or the brightest of those neighbours "has many siblings" — at least 3 of its own
 *     neighbours identical to it (all four channels) — in BOTH images: it belongs to a solid
 *     shape that is the same in the other image, so P is the blended edge of that shape, not a
 *     feature of its own.
 * A differing pixel counts as bad only when it is antialiased in neither image.
 *
 * Simplifications against pixelmatch: luma is BT.601 on the stored sRGB values (pixelmatch uses
 * YIQ's Y of colours blended over white), compared exactly (integer, 0.001 units); ties for the
 * darkest/brightest keep the first neighbour in row order. */
#include "antialias.h"

#include <string.h>

static int luma1000(const uint8_t *p)
{
    return 299 * p[0] + 587 * p[1] + 114 * p[2];
}

static const uint8_t *px(const nt_image *img, int x, int y)
{
    return nt_image_row(img, y) + 4 * (size_t)x;
}

/* At least 3 of the neighbours of (x, y) equal it in all of R, G, B, A. */
static bool has_many_siblings(const nt_image *img, int x, int y)
{
    const uint8_t *c = px(img, x, y);
    int x0 = x > 0 ? x - 1 : 0, x1 = x < img->width - 1 ? x + 1 : img->width - 1;
    int y0 = y > 0 ? y - 1 : 0, y1 = y < img->height - 1 ? y + 1 : img->height - 1;
    /* A pixel on the image border counts the missing outside as one sibling (as pixelmatch). */
    int zeroes = (x == x0 || x == x1 || y == y0 || y == y1) ? 1 : 0;
    for (int j = y0; j <= y1; j++)
        for (int i = x0; i <= x1; i++) {
            if (i == x && j == y)
                continue;
            if (memcmp(px(img, i, j), c, 4) == 0 && ++zeroes > 2)
                return true;
        }
    return false;
}

bool nt_compare_is_antialiased(const nt_image *img, const nt_image *other, int x, int y)
{
    int x0 = x > 0 ? x - 1 : 0, x1 = x < img->width - 1 ? x + 1 : img->width - 1;
    int y0 = y > 0 ? y - 1 : 0, y1 = y < img->height - 1 ? y + 1 : img->height - 1;
    int zeroes = (x == x0 || x == x1 || y == y0 || y == y1) ? 1 : 0;
    int centre = luma1000(px(img, x, y));
    int min_d = 0, max_d = 0, min_x = -1, min_y = -1, max_x = -1, max_y = -1;
    for (int j = y0; j <= y1; j++)
        for (int i = x0; i <= x1; i++) {
            if (i == x && j == y)
                continue;
            int d = luma1000(px(img, i, j)) - centre;
            if (d == 0) {
                if (++zeroes > 2)
                    return false;
            } else if (d < min_d) {
                min_d = d, min_x = i, min_y = j;
            } else if (d > max_d) {
                max_d = d, max_x = i, max_y = j;
            }
        }
    if (min_x < 0 || max_x < 0)
        return false;
    return (has_many_siblings(img, min_x, min_y) && has_many_siblings(other, min_x, min_y)) ||
           (has_many_siblings(img, max_x, max_y) && has_many_siblings(other, max_x, max_y));
}
