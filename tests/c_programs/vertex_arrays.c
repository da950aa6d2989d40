/* The tutor's own test program (tests/test_glu_shapes.py): vertex arrays, lit: glDrawElements of a
   2-D array with per-vertex normals, glArrayElement inside glBegin, glInterleavedArrays(GL_N3F_V3F),
   glDrawArrays of GL_INT vertices and glColorPointer colors (GL_COLOR_MATERIAL) compiled into a display
   list. */
#include <GL/glut.h>

static GLfloat corners[8][3] = {
    {-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}, {-0.5f, 0.5f, -0.5f},
    {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f}};
static GLfloat corner_normals[8][3] = {
    {-0.577f, -0.577f, -0.577f}, {0.577f, -0.577f, -0.577f}, {0.577f, 0.577f, -0.577f}, {-0.577f, 0.577f, -0.577f},
    {-0.577f, -0.577f, 0.577f}, {0.577f, -0.577f, 0.577f}, {0.577f, 0.577f, 0.577f}, {-0.577f, 0.577f, 0.577f}};
static GLubyte faces[24] = {4, 5, 6, 7, 1, 0, 3, 2, 5, 1, 2, 6, 0, 4, 7, 3, 7, 6, 2, 3, 0, 1, 5, 4};
static GLfloat fan[] = {
    0.0f, 0.0f, 1.0f,   0.0f, 0.0f, 0.0f,
    0.0f, 0.0f, 1.0f,   0.6f, 0.0f, 0.0f,
    0.3f, 0.0f, 0.95f,  0.5f, 0.4f, 0.0f,
    0.0f, 0.3f, 0.95f,  0.0f, 0.6f, 0.0f,
    -0.3f, 0.0f, 0.95f, -0.5f, 0.4f, 0.0f};
static GLint strip[] = {-1, 0, -1, 1, 0, 0, 0, 1, 1, 0, 1, 1};
static GLfloat strip_colors[] = {1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f,
                                 1.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 0.0f, 1.0f};
static GLuint list;

static void display(void)
{
    int k;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, corners);
    glNormalPointer(GL_FLOAT, 0, corner_normals);
    glPushMatrix();
    glTranslatef(-1.2f, 0.6f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glDrawElements(GL_QUADS, 24, GL_UNSIGNED_BYTE, faces);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.2f, 0.6f, 0.0f);
    glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++)
        glArrayElement(k);
    glEnd();
    glPopMatrix();
    glDisableClientState(GL_NORMAL_ARRAY);

    glInterleavedArrays(GL_N3F_V3F, 0, fan);
    glPushMatrix();
    glTranslatef(-0.9f, -1.0f, 0.0f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 5);
    glPopMatrix();
    glDisableClientState(GL_NORMAL_ARRAY);

    glPushMatrix();
    glTranslatef(0.6f, -1.4f, 0.0f);
    glCallList(list);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double) w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat pos[] = {1.0f, 2.0f, 3.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("vertex arrays");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(1.0f, 1.0f, 1.0f);  /* Mesa's material follows only from the next glColor */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_INT, 0, strip);
    glColorPointer(3, GL_FLOAT, 0, strip_colors);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glScalef(0.5f, 0.5f, 0.5f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    glEndList();
    glDisableClientState(GL_COLOR_ARRAY);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
