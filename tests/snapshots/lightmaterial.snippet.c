/* light model */
GLfloat lmodel_ambient[] = { 0.2f, 0.2f, 0.2f, 1.0f };
glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);

/* GL_LIGHT0: positional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light_position[] = { -2.0f, 2.0f, 2.0f, 1.0f };
GLfloat light_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light_diffuse[] = { 1.0f, 1.0f, 1.0f, 1.0f };
GLfloat light_specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };
GLfloat light_spot_direction[] = { 1.0f, -1.0f, -1.0f };
glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 30.0f);
glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
glEnable(GL_LIGHT0);

/* reshape(w, h): the projection */
glMatrixMode(GL_PROJECTION);
glLoadIdentity();
gluPerspective(60.0, (GLdouble) w / h, 0.5, 8.0);
glMatrixMode(GL_MODELVIEW);

/* display(): the viewing transform and the light positions */
glLoadIdentity();
gluLookAt(0.0, 0.0, 3.0,   /* eye */
          0.0, 0.0, 0.0,   /* center */
          0.0, 1.0, 0.0);   /* up */
/* world-frame lights: after the viewing transform, so they stay put in the scene */
glLightfv(GL_LIGHT0, GL_POSITION, light_position);
glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, light_spot_direction);

/* objects[0]: torus, inline material */
/* objects[0].material */
GLfloat mat_ambient[] = { 0.105882f, 0.058824f, 0.113725f, 1.0f };
GLfloat mat_diffuse[] = { 0.427451f, 0.470588f, 0.541176f, 1.0f };
GLfloat mat_specular[] = { 0.333333f, 0.333333f, 0.521569f, 1.0f };
GLfloat mat_emission[] = { 0.0f, 0.0f, 0.0f, 0.0f };
GLfloat mat_shininess[] = { 9.84615f };
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, mat_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, mat_shininess);
