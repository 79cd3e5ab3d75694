/* nutate — private: the antialiased-pixel test of the compare module (antialias.c). */
#ifndef NT_COMPARE_ANTIALIAS_H
#define NT_COMPARE_ANTIALIAS_H

#include <stdbool.h>

#include "nutate/image.h"

/* True when pixel (x, y) of `img` looks like an antialiased edge pixel; `other` is the other
 * image of the comparison, the same size. */
bool nt_compare_is_antialiased(const nt_image *img, const nt_image *other, int x, int y);

#endif
