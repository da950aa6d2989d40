/* The tutor's own test program (tests/test_glu_shapes.py): GLU_FLAT / GLU_NONE normals, GLU_INSIDE,
   GL_FLAT shading and two-sided lighting, glRecti. */
#include <GL/glut.h>

static GLUquadricObj *ball;
static GLUquadricObj *ring;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glPushMatrix();
    glTranslatef(-0.9f, 0.5f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    gluSphere(ball, 0.6, 10, 7);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.9f, 0.5f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    gluQuadricOrientation(ring, GLU_INSIDE);
    gluCylinder(ring, 0.5, 0.5, 0.8, 9, 1);
    gluQuadricOrientation(ring, GLU_OUTSIDE);
    gluDisk(ring, 0.0, 0.5, 9, 3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, -0.9f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRecti(-1, -1, 1, 0);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double) w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat pos[] = {2.0f, 3.0f, 4.0f, 1.0f};
    GLfloat red[] = {0.8f, 0.2f, 0.1f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("flat quadrics");
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    ball = gluNewQuadric();
    gluQuadricNormals(ball, GLU_FLAT);
    ring = gluNewQuadric();
    gluQuadricNormals(ring, GLU_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
