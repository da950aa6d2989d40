/* The other wire solids, flat-shaded, and an unlit wire sphere in its glColor
 * (written for the tutor's tests). */
#include <GL/freeglut.h>

void init(void)
{
    GLfloat light_position[] = { -1.0, 1.0, 1.0, 0.0 };
    GLfloat mat_diffuse[] = { 0.4, 0.8, 0.9, 1.0 };

    glClearColor(0.05, 0.0, 0.1, 0.0);
    glShadeModel(GL_FLAT);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

static void at(GLfloat x, GLfloat y, GLfloat s)
{
    glTranslatef(x, y, 0.0);
    glRotatef(35.0, 1.0, 0.5, 0.0);
    glScalef(s, s, s);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix(); at(-1.6, 0.9, 0.7); glutWireIcosahedron(); glPopMatrix();
    glPushMatrix(); at(0.0, 0.9, 0.7); glutWireOctahedron(); glPopMatrix();
    glPushMatrix(); at(1.6, 0.9, 0.7); glutWireTetrahedron(); glPopMatrix();
    glPushMatrix(); at(-1.6, -0.9, 0.6); glutWireRhombicDodecahedron(); glPopMatrix();
    glPushMatrix(); at(0.0, -1.2, 1.0); glutWireCylinder(0.5, 0.9, 12, 3); glPopMatrix();
    glDisable(GL_LIGHTING);
    glColor3f(1.0, 0.5, 0.2);
    glPushMatrix(); at(1.6, -0.9, 1.0); glutWireSphere(0.6, 10, 7); glPopMatrix();
    glEnable(GL_LIGHTING);
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.5, 2.5, -1.8, 1.8, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 360);
    glutCreateWindow("more wire solids");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
