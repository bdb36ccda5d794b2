/* A plain OSMesa + GL 1.x program (no glshim calls): lights one triangle into an OSMesa buffer
 * and prints the pixel. Linked as the README says, glshim first (-lglshim -lOSMesa). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

int main(void) {
    static unsigned char buffer[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) { fprintf(stderr, "OSMesaCreateContextExt returned NULL\n"); return 2; }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64)) { fprintf(stderr, "no make-current\n"); return 2; }
    glClearColor(0.0f, 0.0f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
    glFinish();
    const unsigned char* p = buffer + (16 * 64 + 16) * 4;
    printf("pixel %d %d %d\n", p[0], p[1], p[2]);
    OSMesaDestroyContext(ctx);
    return 0;
}
