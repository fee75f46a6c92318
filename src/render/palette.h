#pragma once
// Colours of the scene and overlay (linear 0..1). One place, so that the
// look stays consistent and tests can find objects by colour.

#include "cartpole/render/scene.h"

namespace cartpole::palette {

inline constexpr Rgb kSkyTop{0.74F, 0.83F, 0.93F};
inline constexpr Rgb kHorizon{0.93F, 0.95F, 0.97F};
inline constexpr Rgb kGround{0.87F, 0.87F, 0.84F};
inline constexpr Rgb kGroundMinor{0.79F, 0.80F, 0.77F};
inline constexpr Rgb kGroundMajor{0.66F, 0.68F, 0.68F};
inline constexpr Rgb kRail{0.58F, 0.61F, 0.66F};
inline constexpr Rgb kRailTick{0.28F, 0.30F, 0.34F};
inline constexpr Rgb kPost{0.44F, 0.46F, 0.51F};
inline constexpr Rgb kCart{0.16F, 0.30F, 0.60F};       // slate blue; tests find the cart by it
inline constexpr Rgb kCartTrim{0.11F, 0.20F, 0.40F};
inline constexpr Rgb kTyre{0.13F, 0.13F, 0.15F};
inline constexpr Rgb kHub{0.78F, 0.79F, 0.81F};
inline constexpr Rgb kPole{0.96F, 0.47F, 0.10F};       // orange; tests find the pole by it
inline constexpr Rgb kPivot{0.92F, 0.92F, 0.94F};
inline constexpr Rgb kPivotCentre{0.20F, 0.21F, 0.24F};
inline constexpr Rgb kReference{0.20F, 0.58F, 0.96F};  // ghost pole at theta_ref
inline constexpr Rgb kTipMass{0.30F, 0.32F, 0.36F};    // steel ball at the pole's tip
// The track's ends (rig_painter.h): tests find the end stops by their yellow.
inline constexpr Rgb kEndStop{0.95F, 0.78F, 0.08F};    // a bumper's bracket, safety yellow
inline constexpr Rgb kBumper{0.14F, 0.14F, 0.15F};     // its rubber pad
inline constexpr Rgb kTrackLimit{0.80F, 0.16F, 0.24F}; // the limit where a run ends (no bumper)
inline constexpr Rgb kImpactFlash{1.0F, 0.15F, 0.45F}; // a stop just hit (not the pole's orange)
inline constexpr float kReferenceAlpha = 0.40F;

// Overlay
inline constexpr Rgb kPanel{1.0F, 1.0F, 1.0F};
inline constexpr float kPanelAlpha = 0.86F;
inline constexpr Rgb kText{0.12F, 0.14F, 0.17F};
inline constexpr Rgb kMutedText{0.40F, 0.43F, 0.48F};
inline constexpr Rgb kWarning{0.80F, 0.16F, 0.24F};
inline constexpr Rgb kTileSeparator{0.25F, 0.27F, 0.30F};

}  // namespace cartpole::palette
