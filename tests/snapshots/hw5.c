/*
 * hw5: a table with a teapot, a sphere and a cube
 *
 * The homework scene: a wooden table built from five scaled cubes, with a
 * gold teapot, a ruby sphere and a jade cube resting on its top, a warm key
 * light, a cool fill light and a spot light from above. The table parts are
 * glutSolidCube scaled unevenly, which stretches their normals too, so
 * normalize = true (GL_NORMALIZE) rescales them to unit length; turn it off
 * and the legs and top come out too dark or too bright, because the lighting
 * equation assumes unit normals. Switch the lights on and off one at a time
 * to see what each adds, and try shading "per-pixel": the spot light's pool
 * on the table top only appears per pixel, because the top's four corner
 * vertices all lie outside the cone.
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
GLfloat lmodel_ambient[] = { 0.15f, 0.15f, 0.15f, 1.0f };

/* GL_LIGHT0: positional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light_position[] = { 3.0f, 4.0f, 2.5f, 1.0f };
GLfloat light_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light_diffuse[] = { 1.0f, 0.88f, 0.7f, 1.0f };
GLfloat light_specular[] = { 1.0f, 0.95f, 0.85f, 1.0f };
GLfloat light_spot_direction[] = { 0.0f, 0.0f, -1.0f };

/* GL_LIGHT1: directional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light1_position[] = { -3.0f, 1.5f, 1.0f, 0.0f };
GLfloat light1_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light1_diffuse[] = { 0.25f, 0.3f, 0.45f, 1.0f };
GLfloat light1_specular[] = { 0.1f, 0.1f, 0.15f, 1.0f };
GLfloat light1_spot_direction[] = { 0.0f, 0.0f, -1.0f };

/* GL_LIGHT2: positional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light2_position[] = { 0.0f, 4.0f, 0.0f, 1.0f };
GLfloat light2_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light2_diffuse[] = { 0.5f, 0.5f, 0.45f, 1.0f };
GLfloat light2_specular[] = { 0.5f, 0.5f, 0.45f, 1.0f };
GLfloat light2_spot_direction[] = { 0.0f, -1.0f, 0.0f };

/* material 'wood' of this scene ([materials]) */
GLfloat wood_ambient[] = { 0.25f, 0.15f, 0.08f, 1.0f };
GLfloat wood_diffuse[] = { 0.55f, 0.32f, 0.15f, 1.0f };
GLfloat wood_specular[] = { 0.3f, 0.25f, 0.2f, 1.0f };
GLfloat wood_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat wood_shininess[] = { 30.0f };

/* preset material 'gold' (presets/materials.toml): pick another preset to change it */
GLfloat gold_ambient[] = { 0.24725f, 0.1995f, 0.0745f, 1.0f };
GLfloat gold_diffuse[] = { 0.75164f, 0.60648f, 0.22648f, 1.0f };
GLfloat gold_specular[] = { 0.628281f, 0.555802f, 0.366065f, 1.0f };
GLfloat gold_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat gold_shininess[] = { 51.2f };

/* preset material 'ruby' (presets/materials.toml): pick another preset to change it */
GLfloat ruby_ambient[] = { 0.1745f, 0.01175f, 0.01175f, 1.0f };
GLfloat ruby_diffuse[] = { 0.61424f, 0.04136f, 0.04136f, 1.0f };
GLfloat ruby_specular[] = { 0.727811f, 0.626959f, 0.626959f, 1.0f };
GLfloat ruby_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat ruby_shininess[] = { 76.8f };

/* preset material 'jade' (presets/materials.toml): pick another preset to change it */
GLfloat jade_ambient[] = { 0.135f, 0.2225f, 0.1575f, 1.0f };
GLfloat jade_diffuse[] = { 0.54f, 0.89f, 0.63f, 1.0f };
GLfloat jade_specular[] = { 0.316228f, 0.316228f, 0.316228f, 1.0f };
GLfloat jade_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat jade_shininess[] = { 12.8f };

static const char *dump_path = NULL;  /* --dump FILE */

void init(void)
{
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_COLOR_MATERIAL);

    /* light model */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);

    /* GL_LIGHT0: positional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    glEnable(GL_LIGHT0);

    /* GL_LIGHT1: directional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
    glLightfv(GL_LIGHT1, GL_AMBIENT, light1_ambient);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_diffuse);
    glLightfv(GL_LIGHT1, GL_SPECULAR, light1_specular);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);
    glEnable(GL_LIGHT1);

    /* GL_LIGHT2: positional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
    glLightfv(GL_LIGHT2, GL_AMBIENT, light2_ambient);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, light2_diffuse);
    glLightfv(GL_LIGHT2, GL_SPECULAR, light2_specular);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 15.0f);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.0f);
    glEnable(GL_LIGHT2);
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble) w / h, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void dump_frame(void);

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.4, 3.0, 3.9,   /* eye */
              0.0, 0.95, 0.0,   /* center */
              0.0, 1.0, 0.0);   /* up */
    /* world-frame lights: after the viewing transform, so they stay put in the scene */
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, light_spot_direction);
    glLightfv(GL_LIGHT1, GL_POSITION, light1_position);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, light1_spot_direction);
    glLightfv(GL_LIGHT2, GL_POSITION, light2_position);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, light2_spot_direction);

    /* objects[0]: cube, material 'wood' */
    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    glScalef(3.0f, 0.1f, 2.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidCube(1.0);
    glPopMatrix();

    /* objects[1]: cube, material 'wood' */
    glPushMatrix();
    glTranslatef(1.3f, 0.475f, 0.8f);
    glScalef(0.12f, 0.95f, 0.12f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidCube(1.0);
    glPopMatrix();

    /* objects[2]: cube, material 'wood' */
    glPushMatrix();
    glTranslatef(-1.3f, 0.475f, 0.8f);
    glScalef(0.12f, 0.95f, 0.12f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidCube(1.0);
    glPopMatrix();

    /* objects[3]: cube, material 'wood' */
    glPushMatrix();
    glTranslatef(1.3f, 0.475f, -0.8f);
    glScalef(0.12f, 0.95f, 0.12f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidCube(1.0);
    glPopMatrix();

    /* objects[4]: cube, material 'wood' */
    glPushMatrix();
    glTranslatef(-1.3f, 0.475f, -0.8f);
    glScalef(0.12f, 0.95f, 0.12f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidCube(1.0);
    glPopMatrix();

    /* objects[5]: teapot, preset 'gold' */
    glPushMatrix();
    glTranslatef(-0.52f, 1.325625f, 0.42f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, gold_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, gold_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, gold_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, gold_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, gold_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CW);
    glutSolidTeapot(0.35);
    glFrontFace(GL_CCW);
    glPopMatrix();

    /* objects[6]: sphere, preset 'ruby' */
    glPushMatrix();
    glTranslatef(0.45f, 1.3f, 0.13f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ruby_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, ruby_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ruby_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, ruby_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, ruby_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidSphere(0.25, 32, 24);
    glPopMatrix();

    /* objects[7]: cube, preset 'jade' */
    glPushMatrix();
    glTranslatef(0.64f, 1.25f, -0.56f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, jade_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, jade_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, jade_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, jade_emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, jade_shininess);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glFrontFace(GL_CCW);
    glutSolidCube(0.4);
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
    glutCreateWindow("hw5: a table with a teapot, a sphere and a cube");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
