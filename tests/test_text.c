/* nutate — text through Pango: markup changes the pixels as a slide would (a subscript sits lower
 * and is smaller than its base, a superscript higher), text that is not markup is drawn as
 * written, right-to-left words come out in visual order (compared with the same glyphs laid out
 * left to right by hand), Arabic letters join, a base letter and its combining mark are one
 * cluster drawn like the precomposed letter, and the measure API gives Pango's logical box. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/text.h"
#include "nt_test.h"
#include "nutate/overlay.h"

#define W 360
#define H 120
#define SIZE 40.0
#define X0 20.0
#define BASE 80.0

static nt_overlay *g_ov;
static nt_image g_img;

typedef struct ink {
    int x0, y0, x1, y1;
    long sum;
} ink;

/* s drawn white on transparent black at (X0, BASE), SIZE px, in the flags' style. */
static void draw(nt_overlay *ov, const char *s, unsigned flags, nt_image *img)
{
    nt_error err = { 0 };
    memset(img->pixels, 0, (size_t)img->width * img->height * 4);
    ENSURE_OK(nt_overlay_text_rgba_flags(ov, img, X0, BASE, SIZE, s, flags, (nt_color){ 1, 1, 1, 1 }, &err), &err);
}

/* The ink (alpha > 64) of columns [cx0, cx1). */
static ink ink_of(const nt_image *img, int cx0, int cx1)
{
    ink k = { img->width, img->height, -1, -1, 0 };
    for (int y = 0; y < img->height; y++) {
        const uint8_t *row = nt_image_row(img, y);
        for (int x = cx0; x < cx1 && x < img->width; x++) {
            unsigned a = row[4 * x + 3];
            k.sum += a;
            if (a <= 64)
                continue;
            k.x0 = x < k.x0 ? x : k.x0;
            k.x1 = x > k.x1 ? x : k.x1;
            k.y0 = y < k.y0 ? y : k.y0;
            k.y1 = y > k.y1 ? y : k.y1;
        }
    }
    return k;
}

/* Sum of |alpha difference| over the images, as a fraction of a's ink. */
static double diff(const nt_image *a, const nt_image *b)
{
    double d = 0.0, s = 0.0;
    for (int y = 0; y < a->height; y++) {
        const uint8_t *ra = nt_image_row(a, y), *rb = nt_image_row(b, y);
        for (int x = 0; x < a->width; x++) {
            d += abs((int)ra[4 * x + 3] - (int)rb[4 * x + 3]);
            s += ra[4 * x + 3];
        }
    }
    return s > 0.0 ? d / s : 1.0;
}

