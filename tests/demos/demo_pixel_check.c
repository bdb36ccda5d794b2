/* demo_pixel_check: the hand-checked pixels of the tutorial demos (design/demos.md), asserted
 * exactly within +-1 level per channel on one render (Mesa's or glshim's).
 *
 *   demo_pixel_check tutorial14-default FILE   sphere poles and background of tutorial 14
 *   demo_pixel_check tutorial15-lamp FILE      the lamp ball shows its emission (255, 230, 153)
 *   demo_pixel_check tutorial15-dark-lamp FILE the lamp ball is black (emission off)
 *
 * Prints every assertion; exit status 0 if all hold, 1 if one fails, 2 on bad input.
 */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    int w, h;
    unsigned char *rgb; /* w*h*3, top row first */
} Image;

static Image img;
static int failures;

static int load(const char *path)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path)) {
        fprintf(stderr, "demo_pixel_check: %s: %s\n", path, pi.message);
        return 0;
    }
    pi.format = PNG_FORMAT_RGB;
    img.w = (int)pi.width;
    img.h = (int)pi.height;
    img.rgb = malloc(PNG_IMAGE_SIZE(pi));
    if (!img.rgb || !png_image_finish_read(&pi, NULL, img.rgb, 0, NULL)) {
        fprintf(stderr, "demo_pixel_check: %s: %s\n", path, pi.message);
        png_image_free(&pi);
        return 0;
    }
    return 1;
}

static double at(int x, int y, int c)
{
    return img.rgb[((size_t)y * (size_t)img.w + (size_t)x) * 3 + (size_t)c];
}

/* One assertion: |measured - expected| <= 1 in every channel. */
static void expect(const char *what, const double got[3], int r, int g, int b)
{
    const int want[3] = {r, g, b};
    int c, ok = 1;
    for (c = 0; c < 3; c++)
        if (fabs(got[c] - want[c]) > 1.0)
            ok = 0;
    printf("%s %s: (%.2f, %.2f, %.2f), expected (%d, %d, %d) +-1\n", ok ? "ok  " : "FAIL", what,
           got[0], got[1], got[2], r, g, b);
    if (!ok)
        failures++;
}

static void expect_pixel(const char *what, int x, int y, int r, int g, int b)
{
    double got[3];
    char label[160];
    int c;
    for (c = 0; c < 3; c++)
        got[c] = at(x, y, c);
    snprintf(label, sizeof label, "%s, pixel (%d, %d)", what, x, y);
    expect(label, got, r, g, b);
}

/* NOTE: why the sphere centres are estimated, not read from one pixel.
 *
 * Tutorial 14 renders 600x450 with glOrtho(-6, 6, -4.5, 4.5): exactly 50 pixels per unit, the
 * window origin at object (-6, -4.5). A sphere at (cx, cy) has its pole (the vertex with normal
 * (0, 0, 1) facing the viewer: glutSolidSphere's stacks run along z) at window
 * x = 50 (cx + 6), y = 50 (cy + 4.5). For cx = -3.75 that is x = 112.5, the centre of pixel
 * column 112; for cy = 3 it is y = 375.0 (cy = 0: y = 225.0), a boundary between two pixel rows.
 * PNG rows count from the top (row = 449 - window row), so the row-1 pole lies between PNG rows
 * 74 and 75 (row 2: between 224 and 225), and no pixel centre is at the pole.
 *
 * The pixel centres half a pixel above and below it lie on the fan edges from the pole to the
 * first ring vertices straight above and below (16 slices: every 22.5 degrees, so 90 and 270
 * are vertices; the ring is sin(11.25 deg) * 50 = 9.75 px away), where Gouraud interpolation is
 * linear. The light's tilt (direction (0, 3, 2)) makes the color change by about 3 levels/px in
 * blue there, so a single pixel misses the pole's value by up to 5 levels (row 1 column 2: 154
 * and 146 for a red of 150). The plain average of the two is the pole only when both sides have
 * the same gradient: it is within 0.5 of it for the diffuse-only spheres, but row 1 column 2's
 * upper ring vertices saturate (per-vertex clamp of diffuse + specular > 1), so its average is
 * 2.5 levels low in blue (205.5, 246.5 against 207, 249).
 *
 * So the estimate is exact for piecewise linear shading: on each side, extrapolate linearly
 * from the pixels at 0.5 and 1.5 px to the pole, p = 1.5 p(0.5) - 0.5 p(1.5) (both pixels lie in
 * the same fan triangle), and average the two sides to halve the quantisation error. Measured on
 * llvmpipe this gives (14.0, 71.25, 113.0), (85.5, 142.0, 184.75) and (150.0, 206.5, 249.0).
 * The expected values are the spec's pole colors: light (0, 3, 2)/sqrt(13), n.L = 0.5547,
 * n.h = 0.8817 (non-local viewer), scene ambient 0.4:
 *   row 1 col 1: 0.5547 * (0.1, 0.5, 0.8) = (14.1, 70.7, 113.2) -> (14, 71, 113)
 *   row 2 col 1: + 0.4 * 0.7 = 0.28                              -> (86, 142, 185)
 *   row 1 col 2: + 0.8817^5 = 0.5328 specular                    -> (150, 207, 249)
 * (the column-2 highlight itself peaks 27 px above the pole, where n.h = 1). */
