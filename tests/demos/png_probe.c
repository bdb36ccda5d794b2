/* png_probe: prints pixels of a PNG (8-bit RGB/RGBA/grey), origin at the top-left.
 *
 *   png_probe FILE                         size
 *   png_probe FILE X Y [X Y ...]           "X Y R G B" per pixel
 *   png_probe FILE --max X0 Y0 X1 Y1       brightest pixel (R+G+B) in the inclusive rectangle
 *   png_probe FILE --count R G B [TOL]     how many pixels are within TOL (default 0) of R G B
 *   png_probe FILE --bbox R G B [TOL]      bounding box and centre of those pixels
 *   png_probe FILE --diff OTHER            max channel difference and differing pixel count
 *
 * Exit status 0 on success, 1 on bad input.
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    int w, h;
    unsigned char *rgb; /* w*h*3, top row first */
} Image;

static int load(const char *path, Image *img)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path)) {
        fprintf(stderr, "png_probe: %s: %s\n", path, pi.message);
        return 0;
    }
    pi.format = PNG_FORMAT_RGB;
    img->w = (int)pi.width;
    img->h = (int)pi.height;
    img->rgb = malloc(PNG_IMAGE_SIZE(pi));
    if (!img->rgb || !png_image_finish_read(&pi, NULL, img->rgb, 0, NULL)) {
        fprintf(stderr, "png_probe: %s: %s\n", path, pi.message);
        png_image_free(&pi);
        return 0;
    }
    return 1;
}

static const unsigned char *at(const Image *img, int x, int y)
{
    return img->rgb + ((size_t)y * (size_t)img->w + (size_t)x) * 3;
}

static int near_color(const unsigned char *p, int r, int g, int b, int tol)
{
    return abs(p[0] - r) <= tol && abs(p[1] - g) <= tol && abs(p[2] - b) <= tol;
}

int main(int argc, char **argv)
{
    Image img;
    int i;
    if (argc < 2) {
        fprintf(stderr, "usage: png_probe FILE [X Y ...|--max X0 Y0 X1 Y1|--count R G B [TOL]|"
                        "--bbox R G B [TOL]|--diff OTHER]\n");
        return 1;
    }
    if (!load(argv[1], &img))
        return 1;
    if (argc == 2) {
        printf("%d %d\n", img.w, img.h);
        return 0;
    }
    if (strcmp(argv[2], "--max") == 0 && argc == 7) {
        int x0 = atoi(argv[3]), y0 = atoi(argv[4]), x1 = atoi(argv[5]), y1 = atoi(argv[6]);
        int bx = -1, by = -1, best = -1, x, y;
        for (y = y0; y <= y1; y++)
            for (x = x0; x <= x1; x++) {
                const unsigned char *p;
                if (x < 0 || y < 0 || x >= img.w || y >= img.h)
                    continue;
                p = at(&img, x, y);
                if (p[0] + p[1] + p[2] > best) {
                    best = p[0] + p[1] + p[2];
                    bx = x;
                    by = y;
                }
            }
        if (bx < 0)
            return 1;
        printf("%d %d %d %d %d\n", bx, by, at(&img, bx, by)[0], at(&img, bx, by)[1],
               at(&img, bx, by)[2]);
        return 0;
    }
    if ((strcmp(argv[2], "--count") == 0 || strcmp(argv[2], "--bbox") == 0) &&
        (argc == 6 || argc == 7)) {
        int r = atoi(argv[3]), g = atoi(argv[4]), b = atoi(argv[5]);
        int tol = argc == 7 ? atoi(argv[6]) : 0;
        int x, y, n = 0, minx = img.w, miny = img.h, maxx = -1, maxy = -1;
        for (y = 0; y < img.h; y++)
            for (x = 0; x < img.w; x++)
                if (near_color(at(&img, x, y), r, g, b, tol)) {
                    n++;
                    if (x < minx) minx = x;
                    if (y < miny) miny = y;
                    if (x > maxx) maxx = x;
                    if (y > maxy) maxy = y;
                }
        if (argv[2][2] == 'c')
            printf("%d\n", n);
        else if (n == 0)
            printf("none\n");
        else
            printf("%d %d %d %d centre %d %d count %d\n", minx, miny, maxx, maxy,
                   (minx + maxx) / 2, (miny + maxy) / 2, n);
        return 0;
    }
    if (strcmp(argv[2], "--diff") == 0 && argc == 4) {
        Image other;
        int x, y, c, maxd = 0, n = 0;
        if (!load(argv[3], &other))
            return 1;
        if (other.w != img.w || other.h != img.h) {
            printf("size differs: %dx%d vs %dx%d\n", img.w, img.h, other.w, other.h);
            return 1;
        }
        for (y = 0; y < img.h; y++)
            for (x = 0; x < img.w; x++) {
                int d = 0;
                for (c = 0; c < 3; c++) {
                    int e = abs(at(&img, x, y)[c] - at(&other, x, y)[c]);
                    if (e > d) d = e;
                }
                if (d) n++;
                if (d > maxd) maxd = d;
            }
        printf("max %d differing %d\n", maxd, n);
        return 0;
    }
    if (argc % 2 != 0) {
        fprintf(stderr, "png_probe: coordinates come in X Y pairs\n");
        return 1;
    }
    for (i = 2; i + 1 < argc; i += 2) {
        int x = atoi(argv[i]), y = atoi(argv[i + 1]);
        const unsigned char *p;
        if (x < 0 || y < 0 || x >= img.w || y >= img.h) {
            fprintf(stderr, "png_probe: %d %d is outside %dx%d\n", x, y, img.w, img.h);
            return 1;
        }
        p = at(&img, x, y);
        printf("%d %d %d %d %d\n", x, y, p[0], p[1], p[2]);
    }
    return 0;
}