static void test_sub_and_superscript(void)
{
    nt_overlay *ov = g_ov;
    nt_image *img = &g_img;
    nt_overlay_text_extents base;
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_text_measure(ov, "x", SIZE, 0, &base, &err), &err);
    int split = (int)floor(X0 + base.width);
    /* x then a subscript x: the second glyph's ink ends lower and is smaller than the first's. */
    draw(ov, "x<sub>x</sub>", NT_OVERLAY_TEXT_MARKUP, img);
    ink b = ink_of(img, 0, split), s = ink_of(img, split, W);
    ENSURE_MSG(s.x1 > s.x0, "no subscript ink right of x %d", split);
    int bh = b.y1 - b.y0, sh = s.y1 - s.y0;
    printf("     x ink rows %d..%d, subscript x %d..%d (%.0f px text)\n", b.y0, b.y1, s.y0, s.y1, SIZE);
    ENSURE_MSG(s.y1 > b.y1 + 0.08 * SIZE, "subscript bottom %d, base bottom %d: not lower", s.y1, b.y1);
    ENSURE_MSG(sh < 0.85 * bh, "subscript %d px tall, base %d px: not smaller", sh, bh);
    /* The same glyphs without markup sit on one baseline at one size: the measure can fail. */
    draw(ov, "xx", 0, img);
    ink p = ink_of(img, split, W);
    ENSURE_MSG(abs(p.y1 - b.y1) <= 1 && abs((p.y1 - p.y0) - bh) <= 1, "plain xx: %d..%d vs %d..%d", p.y0, p.y1, b.y0,
               b.y1);
    /* A superscript's ink starts higher than its base's. */
    draw(ov, "x<sup>x</sup>", NT_OVERLAY_TEXT_MARKUP, img);
    ink u = ink_of(img, split, W);
    ENSURE_MSG(u.y0 < b.y0 - 0.2 * SIZE && u.y1 - u.y0 < 0.85 * bh, "superscript %d..%d, base %d..%d", u.y0, u.y1, b.y0,
               b.y1);
    /* The measure API agrees: the subscript's ink reaches further below the baseline. */
    nt_overlay_text_extents m, q;
    ENSURE_OK(nt_overlay_text_measure(ov, "\xcf\x89<sub>z</sub>", SIZE, NT_OVERLAY_TEXT_MARKUP, &m, &err), &err);
    ENSURE_OK(nt_overlay_text_measure(ov, "\xcf\x89z", SIZE, 0, &q, &err), &err);
    ENSURE_MSG(m.ink.y1 > q.ink.y1 + 0.08 * SIZE && m.width < q.width, "ω_z ink bottom %.1f width %.1f, ωz %.1f %.1f",
               m.ink.y1, m.width, q.ink.y1, q.width);
    /* Bold is wider than regular. */
    ENSURE_OK(nt_overlay_text_measure(ov, "<b>mmm</b>", SIZE, NT_OVERLAY_TEXT_MARKUP, &m, &err), &err);
    ENSURE_OK(nt_overlay_text_measure(ov, "mmm", SIZE, 0, &q, &err), &err);
    ENSURE_MSG(m.width > 1.05 * q.width, "bold %.1f, regular %.1f", m.width, q.width);
}

static void test_not_markup_is_drawn_as_written(void)
{
    nt_overlay *ov = g_ov;
    nt_image *img = &g_img;
    static const char *const texts[] = { "C < A", "Tom & Jerry", "x<sub>1", "a &lt b", "<i>open" };
    nt_image plain = { 0 };
    ENSURE(nt_image_create(&plain, W, H, NULL) == NT_OK);
    for (size_t i = 0; i < sizeof texts / sizeof texts[0]; i++) {
        draw(ov, texts[i], 0, &plain);
        draw(ov, texts[i], NT_OVERLAY_TEXT_MARKUP, img);
        ENSURE_MSG(diff(&plain, img) == 0.0, "%s: markup and plain differ by %.3f", texts[i], diff(&plain, img));
        ENSURE_MSG(!nt_markup_check(texts[i], NULL, 0), "%s passes as markup", texts[i]);
    }
    /* Which of them deserve a warning: the ones that look meant as markup. */
    ENSURE(!nt_markup_intended("C < A") && !nt_markup_intended("Tom & Jerry") && !nt_markup_intended("a &lt b"));
    ENSURE(nt_markup_intended("x<sub>1") && nt_markup_intended("<i>open") && nt_markup_intended("a &gt; b"));
    char why[200] = "";
    ENSURE(!nt_markup_check("x<sub>1", why, sizeof why) && why[0]);
    /* Valid markup: entities are characters, tags are not text. */
    nt_text *t = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_text_create(NULL, NULL, &t, &err), &err);
    if (t) {
        const char *p = nt_text_plain(t, "I<sub>1</sub> &gt; I<sub>2</sub>", NT_TEXT_MARKUP);
        ENSURE_MSG(strcmp(p, "I1 > I2") == 0, "%s", p);
        p = nt_text_plain(t, "I<sub>1</sub> &gt; I<sub>2</sub>", 0);
        ENSURE_MSG(strcmp(p, "I<sub>1</sub> &gt; I<sub>2</sub>") == 0, "%s", p);
        char esc[64];
        nt_markup_escape("a<b & c>d", esc, sizeof esc);
        ENSURE_MSG(strcmp(esc, "a&lt;b &amp; c&gt;d") == 0, "%s", esc);
        ENSURE(nt_markup_check(esc, NULL, 0));
        /* Broken UTF-8 is drawn with U+FFFD, never passed on to Pango (which would complain on
         * stderr); a measure still comes back. */
        nt_text_extents e;
        nt_text_measure(t,
                        "ab\xff\xfe"
                        "cd",
                        20.0, NT_TEXT_MARKUP, &e);
        ENSURE(e.width > 0.0);
        nt_text_destroy(t);
    }
    nt_text_destroy(NULL);
    nt_image_destroy(&plain);
}

