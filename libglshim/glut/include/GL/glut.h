/* glshim's headless GLUT: the GLUT subset the tutorial demos use, same names, signatures and
 * constants as freeglut's <GL/glut.h>, rendered into an OSMesa buffer (libglshim_glut.so).
 *
 * Only what libglshim_glut implements is declared, so a program that needs more fails at compile
 * time rather than at run time. What to render is chosen by glutInit's own arguments (removed
 * from argv) or the environment; see libglshim/glut/README.md:
 *   --glut-frames N     GLSHIM_GLUT_FRAMES   frames to run, then exit(0) from glutMainLoop
 *   --glut-keys SEQ     GLSHIM_GLUT_KEYS     input injected through the callbacks
 *   --glut-out FILE     GLSHIM_GLUT_OUT      PNG of the last frame (FILE with %d: every frame)
 *   --glut-frame-ms MS  GLSHIM_GLUT_FRAME_MS virtual clock step per frame (default 1000/60)
 *   --glut-readback buffer|readpixels        where the PNG's pixels come from
 */
#ifndef __GLUT_H__
#define __GLUT_H__

#include <GL/gl.h>
#include <GL/glu.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Not freeglut: no FREEGLUT macro, so programs do not reach for freeglut extensions. */
#define GLUT_API_VERSION 4
#define GLUT_XLIB_IMPLEMENTATION 13
#define GLSHIM_HEADLESS_GLUT 1

/* Special key codes (glutSpecialFunc). */
#define GLUT_KEY_F1 0x0001
#define GLUT_KEY_F2 0x0002
#define GLUT_KEY_F3 0x0003
#define GLUT_KEY_F4 0x0004
#define GLUT_KEY_F5 0x0005
#define GLUT_KEY_F6 0x0006
#define GLUT_KEY_F7 0x0007
#define GLUT_KEY_F8 0x0008
#define GLUT_KEY_F9 0x0009
#define GLUT_KEY_F10 0x000A
#define GLUT_KEY_F11 0x000B
#define GLUT_KEY_F12 0x000C
#define GLUT_KEY_LEFT 0x0064
#define GLUT_KEY_UP 0x0065
#define GLUT_KEY_RIGHT 0x0066
#define GLUT_KEY_DOWN 0x0067
#define GLUT_KEY_PAGE_UP 0x0068
#define GLUT_KEY_PAGE_DOWN 0x0069
#define GLUT_KEY_HOME 0x006A
#define GLUT_KEY_END 0x006B
#define GLUT_KEY_INSERT 0x006C

/* Mouse buttons and states. */
#define GLUT_LEFT_BUTTON 0x0000
#define GLUT_MIDDLE_BUTTON 0x0001
#define GLUT_RIGHT_BUTTON 0x0002
#define GLUT_DOWN 0x0000
#define GLUT_UP 0x0001
#define GLUT_LEFT 0x0000
#define GLUT_ENTERED 0x0001

/* Display mode bits. */
#define GLUT_RGB 0x0000
#define GLUT_RGBA 0x0000
#define GLUT_INDEX 0x0001
#define GLUT_SINGLE 0x0000
#define GLUT_DOUBLE 0x0002
#define GLUT_ACCUM 0x0004
#define GLUT_ALPHA 0x0008
#define GLUT_DEPTH 0x0010
#define GLUT_STENCIL 0x0020
#define GLUT_MULTISAMPLE 0x0080
#define GLUT_STEREO 0x0100
#define GLUT_LUMINANCE 0x0200

