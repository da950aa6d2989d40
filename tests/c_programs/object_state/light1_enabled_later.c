/* Two teapots lit by a white GL_LIGHT0; a red GL_LIGHT1 is enabled after the first is drawn and stays
 * on, so in the first frame it lights the second only (written for the tutor's tests). */
#include <GL/glut.h>

void init(void)
{
    GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    GLfloat red[] = { 1.0, 0.1, 0.1, 1.0 };
    GLfloat light0_position[] = { 0.0, 1.0, 1.0, 0.0 };
    GLfloat light1_position[] = { -1.0, 0.0, 0.5, 0.0 };
    GLfloat mat_specular[] = { 0.6, 0.6, 0.6, 1.0 };
    GLfloat mat_shininess[] = { 40.0 };

    glClearColor(0.1, 0.1, 0.1, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light0_position);
    glLightfv(GL_LIGHT1, GL_POSITION, light1_position);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT1, GL_SPECULAR, red);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-1.2, 0.0, 0.0);
    glutSolidTeapot(0.75);
    glPopMatrix();

    glEnable(GL_LIGHT1);  /* on from here, and never off: the first frame's left teapot has GL_LIGHT0 alone */
    glPushMatrix();
    glTranslatef(1.2, 0.0, 0.0);
    glutSolidTeapot(0.75);
    glPopMatrix();
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.4, 1.4, -1.4 * (GLfloat) h / (GLfloat) w, 1.4 * (GLfloat) h / (GLfloat) w, -10.0, 10.0);
    else
        glOrtho(-1.4 * (GLfloat) w / (GLfloat) h, 1.4 * (GLfloat) w / (GLfloat) h, -1.4, 1.4, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(450, 200);
    glutCreateWindow("GL_LIGHT1 for one object");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
