/* nutate — the default frame size and the rule for bad sizes (see nutate/image.h). */
#include "nutate/image.h"

nt_result nt_frame_size_resolve(int *width, int *height, nt_error *err)
{
    if (*width == 0)
        *width = NT_FRAME_DEFAULT_WIDTH;
    if (*height == 0)
        *height = NT_FRAME_DEFAULT_HEIGHT;
    if (*width < 1 || *height < 1 || *width > NT_FRAME_MAX_SIDE || *height > NT_FRAME_MAX_SIDE)
        return nt_error_set(err, NT_ERR_INPUT, "frame size %dx%d out of range (1..%d)", *width, *height,
                            NT_FRAME_MAX_SIDE);
    return NT_OK;
}
