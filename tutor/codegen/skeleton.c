/*
@ABOUT@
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
@FREEGLUT_NOTE@
 * Run:   ./scene                  a window; Esc quits (Windows: scene.exe)
 *        ./scene --dump out.ppm   draw one frame, write it as a binary PPM, exit
@SHADING_NOTE@
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
@GLUT_INCLUDE@
@MATH_INCLUDE@

#define WIDTH @WIDTH@
#define HEIGHT @HEIGHT@

@GLOBALS@
static const char *dump_path = NULL;  /* --dump FILE */

void init(void)
{
@INIT@
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
@PROJECTION@
    glLoadIdentity();
}

static void dump_frame(void);

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
@DISPLAY@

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
    glutCreateWindow(@TITLE@);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
