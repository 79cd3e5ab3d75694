/* nutate — private to the compare module: the antialiased-pixel test (antialias.c) and the one
 * rule for the two images' sizes (metrics.c). */
#ifndef NT_COMPARE_ANTIALIAS_H
#define NT_COMPARE_ANTIALIAS_H

#include <stdbool.h>

#include "nutate/image.h"

/* True when pixel (x, y) of `img` looks like an antialiased edge pixel; `other` is the other
 * image of the comparison, the same size. */
bool nt_compare_is_antialiased(const nt_image *img, const nt_image *other, int x, int y);

/* NT_ERR_INPUT unless both images have pixels and the same size ("the images differ in size:
 * expected is WxH, actual is WxH"). */
nt_result nt_compare_check_sizes(const nt_image *expected, const nt_image *actual, nt_error *err);

#endif
