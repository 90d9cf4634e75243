/* GLUT's geometric objects, lit, in a 4 x 4 grid of viewports; the argument says which:
 *   solid    every solid;
 *   wire     every wire frame, lit too (a wire frame's lines carry the shapes' normals);
 *   corners  the teapot textured and at a second size (freeglut keeps the normals of the first
 *            size drawn), flat shading (which vertex provokes each triangle), a solid's normals
 *            shown (GLUT_GEOMETRY_VISUALIZE_NORMALS), the fewest slices and stacks each shape
 *            takes, the cube of edge 1, a sponge of level 0, a torus of many rings, and
 *            four solids with their back faces culled (their triangles' winding). */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

enum { kWidth = 640, kHeight = 480, kShapes = 12 };

static const char* what = "";

static void place(int i) {
  glViewport((i % 4) * (kWidth / 4), (3 - i / 4) * (kHeight / 4), kWidth / 4, kHeight / 4);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(20.0f + 7.0f * i, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f + 11.0f * i, 0.0f, 1.0f, 0.0f);
}

static void shape(int i, int wire) {
  static double offset[3] = {0.0, 0.0, 0.0};
  switch (i) {
    case 0: wire ? glutWireSphere(1.2, 16, 12) : glutSolidSphere(1.2, 16, 12); break;
    case 1:
      glTranslatef(0.0f, 0.0f, -1.0f);
      wire ? glutWireCone(1.0, 2.2, 15, 4) : glutSolidCone(1.0, 2.2, 15, 4);
      break;
    case 2:
      glTranslatef(0.0f, 0.0f, -0.8f);
      wire ? glutWireCylinder(0.9, 1.6, 14, 3) : glutSolidCylinder(0.9, 1.6, 14, 3);
      break;
    case 3: wire ? glutWireTorus(0.35, 0.9, 10, 18) : glutSolidTorus(0.35, 0.9, 10, 18); break;
    case 4: wire ? glutWireCube(1.6) : glutSolidCube(1.6); break;
    case 5: wire ? glutWireTetrahedron() : glutSolidTetrahedron(); break;
    case 6: wire ? glutWireOctahedron() : glutSolidOctahedron(); break;
    case 7: wire ? glutWireIcosahedron() : glutSolidIcosahedron(); break;
    case 8:
      glScalef(0.7f, 0.7f, 0.7f);
      wire ? glutWireDodecahedron() : glutSolidDodecahedron();
      break;
    case 9: wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron(); break;
    case 10:
      wire ? glutWireSierpinskiSponge(3, offset, 1.4) : glutSolidSierpinskiSponge(3, offset, 1.4);
      break;
    case 11: wire ? glutWireTeapot(0.9) : glutSolidTeapot(0.9); break;
  }
}

static void checker_texture(void) {
  static GLubyte texels[8][8][3];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const GLubyte v = ((x + y) & 1) ? 255 : 60;
      texels[y][x][0] = v;
      texels[y][x][1] = (GLubyte)(255 - v / 2);
      texels[y][x][2] = 128;
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void corners(void) {
  static double offset[3] = {0.2, -0.1, 0.0};
  place(0); /* the teapot textured (its texture coordinates run over each patch) */
  glEnable(GL_TEXTURE_2D);
  glutSolidTeapot(0.9);
  glDisable(GL_TEXTURE_2D);
  place(1); /* at a second size: the first size's normals */
  glutSolidTeapot(1.3);
  place(2); /* a cone of one stack */
  glutSolidCone(1.0, 1.8, 12, 1);
  glShadeModel(GL_FLAT);
  place(3);
  glutSolidSphere(1.2, 9, 5);
  place(4);
  glutSolidTorus(0.35, 0.9, 6, 8);
  place(5);
  glutSolidCone(1.0, 1.6, 7, 2);
  glShadeModel(GL_SMOOTH);
  place(6); /* the normals shown, in the current colour's complement */
  glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, 1);
  glColor3f(0.2f, 0.9f, 0.4f);
  glutSolidIcosahedron();
  glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, 0);
  place(7); /* the fewest: a sphere of 1 slice and 2 stacks draws (nothing to see), 3 slices */
  glutSolidSphere(1.2, 1, 2);
  glutSolidSphere(1.2, 3, 2);
  place(8);
  glutSolidCylinder(0.9, 1.2, 3, 1);
  glutSolidCone(0.5, 1.9, 0, 3); /* no slices: nothing */
  place(9);
  glutSolidCube(1.0);
  place(10);
  glutSolidSierpinskiSponge(0, offset, 1.5);
  glutWireSierpinskiSponge(-1, offset, 1.5); /* no levels: nothing */
  place(11);
  glutSolidTorus(0.15, 1.0, 5, 60);
  /* Back faces culled, over the cells of the shapes above: each solid's winding (the
   * teapot's, clockwise from outside as GLUT's always was, shows its inside). */
  glEnable(GL_CULL_FACE);
  place(12);
  glutSolidTeapot(0.9);
  place(13);
  glutSolidDodecahedron();
  place(14);
  glutSolidTorus(0.4, 0.8, 8, 12);
  place(15);
  glutSolidCone(1.0, 1.8, 9, 2);
  glDisable(GL_CULL_FACE);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  if (strcmp(what, "corners") == 0) {
    corners();
  } else {
    for (int i = 0; i < kShapes; ++i) {
      place(i);
      shape(i, strcmp(what, "wire") == 0);
    }
  }
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  static const GLfloat light_position[] = {2.0f, 3.0f, 4.0f, 0.0f};
  static const GLfloat diffuse[] = {0.8f, 0.6f, 0.3f, 1.0f};
  static const GLfloat specular[] = {0.7f, 0.7f, 0.7f, 1.0f};
  glutInit(&argc, argv);
  if (argc != 2 || (strcmp(argv[1], "solid") != 0 && strcmp(argv[1], "wire") != 0 &&
                    strcmp(argv[1], "corners") != 0)) {
    fprintf(stderr, "usage: shapes solid|wire|corners\n");
    return 2;
  }
  what = argv[1];
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(kWidth, kHeight);
  glutCreateWindow("shapes");
  glutDisplayFunc(display);
  glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 12.0);
  checker_texture();
  glutMainLoop();
  return 0;
}
