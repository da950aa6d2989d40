/* A lit cube of GL_QUADS and an unlit GL_POLYGON hexagon drawn with glPolygonMode(GL_LINE):
 * GL draws their outlines, not the diagonals that split them (written for the tutor's tests). */
#include <GL/glut.h>

static GLfloat v[8][3] = {
    { -0.5, -0.5, -0.5 }, { 0.5, -0.5, -0.5 }, { 0.5, 0.5, -0.5 }, { -0.5, 0.5, -0.5 },
    { -0.5, -0.5, 0.5 }, { 0.5, -0.5, 0.5 }, { 0.5, 0.5, 0.5 }, { -0.5, 0.5, 0.5 },
};
static int faces[6][4] = {
    { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 4, 7, 3 }, { 1, 2, 6, 5 },
};
static GLfloat normals[6][3] = {
    { 0, 0, -1 }, { 0, 0, 1 }, { 0, -1, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 1, 0, 0 },
};

void display(void)
{
    int f, k;
    GLfloat light_position[] = { 1.0, 2.0, 3.0, 0.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPushMatrix();
    glTranslatef(-0.7, 0.0, 0.0);
    glRotatef(30.0, 1.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        glNormal3fv(normals[f]);
        for (k = 0; k < 4; k++)
            glVertex3fv(v[faces[f][k]]);
    }
    glEnd();
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glBegin(GL_POLYGON);
    glColor3f(1.0, 0.3, 0.3); glVertex2f(0.5, 0.0);
    glColor3f(0.3, 1.0, 0.3); glVertex2f(0.7, -0.35);
    glColor3f(0.3, 0.3, 1.0); glVertex2f(1.1, -0.35);
    glColor3f(1.0, 1.0, 0.3); glVertex2f(1.3, 0.0);
    glColor3f(0.3, 1.0, 1.0); glVertex2f(1.1, 0.35);
    glColor3f(1.0, 0.3, 1.0); glVertex2f(0.7, 0.35);
    glEnd();
    glEnable(GL_LIGHTING);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.6, 1.6, -1.2, 1.2, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("GL_LINE quads");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
