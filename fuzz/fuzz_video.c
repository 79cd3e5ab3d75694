/* nutate — libFuzzer harness: the video reader of `compare` (src/output/video_reader.c), any
 * container libavformat recognises; the first frames are decoded, and each must be a real
 * image. */
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>

#include "fuzz_input_file.h"
#include "nutate/video_reader.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = nt_fuzz_input_file("video", "bin", data, size);
    if (!path)
        return 0;
    nt_video_reader *r = NULL;
    nt_error err = { 0 };
    if (nt_video_reader_open(path, &r, &err) != NT_OK)
        return 0;
    /* The header may not know the size (0 until a frame is decoded): only decoded frames must
     * have one. */
    (void)nt_video_reader_info(r);
    nt_image img = { 0 };
    bool eof = false;
    for (int k = 0; k < 8 && !eof; k++) {
        if (nt_video_reader_next(r, &img, &eof, &err) != NT_OK)
            break;
        if (!eof && (img.width <= 0 || img.height <= 0 || !img.pixels))
            abort();
    }
    nt_image_destroy(&img);
    nt_video_reader_destroy(r);
    return 0;
}
