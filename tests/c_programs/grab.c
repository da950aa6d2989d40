/* Linked beside a test program with -Wl,--wrap=glutSwapBuffers -Wl,--wrap=glFlush:
 * the program's first glutSwapBuffers (or glFlush, single-buffered) writes the
 * window's pixels to the PPM named by $TUTOR_GRAB and exits.  The program's own
 * code is compiled as it is. */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>

void __real_glutSwapBuffers(void);
void __real_glFlush(void);

static void grab(GLenum buffer)
{
    const char *path = getenv("TUTOR_GRAB");
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *pixels = malloc((size_t) w * (size_t) h * 3);
    FILE *f;
    int y;

    if (path == NULL || pixels == NULL)
        exit(3);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(buffer);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    f = fopen(path, "wb");
    if (f == NULL)
        exit(3);
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(pixels + (size_t) y * (size_t) w * 3, 1, (size_t) w * 3, f);
    fclose(f);
    exit(0);
}

void __wrap_glutSwapBuffers(void)
{
    grab(GL_BACK);
}

void __wrap_glFlush(void)
{
    __real_glFlush();
    grab(GL_FRONT);
}