/* Right to left: "shalom" as typed (logical order) must look like its letters laid out left to
 * right in reverse order by hand (LEFT-TO-RIGHT OVERRIDE), and unlike them in typed order. */
static void test_right_to_left(void)
{
    nt_overlay *ov = g_ov;
    nt_image *img = &g_img;
    nt_image ref = { 0 }, wrong = { 0 };
    ENSURE(nt_image_create(&ref, W, H, NULL) == NT_OK && nt_image_create(&wrong, W, H, NULL) == NT_OK);
    const char *shalom = "\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d";                         /* ש ל ו ם */
    const char *visual = "\xe2\x80\xad\xd7\x9d\xd7\x95\xd7\x9c\xd7\xa9\xe2\x80\xac"; /* LRO ם ו ל ש PDF */
    const char *typed = "\xe2\x80\xad\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d\xe2\x80\xac";  /* LRO ש ל ו ם PDF */
    draw(ov, shalom, 0, img);
    draw(ov, visual, 0, &ref);
    draw(ov, typed, 0, &wrong);
    ink k = ink_of(img, 0, W);
    ENSURE_MSG(k.x1 > k.x0 && k.x0 >= X0 - 2, "Hebrew ink %d..%d", k.x0, k.x1);
    double good = diff(&ref, img), bad = diff(&wrong, img);
    printf("     Hebrew: %.4f from the visual order, %.3f from the typed order\n", good, bad);
    ENSURE_MSG(good < 0.02 && bad > 0.3, "Hebrew vs visual order %.3f (want < 0.02), vs typed order %.3f (want > 0.3)",
               good, bad);
    /* Arabic "salam" joins its letters: unlike the same letters kept apart by ZERO WIDTH
     * NON-JOINERs (each then in its isolated form). */
    draw(ov, "\xd8\xb3\xd9\x84\xd8\xa7\xd9\x85", 0, img);
    draw(ov, "\xd8\xb3\xe2\x80\x8c\xd9\x84\xe2\x80\x8c\xd8\xa7\xe2\x80\x8c\xd9\x85", 0, &ref);
    double joined = diff(&ref, img);
    printf("     Arabic: joined letters %.3f from isolated ones\n", joined);
    ENSURE_MSG(joined > 0.2, "Arabic joined vs isolated letters differ by only %.3f", joined);
    nt_image_destroy(&ref);
    nt_image_destroy(&wrong);
}

/* e + COMBINING ACUTE is one grapheme cluster, drawn as the precomposed é; φ + COMBINING DOT
 * ABOVE (φ̇, the parameter box's precession rate) one cluster with the dot over the φ (no
 * advance of its own) rather than beside it. */
