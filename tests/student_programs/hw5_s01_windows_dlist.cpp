// hw5 计算机图形学作业5  学号 2021xxxx
// VS2019 project: table in a display list, C-style C++
#include <windows.h>
#include <GL/glut.h>
#include <math.h>

GLuint tableList = 0;
const int WIN_W = 600, WIN_H = 600;

void setMat(const GLfloat *amb, const GLfloat *dif, const GLfloat *spe, GLfloat shi)
{
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spe);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shi);
}

void buildTable()
{
    GLfloat amb[] = { 0.2f, 0.12f, 0.05f, 1.0f };
    GLfloat dif[] = { 0.55f, 0.35f, 0.15f, 1.0f };
    GLfloat spe[] = { 0.1f, 0.1f, 0.1f, 1.0f };
    tableList = glGenLists(1);
    glNewList(tableList, GL_COMPILE);
    setMat(amb, dif, spe, 10.0f);
    // 桌面
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 0.0f);
    glScalef(4.0f, 0.2f, 2.4f);
    glutSolidCube(1.0);
    glPopMatrix();
    // 桌腿
    for (int i = 0; i < 4; i++) {
        float x = (i % 2 == 0) ? 1.8f : -1.8f;
        float z = (i < 2) ? 1.0f : -1.0f;
        glPushMatrix();
        glTranslatef(x, -0.8f, z);
        glScalef(0.2f, 1.4f, 0.2f);
        glutSolidCube(1.0);
        glPopMatrix();
    }
    glEndList();
}

void display()
{
    GLfloat pos[] = { 2.0f, 6.0f, 3.0f, 1.0f };
    GLfloat teapotDif[] = { 0.8f, 0.6f, 0.1f, 1.0f }, teapotAmb[] = { 0.25f, 0.2f, 0.05f, 1.0f };
    GLfloat ballDif[] = { 0.1f, 0.3f, 0.9f, 1.0f }, ballAmb[] = { 0.05f, 0.1f, 0.3f, 1.0f };
    GLfloat boxDif[] = { 0.9f, 0.2f, 0.2f, 1.0f }, boxAmb[] = { 0.3f, 0.05f, 0.05f, 1.0f };
    GLfloat spe[] = { 0.8f, 0.8f, 0.8f, 1.0f };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 3.5, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    glCallList(tableList);

    setMat(teapotAmb, teapotDif, spe, 50.0f);
    glPushMatrix();
    glTranslatef(-1.0f, 0.1f + 0.7875f * 0.5f, 0.0f);
    glutSolidTeapot(0.5);
    glPopMatrix();

    setMat(ballAmb, ballDif, spe, 90.0f);
    glPushMatrix();
    glTranslatef(0.4f, 0.1f + 0.35f, 0.4f);
    glutSolidSphere(0.35, 40, 40);
    glPopMatrix();

    setMat(boxAmb, boxDif, spe, 20.0f);
    glPushMatrix();
    glTranslatef(1.3f, 0.1f + 0.3f, -0.5f);
    glutSolidCube(0.6);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    if (h == 0) h = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat)w / (GLfloat)h, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char *argv[])
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIN_W, WIN_H);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("hw5");
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_NORMALIZE);   // glScalef scales the normals too
    buildTable();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
