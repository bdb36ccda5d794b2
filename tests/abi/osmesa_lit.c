/* A plain OSMesa + GL 1.x program (no glshim calls): lights one triangle into an OSMesa buffer
 * and prints the pixel. Linked as the README says, glshim first (-lglshim -lOSMesa). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

#include "lit_triangle.h"

int main(void) {
    static unsigned char buffer[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) { fprintf(stderr, "OSMesaCreateContextExt returned NULL\n"); return 2; }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64)) { fprintf(stderr, "no make-current\n"); return 2; }
    const struct LitTriangleGL scene = LIT_TRIANGLE_LINKED;
    draw_lit_triangle(&scene, buffer);
    OSMesaDestroyContext(ctx);
    return 0;
}
