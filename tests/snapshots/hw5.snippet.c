/* light model */
GLfloat lmodel_ambient[] = { 0.15f, 0.15f, 0.15f, 1.0f };
glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);

/* GL_LIGHT0: positional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light_position[] = { 3.0f, 4.0f, 2.5f, 1.0f };
GLfloat light_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light_diffuse[] = { 1.0f, 0.88f, 0.7f, 1.0f };
GLfloat light_specular[] = { 1.0f, 0.95f, 0.85f, 1.0f };
GLfloat light_spot_direction[] = { 0.0f, 0.0f, -1.0f };
glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
glEnable(GL_LIGHT0);

/* GL_LIGHT1: directional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light1_position[] = { -3.0f, 1.5f, 1.0f, 0.0f };
GLfloat light1_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light1_diffuse[] = { 0.25f, 0.3f, 0.45f, 1.0f };
GLfloat light1_specular[] = { 0.1f, 0.1f, 0.15f, 1.0f };
GLfloat light1_spot_direction[] = { 0.0f, 0.0f, -1.0f };
glLightfv(GL_LIGHT1, GL_AMBIENT, light1_ambient);
glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_diffuse);
glLightfv(GL_LIGHT1, GL_SPECULAR, light1_specular);
glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0.0f);
glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.0f);
glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);
glEnable(GL_LIGHT1);

/* GL_LIGHT2: positional, world frame (GL_POSITION after gluLookAt: fixed in the world) */
GLfloat light2_position[] = { 0.0f, 4.0f, 0.0f, 1.0f };
GLfloat light2_ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat light2_diffuse[] = { 0.5f, 0.5f, 0.45f, 1.0f };
GLfloat light2_specular[] = { 0.5f, 0.5f, 0.45f, 1.0f };
GLfloat light2_spot_direction[] = { 0.0f, -1.0f, 0.0f };
glLightfv(GL_LIGHT2, GL_AMBIENT, light2_ambient);
glLightfv(GL_LIGHT2, GL_DIFFUSE, light2_diffuse);
glLightfv(GL_LIGHT2, GL_SPECULAR, light2_specular);
glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 15.0f);
glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 25.0f);
glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 1.0f);
glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.0f);
glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.0f);
glEnable(GL_LIGHT2);

/* reshape(w, h): the projection */
glMatrixMode(GL_PROJECTION);
glLoadIdentity();
gluPerspective(45.0, (GLdouble) w / h, 0.5, 20.0);
glMatrixMode(GL_MODELVIEW);

/* display(): the viewing transform and the light positions */
glLoadIdentity();
gluLookAt(3.4, 3.0, 3.9,   /* eye */
          0.0, 0.95, 0.0,   /* center */
          0.0, 1.0, 0.0);   /* up */
/* world-frame lights: after the viewing transform, so they stay put in the scene */
glLightfv(GL_LIGHT0, GL_POSITION, light_position);
glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, light_spot_direction);
glLightfv(GL_LIGHT1, GL_POSITION, light1_position);
glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, light1_spot_direction);
glLightfv(GL_LIGHT2, GL_POSITION, light2_position);
glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, light2_spot_direction);

/* objects[0]: cube, material 'wood' */
/* material 'wood' of this scene ([materials]) */
GLfloat wood_ambient[] = { 0.25f, 0.15f, 0.08f, 1.0f };
GLfloat wood_diffuse[] = { 0.55f, 0.32f, 0.15f, 1.0f };
GLfloat wood_specular[] = { 0.3f, 0.25f, 0.2f, 1.0f };
GLfloat wood_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat wood_shininess[] = { 30.0f };
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);

/* objects[1]: cube, material 'wood' */
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);

/* objects[2]: cube, material 'wood' */
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);

/* objects[3]: cube, material 'wood' */
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);

/* objects[4]: cube, material 'wood' */
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, wood_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, wood_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, wood_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, wood_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, wood_shininess);

/* objects[5]: teapot, preset 'gold' */
/* preset material 'gold' (presets/materials.toml): pick another preset to change it */
GLfloat gold_ambient[] = { 0.24725f, 0.1995f, 0.0745f, 1.0f };
GLfloat gold_diffuse[] = { 0.75164f, 0.60648f, 0.22648f, 1.0f };
GLfloat gold_specular[] = { 0.628281f, 0.555802f, 0.366065f, 1.0f };
GLfloat gold_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat gold_shininess[] = { 51.2f };
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, gold_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, gold_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, gold_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, gold_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, gold_shininess);

/* objects[6]: sphere, preset 'ruby' */
/* preset material 'ruby' (presets/materials.toml): pick another preset to change it */
GLfloat ruby_ambient[] = { 0.1745f, 0.01175f, 0.01175f, 1.0f };
GLfloat ruby_diffuse[] = { 0.61424f, 0.04136f, 0.04136f, 1.0f };
GLfloat ruby_specular[] = { 0.727811f, 0.626959f, 0.626959f, 1.0f };
GLfloat ruby_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat ruby_shininess[] = { 76.8f };
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ruby_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, ruby_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ruby_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, ruby_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, ruby_shininess);

/* objects[7]: cube, preset 'jade' */
/* preset material 'jade' (presets/materials.toml): pick another preset to change it */
GLfloat jade_ambient[] = { 0.135f, 0.2225f, 0.1575f, 1.0f };
GLfloat jade_diffuse[] = { 0.54f, 0.89f, 0.63f, 1.0f };
GLfloat jade_specular[] = { 0.316228f, 0.316228f, 0.316228f, 1.0f };
GLfloat jade_emission[] = { 0.0f, 0.0f, 0.0f, 1.0f };
GLfloat jade_shininess[] = { 12.8f };
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, jade_ambient);
glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, jade_diffuse);
glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, jade_specular);
glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, jade_emission);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, jade_shininess);
