/* Linked beside a program of a collected set (tests/corpus_harness.py) with
 *   -Wl,--wrap=glutSwapBuffers,--wrap=glFlush,--wrap=glFinish,--wrap=glutGet,
 *   --wrap=glutIdleFunc,--wrap=glutTimerFunc,--wrap=time,--wrap=clock,--wrap=gettimeofday
 * so that the program, compiled as it was found, draws its first frame at t = 0 and that frame is
 * written as a PPM to $TUTOR_GRAB, then the program exits:
 *   - the first glutSwapBuffers (a double-buffered window) grabs the back buffer;
 *   - the first glFlush or glFinish of a single-buffered window grabs the front buffer (in a
 *     double-buffered window they only do their work: the frame is the one swapped);
 *   - time stands still: glutGet(GLUT_ELAPSED_TIME), time(), clock() and gettimeofday() answer 0,
 *     and idle and timer callbacks are never registered, so nothing moves before the first frame
 *     (what import-c evaluates: main() up to glutMainLoop, the reshape callback, the display
 *     callback once). */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <sys/time.h>
#include <GL/glut.h>

void __real_glutSwapBuffers(void);
void __real_glFlush(void);
void __real_glFinish(void);
int __real_glutGet(GLenum what);

static void grab(GLenum buffer)
{
    const char *path = getenv("TUTOR_GRAB");
    int w = __real_glutGet(GLUT_WINDOW_WIDTH), h = __real_glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *pixels = malloc((size_t) w * (size_t) h * 3 + 1);
    FILE *f;
    int y;

    if (path == NULL || pixels == NULL)
        exit(3);
    __real_glFinish();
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

static int single_buffered(void)
{
    return glutGetWindow() != 0 && !__real_glutGet(GLUT_WINDOW_DOUBLEBUFFER);
}

void __wrap_glutSwapBuffers(void)
{
    grab(GL_BACK);
}

void __wrap_glFlush(void)
{
    __real_glFlush();
    if (single_buffered())
        grab(GL_FRONT);
}

void __wrap_glFinish(void)
{
    __real_glFinish();
    if (single_buffered())
        grab(GL_FRONT);
}

int __wrap_glutGet(GLenum what)
{
    if (what == GLUT_ELAPSED_TIME)
        return 0;
    return __real_glutGet(what);
}

void __wrap_glutIdleFunc(void (*callback)(void))
{
    (void) callback;
}

void __wrap_glutTimerFunc(unsigned int msecs, void (*callback)(int), int value)
{
    (void) msecs;
    (void) callback;
    (void) value;
}

time_t __wrap_time(time_t *out)
{
    if (out != NULL)
        *out = 0;
    return 0;
}

clock_t __wrap_clock(void)
{
    return 0;
}

int __wrap_gettimeofday(struct timeval *tv, void *tz)
{
    (void) tz;
    if (tv != NULL) {
        tv->tv_sec = 0;
        tv->tv_usec = 0;
    }
    return 0;
}