static void expect_pole(const char *what, int x, int row_above, int r, int g, int b)
{
    double got[3];
    int c;
    char label[200];
    for (c = 0; c < 3; c++) {
        double above = 1.5 * at(x, row_above, c) - 0.5 * at(x, row_above - 1, c);
        double below = 1.5 * at(x, row_above + 1, c) - 0.5 * at(x, row_above + 2, c);
        got[c] = 0.5 * (above + below);
    }
    snprintf(label, sizeof label, "%s, pole at column %d between rows %d/%d (estimated)", what, x,
             row_above, row_above + 1);
    expect(label, got, r, g, b);
}

static int tutorial14_default(void)
{
    if (img.w != 600 || img.h != 450) {
        fprintf(stderr, "demo_pixel_check: tutorial 14 renders 600x450, not %dx%d\n", img.w, img.h);
        return 2;
    }
    expect_pole("row 1 column 1 (diffuse only)", 112, 74, 14, 71, 113);
    expect_pole("row 2 column 1 (ambient 0.7)", 112, 224, 86, 142, 185);
    expect_pole("row 1 column 2 (specular, shininess 5)", 237, 74, 150, 207, 249);
    /* the clear color (0, 0.1, 0.1): 25.5 rounds to 26; corners and the gap between the rows
     * and columns of spheres (object (0, -1.5)) */
    expect_pixel("background", 0, 0, 0, 26, 26);
    expect_pixel("background", 599, 449, 0, 26, 26);
    expect_pixel("background", 300, 300, 0, 26, 26);
    return 0;
}

/* Tutorial 15 at theta = 45 degrees: the lamp's centre is at (2 cos 45, 1, -2 sin 45) =
 * (1.414, 1, -1.414). gluLookAt(0, 4, 8, 0, 0, 0, 0, 1, 0) puts it at eye (1.414, 1.527, -9.762);
 * gluPerspective(45) on 640x480 has a focal length of 240 / tan(22.5 deg) = 579.4 px, so its
 * centre projects near (404, 149) (PNG rows from the top) with a radius of
 * 579.4 * 0.25 / 9.76 = 14.8 px. Measured: the ball's pixels span columns 389-418 and rows
 * 134-163, 702 of them, centre (403.5, 148.5). Every pixel within 12 px of that centre (2.8 px
 * inside the silhouette, about 450 pixels) must be the ball's color, and at least 650 pixels
 * of the image must have it. */
static int lamp_disc(const char *what, int r, int g, int b)
{
    const double cx = 403.5, cy = 148.5, radius = 12.0;
    int x, y, inside = 0, bad = 0, count = 0, bx = -1, by = -1;
    if (img.w != 640 || img.h != 480) {
        fprintf(stderr, "demo_pixel_check: tutorial 15 renders 640x480, not %dx%d\n", img.w, img.h);
        return 2;
    }
    for (y = 0; y < img.h; y++)
        for (x = 0; x < img.w; x++) {
            int near = fabs(at(x, y, 0) - r) <= 1 && fabs(at(x, y, 1) - g) <= 1 &&
                       fabs(at(x, y, 2) - b) <= 1;
            double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
            if (near)
                count++;
            if (dx * dx + dy * dy <= radius * radius) {
                inside++;
                if (!near) {
                    if (bad == 0) {
                        bx = x;
                        by = y;
                    }
                    bad++;
                }
            }
        }
    printf("%s %s: %d of %d pixels within 12 px of (403.5, 148.5) are (%d, %d, %d) +-1",
           bad ? "FAIL" : "ok  ", what, inside - bad, inside, r, g, b);
    if (bad)
        printf("; first miss (%d, %d) = (%.0f, %.0f, %.0f)", bx, by, at(bx, by, 0), at(bx, by, 1),
               at(bx, by, 2));
    printf("\n");
    if (bad)
        failures++;
    printf("%s %s: %d pixels of the image are (%d, %d, %d) +-1, expected at least 650 (the ball)\n",
           count >= 650 ? "ok  " : "FAIL", what, count, r, g, b);
    if (count < 650)
        failures++;
    expect_pixel(what, 403, 148, r, g, b);
    return 0;
}

int main(int argc, char **argv)
{
    int rc;
    if (argc != 3) {
        fprintf(stderr, "usage: demo_pixel_check tutorial14-default|tutorial15-lamp|"
                        "tutorial15-dark-lamp FILE\n");
        return 2;
    }
    if (!load(argv[2]))
        return 2;
    if (strcmp(argv[1], "tutorial14-default") == 0)
        rc = tutorial14_default();
    else if (strcmp(argv[1], "tutorial15-lamp") == 0)
        /* emission (1, 0.9, 0.6): 0.9 * 255 = 229.5, which llvmpipe stores as 229 or 230 */
        rc = lamp_disc("lamp ball = its emission", 255, 230, 153);
    else if (strcmp(argv[1], "tutorial15-dark-lamp") == 0)
        /* no emission, black ambient/diffuse/specular: its own light is inside it (n.L < 0) */
        rc = lamp_disc("lamp ball without emission = black", 0, 0, 0);
    else {
        fprintf(stderr, "demo_pixel_check: unknown check '%s'\n", argv[1]);
        return 2;
    }
    free(img.rgb);
    if (rc)
        return rc;
    printf("%s\n", failures ? "FAIL" : "PASS");
    return failures ? 1 : 0;
}
