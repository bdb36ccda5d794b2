/* png_compare: compares two PNG renders of the same demo state (8-bit; alpha is ignored).
 *
 *   png_compare REF OTHER [--max-mean M] [--max-over2-percent P]
 *                         [--diff OUT.png | --diff-on-fail OUT.png] [--amplify K]
 *
 * Prints one line:
 *   mean=<mean |a-b| over every RGB channel of every pixel, in 1/255 units>
 *   over2=<pixels with any channel differing by more than 2/255> pixels=<w*h>
 *   over2_pct=<over2 as a percentage of the pixels> max=<largest channel difference>
 * The diff image is min(255, K * |a-b|) per channel (K = 32 by default, so a difference of one
 * level shows as 32 and eight or more saturate; identical pixels are black). --diff writes it
 * always, --diff-on-fail only when a threshold is exceeded.
 *
 * Exit status: 0 within the thresholds (or none given), 1 a threshold exceeded, 2 an image is
 * missing or unreadable or the sizes differ (a missing reference is a failure, never a pass).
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
        fprintf(stderr, "png_compare: %s: %s\n", path, pi.message);
        return 0;
    }
    pi.format = PNG_FORMAT_RGB;
    img->w = (int)pi.width;
    img->h = (int)pi.height;
    img->rgb = malloc(PNG_IMAGE_SIZE(pi));
    if (!img->rgb || !png_image_finish_read(&pi, NULL, img->rgb, 0, NULL)) {
        fprintf(stderr, "png_compare: %s: %s\n", path, pi.message);
        png_image_free(&pi);
        free(img->rgb);
        img->rgb = NULL;
        return 0;
    }
    return 1;
}

static int save(const char *path, int w, int h, const unsigned char *rgb)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = (png_uint_32)w;
    pi.height = (png_uint_32)h;
    pi.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&pi, path, 0, rgb, 0, NULL)) {
        fprintf(stderr, "png_compare: cannot write %s: %s\n", path, pi.message);
        return 0;
    }
    return 1;
}

static void usage(void)
{
    fprintf(stderr, "usage: png_compare REF OTHER [--max-mean M] [--max-over2-percent P]\n"
                    "                   [--diff OUT.png | --diff-on-fail OUT.png] [--amplify K]\n");
    exit(2);
}

static double number(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || v < 0.0) {
        fprintf(stderr, "png_compare: '%s' is not a non-negative number\n", s);
        exit(2);
    }
    return v;
}

int main(int argc, char **argv)
{
    Image a, b;
    const char *diff_path = NULL;
    int diff_always = 0, i, amplify = 32, failed = 0, maxd = 0;
    double max_mean = -1.0, max_over2_pct = -1.0, mean, pct;
    unsigned long long sum = 0, over2 = 0, npix;
    unsigned char *diff = NULL;
    size_t p;

    if (argc < 3)
        usage();
    for (i = 3; i < argc; i++) {
        if (i + 1 >= argc)
            usage();
        if (strcmp(argv[i], "--max-mean") == 0)
            max_mean = number(argv[++i]);
        else if (strcmp(argv[i], "--max-over2-percent") == 0)
            max_over2_pct = number(argv[++i]);
        else if (strcmp(argv[i], "--diff") == 0) {
            diff_path = argv[++i];
            diff_always = 1;
        } else if (strcmp(argv[i], "--diff-on-fail") == 0) {
            diff_path = argv[++i];
            diff_always = 0;
        } else if (strcmp(argv[i], "--amplify") == 0)
            amplify = (int)number(argv[++i]);
        else
            usage();
    }

    if (!load(argv[1], &a)) {
        fprintf(stderr, "png_compare: FAIL: the reference %s is missing or unreadable\n", argv[1]);
        return 2;
    }
    if (!load(argv[2], &b)) {
        fprintf(stderr, "png_compare: FAIL: %s is missing or unreadable\n", argv[2]);
        return 2;
    }
    if (a.w != b.w || a.h != b.h) {
        fprintf(stderr, "png_compare: FAIL: sizes differ: %dx%d (%s) vs %dx%d (%s)\n", a.w, a.h,
                argv[1], b.w, b.h, argv[2]);
        return 2;
    }

    npix = (unsigned long long)a.w * (unsigned long long)a.h;
    if (diff_path)
        diff = malloc((size_t)npix * 3);
    for (p = 0; p < (size_t)npix; p++) {
        int c, pixel_max = 0;
        for (c = 0; c < 3; c++) {
            int d = abs((int)a.rgb[p * 3 + (size_t)c] - (int)b.rgb[p * 3 + (size_t)c]);
            int amp = d * amplify;
            sum += (unsigned long long)d;
            if (d > pixel_max)
                pixel_max = d;
            if (diff)
                diff[p * 3 + (size_t)c] = (unsigned char)(amp > 255 ? 255 : amp);
        }
        if (pixel_max > 2)
            over2++;
        if (pixel_max > maxd)
            maxd = pixel_max;
    }
    mean = npix ? (double)sum / (3.0 * (double)npix) : 0.0;
    pct = npix ? 100.0 * (double)over2 / (double)npix : 0.0;
    printf("mean=%.6f over2=%llu pixels=%llu over2_pct=%.4f max=%d\n", mean, over2, npix, pct,
           maxd);

    if (max_mean >= 0.0 && mean > max_mean) {
        fprintf(stderr, "png_compare: FAIL: mean absolute difference %.4f/255 > %g/255\n", mean,
                max_mean);
        failed = 1;
    }
    if (max_over2_pct >= 0.0 && pct > max_over2_pct) {
        fprintf(stderr, "png_compare: FAIL: %llu pixels (%.4f %%) differ by more than 2/255 > %g %%\n",
                over2, pct, max_over2_pct);
        failed = 1;
    }
    if (diff && (diff_always || failed)) {
        if (!save(diff_path, a.w, a.h, diff))
            return 2;
        fprintf(stderr, "png_compare: wrote the difference image %s (|a-b| x %d)\n", diff_path,
                amplify);
    }
    free(diff);
    free(a.rgb);
    free(b.rgb);
    return failed;
}
