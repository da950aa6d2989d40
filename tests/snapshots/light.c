/*
 * light.c: a lit sphere (the lecture's first program)
 *
 * A grey sphere lit by one white directional light from the upper right
 * front, exactly as the lecture's first program sets it up: only the
 * material's specular color and shininess are set, everything else keeps its
 * OpenGL default. Drag the material's shininess from 50 towards 5 and towards
 * 128 and watch the highlight spread out or shrink to a point. Then set the
 * light's w from 0 to 1 to turn the directional light into a point light at
 * (1, 1, 1), and raise the light model ambient from 0.1 to see the unlit side
 * come up out of black.
 *
 * Written by the OpenGL lighting tutor (tutor export-c): the scene's GL state, exactly.
 *
 * Build, one line for your system (save this file as scene.c first):
 *   Linux (Debian/Ubuntu: sudo apt install gcc freeglut3-dev):
 *     gcc -std=c99 -Wall -Wextra scene.c -o scene -lglut -lGLU -lGL -lm
 *   macOS (the compiler: xcode-select --install; GLUT and OpenGL come with macOS):
 *     clang -std=c99 -Wall -Wextra scene.c -o scene -framework OpenGL -framework GLUT
 *   Windows, MinGW-w64 with freeglut (MSYS2 UCRT64: pacman -S mingw-w64-ucrt-x86_64-freeglut):
 *     gcc -std=c99 -Wall -Wextra scene.c -o scene.exe -lfreeglut -lglu32 -lopengl32
 *   Windows, Visual Studio with vcpkg's freeglut (vcpkg install freeglut:x64-windows), Developer Command Prompt:
 *     cl scene.c /I "%VCPKG_ROOT%\installed\x64-windows\include" /link /LIBPATH:"%VCPKG_ROOT%\installed\x64-windows\lib"
 *     (freeglut's header names freeglut.lib, glu32.lib and opengl32.lib itself; put freeglut.dll from
 *     %VCPKG_ROOT%\installed\x64-windows\bin beside scene.exe. In a Visual Studio project with
 *     `vcpkg integrate install`, just build.)
 * Run:   ./scene                  a window; Esc quits (Windows: scene.exe)
 *        ./scene --dump out.ppm   draw one frame, write it as a binary PPM, exit
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(__APPLE__)
#define GL_SILENCE_DEPRECATION  /* macOS calls OpenGL deprecated: it works, and clang need not say so */
#include <GLUT/glut.h>
#else
#include <GL/glut.h>
#endif

#define WIDTH 500
#define HEIGHT 500

/* light model */
GLfloat lmodel_ambient[] = { 0.1f, 0.1f, 0.1f, 1.0f };

/* GL_LIGHT0: directional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light_position[] = { 1.0f, 1.0f, 1.0f, 0.0f };
GLfloat light_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light_diffuse[] = { 1.0f, 1.0f, 1.0f, 1.0f };
GLfloat light_specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };
GLfloat light_spot_direction[] = { 0.0f, 0.0f, -1.0f };

/* objects[0].material */
GLfloat mat_ambient[] = { 0.2f, 0.2f, 0.2f, 1.0f };
GLfloat mat_diffuse[] = { 0.8f, 0.8f, 0.8f, 1.0f };
GLfloat mat_specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };
GLfloat mat_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat mat_shininess[] = { 50.0f };

static const char *dump_path = NULL;  /* --dump FILE */

void init(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_COLOR_MATERIAL);

    /* light model */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);

    /* GL_LIGHT0: directional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    glEnable(GL_LIGHT0);
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.5, 1.5, -1.5 * ((GLdouble) h / w), 1.5 * ((GLdouble) h / w), -10.0, 10.0);
    else
        glOrtho(-1.5 * ((GLdouble) w / h), 1.5 * ((GLdouble) w / h), -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void dump_frame(void);

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* no gluLookAt: the viewing transform is the identity */
    /* world-frame lights: after the viewing transform, so they stay put in the scene */
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, light_spot_direction);

    /* objects[0]: sphere, inline material */
    glPushMatrix();
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, mat_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, mat_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidSphere(1.0, 20, 16);
    glPopMatrix();

    if (dump_path != NULL)
        dump_frame();
    glutSwapBuffers();
}

static void dump_frame(void)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *pixels;
    FILE *f;
    int y;

    if (w != WIDTH || h != HEIGHT) {
        fprintf(stderr, "--dump: the window is %d x %d, not %d x %d (is the screen big enough?)\n",
                w, h, WIDTH, HEIGHT);
        exit(2);
    }
    pixels = malloc((size_t) w * (size_t) h * 3);
    if (pixels == NULL) {
        fprintf(stderr, "--dump: out of memory\n");
        exit(2);
    }
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    f = fopen(dump_path, "wb");
    if (f == NULL) {
        perror(dump_path);
        exit(2);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--)  /* GL's first row is the bottom one; PPM's the top one */
        fwrite(pixels + (size_t) y * (size_t) w * 3, 1, (size_t) w * 3, f);
    if (fclose(f) != 0) {
        perror(dump_path);
        exit(2);
    }
    free(pixels);
    exit(0);
}

void keyboard(unsigned char key, int x, int y)
{
    (void) x;
    (void) y;
    if (key == 27)
        exit(0);
}

int main(int argc, char **argv)
{
    int i;

    glutInit(&argc, argv);
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--dump") == 0 && i + 1 < argc) {
            dump_path = argv[++i];
        } else {
            fprintf(stderr, "usage: %s [--dump out.ppm]\n", argv[0]);
            return 1;
        }
    }
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutInitWindowPosition(0, 0);
    glutCreateWindow("light.c: a lit sphere (the lecture's first program)");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
