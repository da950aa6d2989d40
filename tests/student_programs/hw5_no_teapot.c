// hw5 -- Student B: glColor with GL_COLOR_MATERIAL, cylinder legs, but no teapot yet
#include <GL/glut.h>

void leg(float x, float z)
{
    glPushMatrix();
    glTranslatef(x, 0.0, z);
    glRotatef(-90.0, 1.0, 0.0, 0.0);      // the cylinder stands along +y
    glutSolidCylinder(0.07, 0.95, 16, 4);
    glPopMatrix();
}

void display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glColor3f(0.55, 0.35, 0.2);
    glPushMatrix();
    glTranslatef(0.0, 1.0, 0.0);
    glScalef(3.0, 0.1, 2.0);
    glutSolidCube(1.0);
    glPopMatrix();
    leg(1.3, 0.8);
    leg(-1.3, 0.8);
    leg(1.3, -0.8);
    leg(-1.3, -0.8);

    glColor3f(0.2, 0.3, 0.9);
    glPushMatrix();
    glTranslatef(-0.4, 1.35, 0.1);
    glutSolidSphere(0.3, 24, 24);
    glPopMatrix();

    glColor3f(0.9, 0.8, 0.1);
    glPushMatrix();
    glTranslatef(0.6, 1.2, -0.3);
    glutSolidCube(0.3);
    glPopMatrix();

    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (float)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 3.5, 6.0, 0.0, 0.8, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char** argv)
{
    GLfloat pos[] = { -2.0, 6.0, 3.0, 1.0 };
    GLfloat amb[] = { 0.3, 0.3, 0.3, 1.0 };

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutCreateWindow("homework 5");

    glClearColor(0.85, 0.85, 0.9, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);

    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