static void test_combining_marks(void)
{
    nt_overlay *ov = g_ov;
    nt_image *img = &g_img;
    nt_text *t = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_text_create(NULL, NULL, &t, &err), &err);
    if (!t)
        return;
    const char *texts[] = { "e\xcc\x81", "\xcf\x86\xcc\x87", "\xcf\x89\xcc\x87" };
    for (int i = 0; i < 3; i++) {
        PangoLayout *l = nt_text_layout(t, texts[i], SIZE, 0, 0.0, 0, 0);
        ENSURE(l != NULL);
        if (!l)
            continue;
        /* One grapheme cluster: no cursor position between the base and its mark. */
        gint n = 0;
        const PangoLogAttr *la = pango_layout_get_log_attrs_readonly(l, &n);
        int clusters = 0;
        for (int c = 0; c + 1 < n; c++) /* n = characters + 1 */
            clusters += la[c].is_cursor_position;
        ENSURE_MSG(clusters == 1, "text %d: %d clusters", i, clusters);
    }
    nt_text_destroy(t);
    nt_image pre = { 0 };
    ENSURE(nt_image_create(&pre, W, H, NULL) == NT_OK);
    draw(ov, "e\xcc\x81", 0, img);
    draw(ov, "\xc3\xa9", 0, &pre);
    ENSURE_MSG(diff(&pre, img) < 0.05, "e + U+0301 vs é differ by %.3f", diff(&pre, img));
    /* The dot sits above the φ, inside its advance, not beside it. */
    nt_overlay_text_extents phi, dotted;
    ENSURE_OK(nt_overlay_text_measure(ov, "\xcf\x86", SIZE, 0, &phi, &err), &err);
    ENSURE_OK(nt_overlay_text_measure(ov, "\xcf\x86\xcc\x87", SIZE, 0, &dotted, &err), &err);
    ENSURE_MSG(fabs(dotted.width - phi.width) < 0.5 && dotted.ink.y0 < phi.ink.y0 - 0.05 * SIZE &&
                   dotted.ink.x1 <= phi.ink.x1 + 1.0,
               "φ̇ width %.1f ink %.1f..%.1f top %.1f; φ %.1f %.1f..%.1f top %.1f", dotted.width, dotted.ink.x0,
               dotted.ink.x1, dotted.ink.y0, phi.width, phi.ink.x0, phi.ink.x1, phi.ink.y0);
    nt_image_destroy(&pre);
}

/* The measure is Pango's logical box: a line as tall for "x" as for "Ágy" (ascent + descent),
 * the ink inside it, widths that add up. */
static void test_logical_extents(void)
{
    nt_overlay *ov = g_ov;
    nt_overlay_text_extents a, b, ab;
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_text_measure(ov, "x", 20.0, 0, &a, &err), &err);
    ENSURE_OK(nt_overlay_text_measure(ov, "\xc3\x81gy", 20.0, 0, &b, &err), &err);
    ENSURE_MSG(fabs(a.height - b.height) < 1e-9 && a.height > 20.0 && a.height < 26.0 && a.ascent > 15.0 &&
                   a.ascent < a.height,
               "x %.2f/%.2f, Ágy %.2f/%.2f", a.height, a.ascent, b.height, b.ascent);
    ENSURE_MSG(b.ink.y0 < a.ink.y0 && b.ink.y1 > a.ink.y1 + 2.0 && b.ink.y0 > -b.ascent - 1.0,
               "ink %.1f..%.1f vs %.1f..%.1f", b.ink.y0, b.ink.y1, a.ink.y0, a.ink.y1);
    ENSURE_OK(nt_overlay_text_measure(ov, "xx", 20.0, 0, &ab, &err), &err);
    ENSURE_MSG(fabs(ab.width - 2.0 * a.width) < 0.05, "xx %.2f, x %.2f", ab.width, a.width);
    ENSURE(nt_overlay_text_measure(NULL, "x", 20.0, 0, &a, &err) == NT_ERR_INPUT);
    ENSURE(nt_overlay_text_measure(ov, NULL, 20.0, 0, &a, NULL) == NT_ERR_INPUT);
    ENSURE(nt_overlay_text_measure(ov, "x", 20.0, 0, NULL, NULL) == NT_ERR_INPUT);
    ENSURE(nt_overlay_text_measure(ov, "x", 0.0, 0, &a, NULL) == NT_ERR_INPUT);
    ENSURE(nt_overlay_text_measure(ov, "x", NAN, 0, &a, NULL) == NT_ERR_INPUT);
}

int main(void)
{
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_create(NULL, &g_ov, &err), &err);
    ENSURE(nt_image_create(&g_img, W, H, NULL) == NT_OK);
    if (g_ov && g_img.pixels) {
        RUN(test_sub_and_superscript);
        RUN(test_not_markup_is_drawn_as_written);
        RUN(test_right_to_left);
        RUN(test_combining_marks);
        RUN(test_logical_extents);
    }
    nt_image_destroy(&g_img);
    nt_overlay_destroy(g_ov);
    return nt_test_finish();
}
