/* contact_sheet: lays PNGs out in a labelled grid, each scaled down with a box filter.
 *
 *   contact_sheet -o OUT.png [--cols N] [--scale S] [--title TEXT]
 *                 [--label TEXT] [--bad] FILE [[--label TEXT] [--bad] FILE ...]
 *
 * Cells are filled left to right, top to bottom, N per row (default 3). Each image is reduced
 * by the integer factor S (default 3): every output pixel is the mean of an S x S block. Under
 * it goes its label (by default the file name without ".png"), drawn with the embedded 5x7
 * font below (plus a descender row) and wrapped to the cell width, preferably after '-', '_'
 * or ' '; a newline in TEXT starts a new line. --bad frames the next cell in red (a failed
 * comparison). A file that cannot be read becomes a grey cell with a red cross (the sheet is
 * still written; the exit status is then 1). Exit status 2 on bad arguments or if OUT cannot
 * be written.
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the font: 5 columns x 8 rows ('#' set), rows 0-6 above the baseline, row 7 the descender */

#define GLYPH_W 5
#define GLYPH_H 8
#define ADVANCE 6      /* one blank column between characters */
#define LINE_H 10      /* one blank row and the descender row between lines */

typedef struct {
    char ch;
    const char *rows[GLYPH_H];
} Glyph;

