#include "gl_shapes.h"

#include <cmath>
#include <initializer_list>
#include <numbers>

#include "gl_headers.h"

namespace cartpole {

namespace {

// Tessellation: the largest round shapes are the wheels (3.5 cm, 16 px
// across at 720p) and the pivot cap (~7 px). A polygon of n sides is at
// most r (1 - cos(pi / n)) inside its circle: 24 sides keep a 1080p wheel
// within 0.2 px of round, 16 slices the cap within 0.2 px. 40 and 32x16
// cost ~10% of a 720p compare frame more and changed nothing visible.
constexpr int kCylinderSegments = 24;
constexpr int kSphereSlices = 16;
constexpr int kSphereStacks = 8;

// Unit cube [-0.5, 0.5]^3.
void emit_cube() {
  struct Face {
    float n[3];
    float v[4][3];
  };
  const Face faces[6] = {
      {{0, 0, 1}, {{-.5F, -.5F, .5F}, {.5F, -.5F, .5F}, {.5F, .5F, .5F}, {-.5F, .5F, .5F}}},
      {{0, 0, -1}, {{.5F, -.5F, -.5F}, {-.5F, -.5F, -.5F}, {-.5F, .5F, -.5F}, {.5F, .5F, -.5F}}},
      {{1, 0, 0}, {{.5F, -.5F, .5F}, {.5F, -.5F, -.5F}, {.5F, .5F, -.5F}, {.5F, .5F, .5F}}},
      {{-1, 0, 0}, {{-.5F, -.5F, -.5F}, {-.5F, -.5F, .5F}, {-.5F, .5F, .5F}, {-.5F, .5F, -.5F}}},
      {{0, 1, 0}, {{-.5F, .5F, .5F}, {.5F, .5F, .5F}, {.5F, .5F, -.5F}, {-.5F, .5F, -.5F}}},
      {{0, -1, 0}, {{-.5F, -.5F, -.5F}, {.5F, -.5F, -.5F}, {.5F, -.5F, .5F}, {-.5F, -.5F, .5F}}},
  };
  glBegin(GL_QUADS);
  for (const Face& f : faces) {
    glNormal3fv(f.n);
    for (const auto& v : f.v) glVertex3fv(v);
  }
  glEnd();
}

// Unit cylinder: radius 1, axis z, z in [-0.5, 0.5], capped.
void emit_cylinder() {
  const double step = 2.0 * std::numbers::pi / kCylinderSegments;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kCylinderSegments; ++i) {
    const auto c = static_cast<float>(std::cos(i * step));
    const auto s = static_cast<float>(std::sin(i * step));
    glNormal3f(c, s, 0.0F);
    glVertex3f(c, s, 0.5F);
    glVertex3f(c, s, -0.5F);
  }
  glEnd();
  for (const float z : {0.5F, -0.5F}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0.0F, 0.0F, z > 0 ? 1.0F : -1.0F);
    glVertex3f(0.0F, 0.0F, z);
    for (int i = 0; i <= kCylinderSegments; ++i) {
      const int k = z > 0 ? i : kCylinderSegments - i;  // counter-clockwise seen from outside
      glVertex3f(static_cast<float>(std::cos(k * step)), static_cast<float>(std::sin(k * step)), z);
    }
    glEnd();
  }
}

// Unit sphere.
void emit_sphere() {
  for (int j = 0; j < kSphereStacks; ++j) {
    const double lat0 = std::numbers::pi * (-0.5 + static_cast<double>(j) / kSphereStacks);
    const double lat1 = std::numbers::pi * (-0.5 + static_cast<double>(j + 1) / kSphereStacks);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= kSphereSlices; ++i) {
      const double lon = 2.0 * std::numbers::pi * i / kSphereSlices;
      for (const double lat : {lat1, lat0}) {
        const auto x = static_cast<float>(std::cos(lat) * std::cos(lon));
        const auto y = static_cast<float>(std::cos(lat) * std::sin(lon));
        const auto z = static_cast<float>(std::sin(lat));
        glNormal3f(x, y, z);
        glVertex3f(x, y, z);
      }
    }
    glEnd();
  }
}

}  // namespace

ShapeLibrary::ShapeLibrary() {
  base_ = glGenLists(3);
  glNewList(base_, GL_COMPILE);
  emit_cube();
  glEndList();
  glNewList(base_ + 1, GL_COMPILE);
  emit_cylinder();
  glEndList();
  glNewList(base_ + 2, GL_COMPILE);
  emit_sphere();
  glEndList();
}

ShapeLibrary::~ShapeLibrary() { glDeleteLists(base_, 3); }

void ShapeLibrary::box(double cx, double cy, double cz, double sx, double sy, double sz) const {
  glPushMatrix();
  glTranslated(cx, cy, cz);
  glScaled(sx, sy, sz);
  glCallList(base_);
  glPopMatrix();
}

void ShapeLibrary::cylinder_y(double radius, double length) const {
  glPushMatrix();
  glTranslated(0.0, 0.5 * length, 0.0);
  glRotated(-90.0, 1.0, 0.0, 0.0);  // maps the unit cylinder's +z axis to +y
  glScaled(radius, radius, length);
  glCallList(base_ + 1);
  glPopMatrix();
}

void ShapeLibrary::cylinder_z(double cx, double cy, double cz, double radius,
                              double length) const {
  glPushMatrix();
  glTranslated(cx, cy, cz);
  glScaled(radius, radius, length);
  glCallList(base_ + 1);
  glPopMatrix();
}

void ShapeLibrary::sphere(double cx, double cy, double cz, double radius) const {
  glPushMatrix();
  glTranslated(cx, cy, cz);
  glScaled(radius, radius, radius);
  glCallList(base_ + 2);
  glPopMatrix();
}

}  // namespace cartpole
