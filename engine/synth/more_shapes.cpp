// graspscope: engine/synth/more_shapes.cpp
#include "engine/synth/more_shapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace graspscope::synth {
namespace {

constexpr float kPi = 3.14159265358979323846f;
const Eigen::Matrix3f kUp = Eigen::Matrix3f::Identity();

}  // namespace

float uniformIn(SplitMix64& rng, float lo, float hi) {
  return lo + (hi - lo) * static_cast<float>(rng.uniform());
}

Eigen::Matrix3f facingDown(const Eigen::Vector3f& n) {
  return Eigen::Quaternionf::FromTwoVectors(n.normalized(), -Eigen::Vector3f::UnitZ())
      .toRotationMatrix();
}

Eigen::Matrix3f flipAboutX() {
  return Eigen::AngleAxisf(kPi, Eigen::Vector3f::UnitX()).toRotationMatrix();
}

Eigen::Vector3f firstSideFacet() {
  const float half = kPi / static_cast<float>(kLibraryTess.segments);
  return {std::cos(half), std::sin(half), 0.f};
}

RestingShape makeRandomWedge(SplitMix64& rng) {
  // One draw per statement: the order of evaluating function arguments is unspecified.
  const float run = uniformIn(rng, 0.06f, 0.16f), rise = uniformIn(rng, 0.03f, 0.08f);
  RestingShape s;
  s.mesh = makePrism({{0.f, 0.f}, {run, 0.f}, {0.f, rise}}, uniformIn(rng, 0.03f, 0.08f));
  // Every face of a right-triangle prism holds the centre of mass above it (on the slope, the
  // centroid's foot falls between the two acute corners), so all five are rests: the base,
  // the back, the slope and the two triangular ends.
  s.rests = {facingDown(-Eigen::Vector3f::UnitY()), facingDown(-Eigen::Vector3f::UnitX()),
             facingDown({rise, run, 0.f}), kUp, flipAboutX()};
  return s;
}

RestingShape makeRandomHexPrism(SplitMix64& rng) {
  const float acrossFlats = uniformIn(rng, 0.03f, 0.07f);
  const float circumradius = acrossFlats / std::sqrt(3.f);
  // Corners at multiples of 60°, so two flats face ±y.
  std::vector<Eigen::Vector2f> hexagon;
  for (int k = 0; k < 6; ++k) {
    const float a = kPi / 3 * static_cast<float>(k);
    hexagon.emplace_back(circumradius * std::cos(a), circumradius * std::sin(a));
  }
  RestingShape s;
  s.mesh = makePrism(hexagon, uniformIn(rng, 0.04f, 0.18f));
  s.rests = {kUp, facingDown(-Eigen::Vector3f::UnitY())};
  return s;
}

RestingShape makeRandomEllipsoid(SplitMix64& rng) {
  const float a = uniformIn(rng, 0.03f, 0.055f);
  const float b = uniformIn(rng, 0.6f, 0.9f) * a;
  // b >= 1.8 cm, so c stays below b: the shortest axis is z.
  const float c = std::max(0.0105f, uniformIn(rng, 0.35f, 0.6f) * b);
  RestingShape s;
  s.mesh = makeEllipsoid({a, b, c}, kLibraryTess);
  // Only the shortest axis upright is a minimum of potential energy; on the others the body
  // would roll over. The pole's first rings lie well within isStableRest's tolerance.
  s.rests = {kUp};
  return s;
}

