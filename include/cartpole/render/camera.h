#pragma once
// Scene geometry and camera framing (pure arithmetic, no GL).
//
// World frame: x along the rail (right), y up, z towards the camera. The
// pole swings in the plane z = pole_plane_z, in front of the cart so nothing
// hides it. The camera looks along -z, level (no pitch), from in front of
// that plane, so the image plane is parallel to the pole's plane and the
// pole's angle on screen equals theta exactly: positive theta leans the tip
// to the left, (x - 2l sin theta, 2l cos theta) as in CartPoleParams.

namespace cartpole {

struct SceneGeometry {
  double cart_width = 0.30;    // along x [m]
  double cart_height = 0.12;   // [m]
  double cart_depth = 0.16;    // along z [m]
  double wheel_radius = 0.035;     // [m]
  double wheel_thickness = 0.014;  // [m]
  double rail_top = 0.8;        // height of the rail's top face [m]
  double rail_thickness = 0.03; // [m]
  double rail_depth = 0.20;     // [m]
  double post_spacing = 2.0;    // distance between rail supports [m]
  double cart_bottom = 0.8;     // [m]
  double pivot_height = 0.9;    // y of the pivot [m]
  double pole_plane_z = 0.115;  // z of the pole's axis [m]
  double pole_radius = 0.012;   // [m]
};

// Rig for poles up to max_pole_length [m]: the rail is high enough that a
// hanging pole clears the ground.
[[nodiscard]] SceneGeometry make_scene_geometry(double max_pole_length);

struct CameraFraming {
  double fov_y = 0.0;         // vertical field of view [rad]
  double distance = 0.0;      // eye to the pole plane [m]
  double half_height = 0.0;   // half the visible height at the pole plane [m]
  double eye_height = 0.0;    // y of the eye = pivot height [m]
};

// Frames a viewport of the given aspect (width / height) so that a pole of
// max_pole_length [m] fits around the pivot at any angle.
[[nodiscard]] CameraFraming frame_camera(const SceneGeometry& geometry, double max_pole_length,
                                         double aspect);

}  // namespace cartpole