/* glutGet queries. */
#define GLUT_WINDOW_X 0x0064
#define GLUT_WINDOW_Y 0x0065
#define GLUT_WINDOW_WIDTH 0x0066
#define GLUT_WINDOW_HEIGHT 0x0067
#define GLUT_WINDOW_BUFFER_SIZE 0x0068
#define GLUT_WINDOW_STENCIL_SIZE 0x0069
#define GLUT_WINDOW_DEPTH_SIZE 0x006A
#define GLUT_WINDOW_RED_SIZE 0x006B
#define GLUT_WINDOW_GREEN_SIZE 0x006C
#define GLUT_WINDOW_BLUE_SIZE 0x006D
#define GLUT_WINDOW_ALPHA_SIZE 0x006E
#define GLUT_WINDOW_ACCUM_RED_SIZE 0x006F
#define GLUT_WINDOW_ACCUM_GREEN_SIZE 0x0070
#define GLUT_WINDOW_ACCUM_BLUE_SIZE 0x0071
#define GLUT_WINDOW_ACCUM_ALPHA_SIZE 0x0072
#define GLUT_WINDOW_DOUBLEBUFFER 0x0073
#define GLUT_WINDOW_RGBA 0x0074
#define GLUT_WINDOW_PARENT 0x0075
#define GLUT_WINDOW_NUM_CHILDREN 0x0076
#define GLUT_WINDOW_COLORMAP_SIZE 0x0077
#define GLUT_WINDOW_NUM_SAMPLES 0x0078
#define GLUT_WINDOW_STEREO 0x0079
#define GLUT_WINDOW_CURSOR 0x007A
#define GLUT_WINDOW_FORMAT_ID 0x007B
#define GLUT_SCREEN_WIDTH 0x00C8
#define GLUT_SCREEN_HEIGHT 0x00C9
#define GLUT_SCREEN_WIDTH_MM 0x00CA
#define GLUT_SCREEN_HEIGHT_MM 0x00CB
#define GLUT_MENU_NUM_ITEMS 0x012C
#define GLUT_DISPLAY_MODE_POSSIBLE 0x0190
#define GLUT_INIT_WINDOW_X 0x01F4
#define GLUT_INIT_WINDOW_Y 0x01F5
#define GLUT_INIT_WINDOW_WIDTH 0x01F6
#define GLUT_INIT_WINDOW_HEIGHT 0x01F7
#define GLUT_INIT_DISPLAY_MODE 0x01F8
#define GLUT_ELAPSED_TIME 0x02BC

/* glutGetModifiers bits. */
#define GLUT_ACTIVE_SHIFT 0x0001
#define GLUT_ACTIVE_CTRL 0x0002
#define GLUT_ACTIVE_ALT 0x0004

/* Initialisation. */
void glutInit(int* pargc, char** argv);
void glutInitWindowPosition(int x, int y);
void glutInitWindowSize(int width, int height);
void glutInitDisplayMode(unsigned int displayMode);

/* The main loop: runs the requested frames, then exit(0). */
void glutMainLoop(void);

/* The one window. */
int glutCreateWindow(const char* title);
void glutDestroyWindow(int window);
int glutGetWindow(void);
void glutSetWindowTitle(const char* title);
void glutReshapeWindow(int width, int height);
void glutPostRedisplay(void);
void glutSwapBuffers(void);

/* Callbacks. */
void glutTimerFunc(unsigned int time, void (*callback)(int), int value);
void glutIdleFunc(void (*callback)(void));
void glutKeyboardFunc(void (*callback)(unsigned char, int, int));
void glutKeyboardUpFunc(void (*callback)(unsigned char, int, int));
void glutSpecialFunc(void (*callback)(int, int, int));
void glutSpecialUpFunc(void (*callback)(int, int, int));
void glutReshapeFunc(void (*callback)(int, int));
void glutDisplayFunc(void (*callback)(void));
void glutMouseFunc(void (*callback)(int, int, int, int));
void glutMotionFunc(void (*callback)(int, int));
void glutPassiveMotionFunc(void (*callback)(int, int));

/* State. */
int glutGet(GLenum query);
int glutGetModifiers(void);

/* Geometry, drawn with glBegin/glEnd, glNormal3f and glVertex3f as freeglut lays it out. */
void glutWireCube(double size);
void glutSolidCube(double size);
void glutWireSphere(double radius, GLint slices, GLint stacks);
void glutSolidSphere(double radius, GLint slices, GLint stacks);
void glutWireCone(double base, double height, GLint slices, GLint stacks);
void glutSolidCone(double base, double height, GLint slices, GLint stacks);
void glutWireTorus(double innerRadius, double outerRadius, GLint sides, GLint rings);
void glutSolidTorus(double innerRadius, double outerRadius, GLint sides, GLint rings);
void glutWireDodecahedron(void);
void glutSolidDodecahedron(void);
void glutWireOctahedron(void);
void glutSolidOctahedron(void);
void glutWireTetrahedron(void);
void glutSolidTetrahedron(void);
void glutWireIcosahedron(void);
void glutSolidIcosahedron(void);
void glutWireTeapot(double size);
void glutSolidTeapot(double size);

#ifdef __cplusplus
}
#endif

#endif /* __GLUT_H__ */
