/* A GLUT program written on Windows (issue 22's follow-up): <windows.h> types and macros, <conio.h>'s
 * getch() after the main loop.  Written for the project's tests.  It cannot be built on Linux with the
 * system's headers (there are none of these two); the test builds it with gcc against import-c's own
 * stand-ins for them and grabs that window against `tutor render`. */
#include <windows.h>
#include <conio.h>
#include <GL/glut.h>

BOOL lit = TRUE;
BYTE level = 200;
DWORD segments = 32;
UCHAR stacks = 16;
HWND window_handle;
BITMAPINFOHEADER info;
FLOAT diffuse[4];

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glutSolidSphere(0.6, (GLint) segments, (GLint) stacks);
    glFlush();
}

int main(int argc, char **argv)
{
    ZeroMemory(diffuse, sizeof(diffuse));
    diffuse[1] = level / 255.0f;
    diffuse[3] = 1.0f;
    info.biWidth = 300;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize((int) info.biWidth, 300);
    glutCreateWindow("windows.h and conio.h");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    if (lit) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    }
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutMainLoop();
    getch();
    return 0;
}
