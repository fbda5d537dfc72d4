// The wheel's mode shapes "at a contact": at the contact point (the paper's point load) or averaged
// over the contact's Hertz ellipse, weighted by the Hertz pressure p ~ sqrt(1 - x^2/a^2 - s^2/b^2).
//
//   ContactPatch patch{a_m, b_m};                             // semi-axes: a rolling, b across
//   PointModes p = contact_modes(sampler, section, y, pi, &patch);   // nullptr: the point itself
//   double m = hertz_mean(patch, [](double x, double s) { return f(x, s); });
//
// Why average: a point load on an elastic solid has no finite displacement under it, so the modal
// sum at the load point grows with the modal cut-off; Hertz already carries the local deformation
// under the ellipse. Weighting the shapes by the pressure that actually acts (reciprocity: the same
// weights give the generalised force Phi^T F and the wheel's displacement at the contact) keeps
// each mode's share of the load as the distributed pressure delivers it. The average only differs
// from the point value for modes whose wavelength on the surface is comparable with the ellipse,
// so its effect grows with the cut-off (docs/deck-reference.md#wheelset, contact_shape).
//
// Coordinates of the ellipse: x along the rolling direction (an arc of the wheel's circle at
// theta, offset x / r), s along the wheel's outline in the meridian plane (y offset s cos(slope)).
// The quadrature is fixed (12 nodes: 6 angles x 2 radii, Gauss-Jacobi in rho^2 for the weight
// sqrt(1 - rho^2)); it is exact for polynomials in (x, s) of total degree 5.
#pragma once

#include <array>
#include <functional>
#include <type_traits>

#include "model/geometry/wheelset_section.hpp"
#include "model/parsing/name_table.hpp"

namespace railvv::wheelset {

class ModeSampler;   // model/wheelset/mode_sampler.hpp, which includes this header
struct PointModes;

// wheelset.contact_shape: "point" (the paper's) or "patch" (Hertz-weighted ellipse mean).
enum class ContactShape { point, patch };
inline constexpr parsing::NameTable<ContactShape, 2> kContactShapeNames{
    {{ContactShape::point, "point"}, {ContactShape::patch, "patch"}}};

struct ContactPatch {
  double a_m = 0.0;  // semi-axis along the rolling direction
  double b_m = 0.0;  // semi-axis across it, along the wheel's outline
};

// The ellipse's semi-axes by lateral position y on the wheel's surface (meridian y, section frame).
using PatchAt = std::function<ContactPatch(double y_m)>;

struct PatchNode {
  double xi = 0.0, eta = 0.0;  // on the unit disc: x = a xi, s = b eta
  double weight = 0.0;         // the weights sum to 1
};
inline constexpr int kPatchNodes = 12;
const std::array<PatchNode, kPatchNodes>& hertz_patch_nodes();

// The Hertz-pressure-weighted mean of f(x_m, s_m) over the ellipse.
// f returns a double or an Eigen matrix.
template <class F>
auto hertz_mean(const ContactPatch& patch, F&& f) {
  const auto& nodes = hertz_patch_nodes();
  using Value = std::decay_t<decltype(f(0.0, 0.0))>;
  Value sum = f(patch.a_m * nodes[0].xi, patch.b_m * nodes[0].eta) * nodes[0].weight;
  for (int k = 1; k < kPatchNodes; ++k) sum += f(patch.a_m * nodes[k].xi, patch.b_m * nodes[k].eta) * nodes[k].weight;
  return sum;
}

// Phi and L Phi at the contact centred at (y, r(y)) on the section's outer surface, angle theta:
// the point's (patch == nullptr) or their Hertz mean over the ellipse.
PointModes contact_modes(const ModeSampler& sampler, const geometry::WheelsetSection& section, double y_m,
                         double theta_rad, const ContactPatch* patch);

}  // namespace railvv::wheelset
