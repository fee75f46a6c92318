#pragma once
// ShapeLibrary: unit meshes (cube, capped cylinder, sphere) with normals,
// compiled once into GL display lists and drawn scaled in place. Front
// faces wind counter-clockwise. Needs a current GL context for its lifetime.
// Sizes are in metres, positions in the current modelview frame.

namespace cartpole {

class ShapeLibrary {
 public:
  ShapeLibrary();
  ~ShapeLibrary();
  ShapeLibrary(const ShapeLibrary&) = delete;
  ShapeLibrary& operator=(const ShapeLibrary&) = delete;

  // Axis-aligned box centred at (cx, cy, cz) with sizes (sx, sy, sz).
  void box(double cx, double cy, double cz, double sx, double sy, double sz) const;
  // Capped cylinder from the origin along +y, of the given radius and length.
  void cylinder_y(double radius, double length) const;
  // Capped cylinder centred at (cx, cy, cz), axis along z.
  void cylinder_z(double cx, double cy, double cz, double radius, double length) const;
  // Sphere centred at (cx, cy, cz).
  void sphere(double cx, double cy, double cz, double radius) const;

 private:
  unsigned base_ = 0;  // lists base_ (cube), base_ + 1 (cylinder), base_ + 2 (sphere)
};

}  // namespace cartpole