RestingShape makeRandomBowl(SplitMix64& rng) {
  const float rim = uniformIn(rng, 0.055f, 0.075f), height = uniformIn(rng, 0.04f, 0.06f);
  const float wall = uniformIn(rng, 0.009f, 0.012f), floor = uniformIn(rng, 0.01f, 0.014f);
  const float foot = uniformIn(rng, 0.45f, 0.6f) * rim;
  // The outer wall is a quarter ellipse from the flat foot (horizontal there) to the rim
  // (vertical there). The inner wall is that ellipse shrunk by the wall and floor thickness
  // about the same centre, so it lies strictly inside and the profile never crosses itself.
  // Walls this thick keep solid cells inside them on a coarse SDF grid.
  std::vector<Eigen::Vector2f> profile = {{0.f, 0.f}};
  constexpr int kSteps = 10;
  for (int k = 0; k <= kSteps; ++k) {
    const float t = 0.5f * kPi * static_cast<float>(k) / kSteps;
    profile.emplace_back(foot + (rim - foot) * std::sin(t), height - height * std::cos(t));
  }
  // Across the flat rim and down the inside to the centre of the floor, the profile's end.
  for (int k = kSteps; k >= 0; --k) {
    const float t = 0.5f * kPi * static_cast<float>(k) / kSteps;
    profile.emplace_back(foot + (rim - foot - wall) * std::sin(t),
                         height - (height - floor) * std::cos(t));
  }
  profile.emplace_back(0.f, floor);
  RestingShape s;
  s.mesh = makeLathe(profile, kLibraryTess);
  s.rests = {kUp, flipAboutX()};
  return s;
}

RestingShape makeRandomHammer(SplitMix64& rng) {
  const float headLength = uniformIn(rng, 0.07f, 0.11f);
  const float thickness = uniformIn(rng, 0.022f, 0.03f);
  const float headHeight = uniformIn(rng, 0.022f, 0.032f);
  const float handleLength = uniformIn(rng, 0.11f, 0.16f), oval = uniformIn(rng, 1.15f, 1.4f);
  RestingShape s;
  s.mesh = makeBox({headLength, thickness, headHeight});
  // The handle's two flats facing ±y sit 0.4 mm inside the head's sides: the parts' surfaces
  // never coincide (coplanar overlaps make ray crossings ambiguous), and a hammer lying on
  // its side touches the table with head and handle, tilted by under 0.2°.
  const int n = kLibraryTess.segments;
  const float flat = 0.5f * thickness - 0.0004f;
  Mesh handle =
      makeCylinder(flat / std::cos(kPi / static_cast<float>(n)), handleLength, kLibraryTess);
  // Turn the first side facet to −y (the facet opposite then faces +y), hang the handle from
  // the head's centre so its top is buried in the head, and widen it along the head into an
  // oval; a scale along x keeps the flats at ±y.
  const Eigen::Matrix3f turn =
      Eigen::AngleAxisf(-0.5f * kPi - kPi / static_cast<float>(n), Eigen::Vector3f::UnitZ())
          .toRotationMatrix();
  handle.transform(turn, {0.f, 0.f, -0.5f * handleLength});
  for (Eigen::Vector3f& v : handle.vertices)
    v.x() *= oval;
  s.mesh.append(handle);
  s.rests = {facingDown(-Eigen::Vector3f::UnitY()), facingDown(Eigen::Vector3f::UnitY())};
  return s;
}

RestingShape makeRandomDisc(SplitMix64& rng) {
  // Wider than the gripper opens, so only its thickness can be grasped.
  const float radius = uniformIn(rng, 0.04f, 0.08f), thickness = uniformIn(rng, 0.021f, 0.03f);
  const float chamfer = 0.004f;
  RestingShape s;
  s.mesh =
      makeLathe({{radius - chamfer, 0.f}, {radius, chamfer}, {radius, thickness}}, kLibraryTess);
  s.rests = {kUp, flipAboutX()};
  return s;
}

RestingShape makeRandomLBracket(SplitMix64& rng) {
  const float longLeg = uniformIn(rng, 0.08f, 0.16f), shortLeg = uniformIn(rng, 0.05f, 0.10f);
  const float bar = uniformIn(rng, 0.02f, 0.035f);
  RestingShape s;
  // Counter-clockwise from the outer corner, which sees the whole L (makePrism's fan).
  s.mesh = makePrism(
      {{0.f, 0.f}, {longLeg, 0.f}, {longLeg, bar}, {bar, bar}, {bar, shortLeg}, {0.f, shortLeg}},
      uniformIn(rng, 0.025f, 0.06f));
  // Flat on either face, or upright on either leg's outer face: the centre of mass lies
  // inside the corner's bounding box, so above both outer faces. A leg's end face holds it
  // only for some proportions, so those are left out.
  s.rests = {kUp, flipAboutX(), facingDown(-Eigen::Vector3f::UnitY()),
             facingDown(-Eigen::Vector3f::UnitX())};
  return s;
}

}  // namespace graspscope::synth
