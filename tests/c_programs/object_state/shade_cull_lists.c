/* A flat sphere beside a smooth one, a torus with its front faces culled, and a cube
 * whose state (flat, cull back) is compiled into a display list as gears.c compiles
 * its state (written for the tutor's tests). */
#include <GL/glut.h>

static GLuint cube_list;

void init(void)
{
    GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };
    GLfloat green[] = { 0.2, 0.8, 0.3, 1.0 };

    glClearColor(0.0, 0.0, 0.2, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    cube_list = glGenLists(1);
    glNewList(cube_list, GL_COMPILE);
    glShadeModel(GL_FLAT);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glutSolidCube(0.9);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glEndList();
}

void display(void)
{
    GLfloat grey[] = { 0.8, 0.8, 0.8, 1.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glPushMatrix();
    glTranslatef(-1.5, 0.8, 0.0);
    glShadeModel(GL_FLAT);
    glutSolidSphere(0.6, 12, 8);
    glShadeModel(GL_SMOOTH);
    glTranslatef(3.0, 0.0, 0.0);
    glutSolidSphere(0.6, 12, 8);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.5, -0.9, 0.0);
    glRotatef(60.0, 1.0, 0.0, 0.0);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glutSolidTorus(0.2, 0.5, 16, 24);
    glDisable(GL_CULL_FACE);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.5, -0.9, 0.0);
    glRotatef(30.0, 1.0, 1.0, 0.0);
    glCallList(cube_list);
    glPopMatrix();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.5, 2.5, -2.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(375, 300);
    glutCreateWindow("shading and culling per object");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
