/* nutate — libFuzzer harness: the PNG reader `compare` uses (src/output/png.c), then the image
 * comparison of the decoded picture with itself, which must find it identical. */
#include <stdint.h>
#include <stdlib.h>

#include "fuzz_input_file.h"
#include "nutate/compare.h"
#include "nutate/png.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = nt_fuzz_input_file("png", "png", data, size);
    if (!path)
        return 0;
    nt_image img = { 0 };
    nt_error err = { 0 };
    if (nt_png_read(path, &img, &err) == NT_OK) {
        if (img.width <= 0 || img.height <= 0 || !img.pixels)
            abort();
        if ((long long)img.width * img.height <= 256 * 256) {
            nt_compare_def def = nt_compare_def_default();
            nt_compare_metrics m;
            if (nt_compare_images(&img, &img, &def, &m, &err) == NT_OK && m.max_diff != 0)
                abort();
        }
        nt_image_destroy(&img);
    }
    return 0;
}