static const Glyph font[] = {
    {'a', {".....", ".....", ".###.", "....#", ".####", "#...#", ".####", "....."}},
    {'b', {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "####.", "....."}},
    {'c', {".....", ".....", ".###.", "#....", "#....", "#...#", ".###.", "....."}},
    {'d', {"....#", "....#", ".##.#", "#..##", "#...#", "#...#", ".####", "....."}},
    {'e', {".....", ".....", ".###.", "#...#", "#####", "#....", ".###.", "....."}},
    {'f', {"..##.", ".#..#", ".#...", "###..", ".#...", ".#...", ".#...", "....."}},
    {'g', {".....", ".....", ".####", "#...#", "#...#", ".####", "....#", ".###."}},
    {'h', {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#", "....."}},
    {'i', {"..#..", ".....", ".##..", "..#..", "..#..", "..#..", ".###.", "....."}},
    {'j', {"...#.", ".....", "..##.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
    {'k', {"#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "....."}},
    {'l', {".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###.", "....."}},
    {'m', {".....", ".....", "##.#.", "#.#.#", "#.#.#", "#...#", "#...#", "....."}},
    {'n', {".....", ".....", "#.##.", "##..#", "#...#", "#...#", "#...#", "....."}},
    {'o', {".....", ".....", ".###.", "#...#", "#...#", "#...#", ".###.", "....."}},
    {'p', {".....", ".....", "####.", "#...#", "#...#", "####.", "#....", "#...."}},
    {'q', {".....", ".....", ".####", "#...#", "#...#", ".####", "....#", "....#"}},
    {'r', {".....", ".....", "#.##.", "##..#", "#....", "#....", "#....", "....."}},
    {'s', {".....", ".....", ".####", "#....", ".###.", "....#", "####.", "....."}},
    {'t', {".#...", ".#...", "###..", ".#...", ".#...", ".#..#", "..##.", "....."}},
    {'u', {".....", ".....", "#...#", "#...#", "#...#", "#..##", ".##.#", "....."}},
    {'v', {".....", ".....", "#...#", "#...#", "#...#", ".#.#.", "..#..", "....."}},
    {'w', {".....", ".....", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#.", "....."}},
    {'x', {".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "....."}},
    {'y', {".....", ".....", "#...#", "#...#", "#...#", ".####", "....#", ".###."}},
    {'z', {".....", ".....", "#####", "...#.", "..#..", ".#...", "#####", "....."}},
    {'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###.", "....."}},
    {'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###.", "....."}},
    {'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####", "....."}},
    {'3', {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###.", "....."}},
    {'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#.", "....."}},
    {'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###.", "....."}},
    {'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###.", "....."}},
    {'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#...", "....."}},
    {'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###.", "....."}},
    {'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##..", "....."}},
    {'-', {".....", ".....", ".....", ".....", "#####", ".....", ".....", "....."}},
    {'_', {".....", ".....", ".....", ".....", ".....", ".....", ".....", "#####"}},
    {' ', {".....", ".....", ".....", ".....", ".....", ".....", ".....", "....."}},
    {'.', {".....", ".....", ".....", ".....", ".....", ".##..", ".##..", "....."}},
    {',', {".....", ".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."}},
    {':', {".....", ".##..", ".##..", ".....", ".##..", ".##..", ".....", "....."}},
    {';', {".....", ".##..", ".##..", ".....", ".##..", "..#..", ".#...", "....."}},
    {'|', {"..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
    {'/', {"....#", "....#", "...#.", "..#..", ".#...", "#....", "#....", "....."}},
    {'(', {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#.", "....."}},
    {')', {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#...", "....."}},
    {'=', {".....", ".....", "#####", ".....", "#####", ".....", ".....", "....."}},
    {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", ".....", "....."}},
    {'>', {".#...", "..#..", "...#.", "....#", "...#.", "..#..", ".#...", "....."}},
    {'<', {"...#.", "..#..", ".#...", "#....", ".#...", "..#..", "...#.", "....."}},
    {'%', {"##..#", "##..#", "...#.", "..#..", ".#...", "#..##", "#..##", "....."}},
};
/* Drawn for a character the font lacks, so that nothing is silently dropped. */
static const Glyph unknown = {'?', {"#####", "#...#", "#...#", "#...#", "#...#", "#...#", "#####", "....."}};

static const Glyph *glyph(char c)
{
    size_t i;
    if (c >= 'A' && c <= 'Z')
        c = (char)(c - 'A' + 'a');
    for (i = 0; i < sizeof font / sizeof font[0]; i++)
        if (font[i].ch == c)
            return &font[i];
    return &unknown;
}

/* ---- images ---------------------------------------------------------------------------- */

typedef struct {
    int w, h;
    unsigned char *rgb; /* w*h*3, top row first */
} Image;

static int load(const char *path, Image *img)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    img->rgb = NULL;
    if (!png_image_begin_read_from_file(&pi, path)) {
        fprintf(stderr, "contact_sheet: %s: %s\n", path, pi.message);
        return 0;
    }
    pi.format = PNG_FORMAT_RGB;
    img->w = (int)pi.width;
    img->h = (int)pi.height;
    img->rgb = malloc(PNG_IMAGE_SIZE(pi));
    if (!img->rgb || !png_image_finish_read(&pi, NULL, img->rgb, 0, NULL)) {
        fprintf(stderr, "contact_sheet: %s: %s\n", path, pi.message);
        png_image_free(&pi);
        free(img->rgb);
        img->rgb = NULL;
        return 0;
    }
    return 1;
}

/* The box filter: each output pixel is the rounded mean of a scale x scale block. */
static Image shrink(const Image *in, int scale)
{
    Image out;
    int x, y, c, i, j;
    out.w = in->w / scale;
    out.h = in->h / scale;
    if (out.w < 1) out.w = 1;
    if (out.h < 1) out.h = 1;
    out.rgb = malloc((size_t)out.w * (size_t)out.h * 3);
    if (!out.rgb) {
        fprintf(stderr, "contact_sheet: out of memory\n");
        exit(2);
    }
    for (y = 0; y < out.h; y++)
        for (x = 0; x < out.w; x++)
            for (c = 0; c < 3; c++) {
                int sum = 0, n = 0;
                for (j = 0; j < scale; j++)
                    for (i = 0; i < scale; i++) {
                        int sx = x * scale + i, sy = y * scale + j;
                        if (sx >= in->w || sy >= in->h)
                            continue;
                        sum += in->rgb[((size_t)sy * (size_t)in->w + (size_t)sx) * 3 + (size_t)c];
                        n++;
                    }
                out.rgb[((size_t)y * (size_t)out.w + (size_t)x) * 3 + (size_t)c] =
                    (unsigned char)(n ? (sum + n / 2) / n : 0);
            }
    return out;
}

/* ---- the sheet ------------------------------------------------------------------------- */

typedef struct {
    const char *path;
    char *label;
    int bad;
    Image img; /* scaled; rgb NULL if the file could not be read */
    int nlines;
    char **lines;
} Cell;

static Image sheet;

static void put(int x, int y, const unsigned char *color)
{
    unsigned char *p;
    if (x < 0 || y < 0 || x >= sheet.w || y >= sheet.h)
        return;
    p = sheet.rgb + ((size_t)y * (size_t)sheet.w + (size_t)x) * 3;
    p[0] = color[0];
    p[1] = color[1];
    p[2] = color[2];
}

static void fill(int x0, int y0, int w, int h, const unsigned char *color)
{
    int x, y;
    for (y = y0; y < y0 + h; y++)
        for (x = x0; x < x0 + w; x++)
            put(x, y, color);
}

static void text(int x, int y, const char *s, const unsigned char *color)
{
    for (; *s; s++, x += ADVANCE) {
        const Glyph *g = glyph(*s);
        int r, c;
        for (r = 0; r < GLYPH_H; r++)
            for (c = 0; c < GLYPH_W; c++)
                if (g->rows[r][c] == '#')
                    put(x + c, y + r, color);
    }
}

static char *dup_range(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (!d) {
        fprintf(stderr, "contact_sheet: out of memory\n");
        exit(2);
    }
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

static void add_line(Cell *cell, const char *s, size_t n)
{
    char **lines = realloc(cell->lines, sizeof *lines * (size_t)(cell->nlines + 1));
    if (!lines) {
        fprintf(stderr, "contact_sheet: out of memory\n");
        exit(2);
    }
    cell->lines = lines;
    cell->lines[cell->nlines++] = dup_range(s, n);
}

/* Splits the label into lines of at most max_chars, breaking after '-', '_' or ' ' when it can. */
static void wrap(Cell *cell, size_t max_chars)
{
    const char *s = cell->label;
    if (max_chars < 1)
        max_chars = 1;
    while (*s) {
        size_t len = strcspn(s, "\n"), cut;
        if (len <= max_chars) {
            add_line(cell, s, len);
            s += len;
        } else {
            cut = max_chars;
            while (cut > max_chars / 2 && s[cut - 1] != '-' && s[cut - 1] != '_' && s[cut - 1] != ' ')
                cut--;
            if (cut <= max_chars / 2)
                cut = max_chars;
            add_line(cell, s, cut);
            s += cut;
        }
        if (*s == '\n')
            s++;
    }
}

static int save(const char *path)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = (png_uint_32)sheet.w;
    pi.height = (png_uint_32)sheet.h;
    pi.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&pi, path, 0, sheet.rgb, 0, NULL)) {
        fprintf(stderr, "contact_sheet: cannot write %s: %s\n", path, pi.message);
        return 0;
    }
    return 1;
}

static void usage(void)
{
    fprintf(stderr, "usage: contact_sheet -o OUT.png [--cols N] [--scale S] [--title TEXT]\n"
                    "                     [--label TEXT] [--bad] FILE ...\n");
    exit(2);
}

static int positive(const char *s)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < 1 || v > 64) {
        fprintf(stderr, "contact_sheet: '%s' is not an integer in 1..64\n", s);
        exit(2);
    }
    return (int)v;
}

int main(int argc, char **argv)
{
    static const unsigned char background[3] = {24, 24, 28}, ink[3] = {235, 235, 235},
                               missing_bg[3] = {70, 70, 70}, red[3] = {230, 40, 40},
                               title_ink[3] = {255, 220, 120};
    const int pad = 8, frame = 2;
    const char *out = NULL, *title = NULL, *pending_label = NULL;
    int cols = 3, scale = 3, pending_bad = 0, ncells = 0, i, rows, cell_w = 0, img_h = 0;
    int max_lines = 1, cell_h, title_h, unreadable = 0;
    size_t max_chars;
    Cell *cells = calloc((size_t)argc, sizeof *cells);

    if (!cells)
        return 2;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            out = argv[++i];
        else if (strcmp(argv[i], "--cols") == 0 && i + 1 < argc)
            cols = positive(argv[++i]);
        else if (strcmp(argv[i], "--scale") == 0 && i + 1 < argc)
            scale = positive(argv[++i]);
        else if (strcmp(argv[i], "--title") == 0 && i + 1 < argc)
            title = argv[++i];
        else if (strcmp(argv[i], "--label") == 0 && i + 1 < argc)
            pending_label = argv[++i];
        else if (strcmp(argv[i], "--bad") == 0)
            pending_bad = 1;
        else if (argv[i][0] == '-' && argv[i][1] == '-')
            usage();
        else {
            Cell *c = &cells[ncells++];
            c->path = argv[i];
            if (pending_label) {
                c->label = dup_range(pending_label, strlen(pending_label));
            } else {
                const char *base = strrchr(argv[i], '/');
                size_t n;
                base = base ? base + 1 : argv[i];
                n = strlen(base);
                if (n > 4 && strcmp(base + n - 4, ".png") == 0)
                    n -= 4;
                c->label = dup_range(base, n);
            }
            c->bad = pending_bad;
            pending_label = NULL;
            pending_bad = 0;
        }
    }
    if (!out || ncells == 0)
        usage();

    /* Load and shrink everything first: the cell size is the largest scaled image. */
    for (i = 0; i < ncells; i++) {
        Image full;
        if (load(cells[i].path, &full)) {
            cells[i].img = shrink(&full, scale);
            free(full.rgb);
            if (cells[i].img.w > cell_w) cell_w = cells[i].img.w;
            if (cells[i].img.h > img_h) img_h = cells[i].img.h;
        } else {
            cells[i].img.rgb = NULL;
            unreadable = 1;
        }
    }
    if (cell_w == 0) { /* nothing readable: placeholder cells of a 640x480 render */
        cell_w = 640 / scale;
        img_h = 480 / scale;
    }
    if (cell_w < 16 * ADVANCE)
        cell_w = 16 * ADVANCE;
    max_chars = (size_t)(cell_w / ADVANCE);
    for (i = 0; i < ncells; i++) {
        wrap(&cells[i], max_chars);
        if (cells[i].nlines > max_lines) max_lines = cells[i].nlines;
    }

    if (cols > ncells)
        cols = ncells;
    rows = (ncells + cols - 1) / cols;
    cell_h = img_h + 4 + max_lines * LINE_H;
    title_h = title ? LINE_H + pad : 0;
    sheet.w = pad + cols * (cell_w + pad);
    sheet.h = pad + title_h + rows * (cell_h + pad);
    sheet.rgb = malloc((size_t)sheet.w * (size_t)sheet.h * 3);
    if (!sheet.rgb)
        return 2;
    fill(0, 0, sheet.w, sheet.h, background);
    if (title)
        text(pad, pad, title, title_ink);

    for (i = 0; i < ncells; i++) {
        const Cell *c = &cells[i];
        int x0 = pad + (i % cols) * (cell_w + pad);
        int y0 = pad + title_h + (i / cols) * (cell_h + pad);
        int x, y, l;
        if (c->bad)
            fill(x0 - frame, y0 - frame, cell_w + 2 * frame, cell_h + 2 * frame, red);
        if (c->bad)
            fill(x0, y0, cell_w, cell_h, background);
        if (c->img.rgb) {
            int ix = x0 + (cell_w - c->img.w) / 2;
            for (y = 0; y < c->img.h; y++)
                for (x = 0; x < c->img.w; x++)
                    put(ix + x, y0 + y,
                        c->img.rgb + ((size_t)y * (size_t)c->img.w + (size_t)x) * 3);
        } else {
            /* unreadable: a grey box with a red cross */
            int d;
            fill(x0, y0, cell_w, img_h, missing_bg);
            for (d = 0; d < cell_w; d++) {
                int yy = d * img_h / cell_w;
                put(x0 + d, y0 + yy, red);
                put(x0 + d, y0 + img_h - 1 - yy, red);
            }
        }
        for (l = 0; l < c->nlines; l++)
            text(x0, y0 + img_h + 4 + l * LINE_H, c->lines[l], c->bad ? red : ink);
    }

    if (!save(out))
        return 2;
    for (i = 0; i < ncells; i++) {
        int l;
        for (l = 0; l < cells[i].nlines; l++)
            free(cells[i].lines[l]);
        free(cells[i].lines);
        free(cells[i].label);
        free(cells[i].img.rgb);
    }
    free(cells);
    free(sheet.rgb);
    return unreadable ? 1 : 0;
}
