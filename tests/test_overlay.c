/* nutate — the Cairo overlay: text lands where it should and nowhere else, the progress bar
 * fills t / duration of the width, drawing is repeatable, a missing font is bad input. */
#include <string.h>

#include "nt_test.h"
#include "nutate/overlay.h"
#include "test_render_fixture.h"

#define W 320
#define H 180

static uint8_t canvas_px[W * H * 4];

static void fill_canvas(void)
{
    for (int i = 0; i < W * H; i++) {
        canvas_px[4 * i + 0] = 30; /* B */
        canvas_px[4 * i + 1] = 20; /* G */
        canvas_px[4 * i + 2] = 10; /* R */
        canvas_px[4 * i + 3] = 255;
    }
}

/* pixels in [x0, x1) x [y0, y1) that are no longer the fill colour */
static int changed(int x0, int y0, int x1, int y1)
{
    int n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            const uint8_t *p = canvas_px + 4 * (y * W + x);
            n += p[0] != 30 || p[1] != 20 || p[2] != 10 || p[3] != 255;
        }
    return n;
}

static void test_overlay_text_in_expected_regions(void)
{
    nt_overlay *ov = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_create(NULL, &ov, &err), &err);
    if (!ov)
        return;
    nt_scenario sc;
    nt_scenario_default(&sc);
    snprintf(sc.title, sizeof sc.title, "Retrograde");
    nt_scene_layout lay;
    memset(&lay, 0, sizeof lay);
    lay.axisymmetric = true;
    lay.precession = NT_PRECESSION_RETROGRADE;
    lay.ratio = 1.79;
    fill_canvas();
    nt_overlay_canvas c = { canvas_px, W * 4, W, H };
    nt_overlay_pane p = { 0, 0, W, H, &sc, &lay, NULL, 12.34, 20.0, false };
    ENSURE_OK(nt_overlay_draw_pane(ov, &c, &p, &err), &err);
    /* At 180 px high the title is 10 px, the subtitle 8.5 px, starting 5 px from the corner:
     * the title's box is about x 5..80, y 5..17; the time's about x 255..315. */
    int title = changed(0, 0, 120, 20), time = changed(240, 0, W, 20), sub = changed(0, 20, 200, 34);
    int middle = changed(40, 50, 280, 170);
    ENSURE_MSG(title > 60, "title: %d px", title);
    ENSURE_MSG(time > 40, "time: %d px", time);
    ENSURE_MSG(sub > 40, "precession line: %d px", sub);
    ENSURE_MSG(middle == 0, "middle (no labels, no legend at 180 px): %d px", middle);
    /* Repeatable: the same drawing on the same canvas gives the same bytes. */
    static uint8_t first[W * H * 4];
    memcpy(first, canvas_px, sizeof first);
    fill_canvas();
    ENSURE_OK(nt_overlay_draw_pane(ov, &c, &p, &err), &err);
    ENSURE(memcmp(first, canvas_px, sizeof first) == 0);
    /* The text is white-ish on dark: some pixel in the title is brighter than 200 in each channel. */
    int bright = 0;
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 120; x++) {
            const uint8_t *q = canvas_px + 4 * (y * W + x);
            bright += q[0] > 200 && q[1] > 200 && q[2] > 200;
        }
    ENSURE_MSG(bright > 10, "bright title pixels: %d", bright);
    nt_overlay_destroy(ov);
}

static void test_overlay_progress_bar_fills_fraction(void)
{
    nt_overlay *ov = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_create(NULL, &ov, &err), &err);
    if (!ov)
        return;
    fill_canvas();
    nt_overlay_canvas c = { canvas_px, W * 4, W, H };
    ENSURE_OK(nt_overlay_draw_progress(ov, &c, 5.0, 20.0, &err), &err);
    /* Bottom row: gold (R > B by far) over the first quarter, not after it (1 px of AA slack). */
    const uint8_t *row = canvas_px + 4 * (H - 1) * W;
    int gold_before = 0, gold_after = 0;
    for (int x = 0; x < W; x++) {
        int g = row[4 * x + 2] > row[4 * x + 0] + 80;
        if (x < W / 4 - 1)
            gold_before += g;
        if (x > W / 4 + 1)
            gold_after += g;
    }
    ENSURE_MSG(gold_before == W / 4 - 1 && gold_after == 0, "gold %d before, %d after", gold_before, gold_after);
    ENSURE(changed(0, 0, W, H - 3) == 0); /* 2 px bar at 180 px */
    nt_overlay_destroy(ov);
}

static void test_overlay_text_on_rgba_image(void)
{
    nt_overlay *ov = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_create(NULL, &ov, &err), &err);
    if (!ov)
        return;
    nt_image img = { 0 };
    ENSURE_OK(nt_image_create(&img, 64, 32, &err), &err);
    ENSURE_OK(nt_overlay_text_rgba(ov, &img, 4, 24, 20, "h \xcf\x89", nt_color_h, &err), &err);
    int inside = 0, outside = 0;
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 64; x++) {
            const uint8_t *p = nt_image_row(&img, y) + 4 * x;
            if (p[3] == 0)
                continue;
            if (x >= 3 && x < 40 && y >= 6 && y <= 30)
                inside++;
            else
                outside++;
            /* straight alpha back from premultiplied: opaque pixels carry the exact colour */
            if (p[3] == 255)
                ENSURE(abs(p[0] - (int)lround(255.0 * nt_color_h.r)) <= 1 &&
                       abs(p[1] - (int)lround(255.0 * nt_color_h.g)) <= 1 &&
                       abs(p[2] - (int)lround(255.0 * nt_color_h.b)) <= 1);
        }
    ENSURE_MSG(inside > 30 && outside == 0, "%d px inside, %d outside", inside, outside);
    nt_image_destroy(&img);
    nt_overlay_destroy(ov);
}

static void test_overlay_missing_font_is_bad_input(void)
{
    nt_overlay *ov = NULL;
    nt_error err = { 0 };
    nt_overlay_def def = { "/nonexistent/font.ttf", NULL };
    ENSURE(nt_overlay_create(&def, &ov, &err) == NT_ERR_INPUT && ov == NULL);
    ENSURE(strstr(err.message, "/nonexistent/font.ttf") != NULL);
}

int main(void)
{
    RUN(test_overlay_text_in_expected_regions);
    RUN(test_overlay_progress_bar_fills_fraction);
    RUN(test_overlay_text_on_rgba_image);
    RUN(test_overlay_missing_font_is_bad_input);
    return nt_test_finish();
}
