#pragma once
// Minimal robust positively invariant set of e_{k+1} = A_K e_k + w, w in the box W = {|w_j| <= w_j},
// by Rakovic et al.'s (2005) outer approximation Z = (1 - alpha)^-1 (+)_{i<s} A_K^i W, with s the
// smallest horizon for which A_K^s W is inside alpha W and (1 - alpha)^-1 <= 1 + epsilon, so that
// F_inf is inside Z and every support function of Z is within (1 + epsilon) of F_inf's.
//
// In 2-D each A_K^i W is a parallelogram, so Z is a zonotope: generators (1 - alpha)^-1 A_K^i w_j e_j.
// That gives closed-form support functions (for constraint tightening) and an exact H-representation
// (one facet pair per generator direction).

#include <Eigen/Core>
#include <vector>

#include "rattle_control/tube_model.h"

namespace rattle_control {

struct MrpiSettings {
  double epsilon = 0.005;  // relative outer-approximation tolerance
  int max_terms = 200000;  // give up beyond this s
};

class Zonotope2 {
 public:
  Zonotope2() = default;
  explicit Zonotope2(std::vector<Vec2> generators) : generators_(std::move(generators)) {}

  // max over z in Z of a' z.
  double Support(const Vec2& a) const;
  // Half-widths along the axes (support in +/- e_0, e_1).
  Vec2 BoxBounds() const { return Vec2(Support(Vec2::UnitX()), Support(Vec2::UnitY())); }
  // H-representation {z : H z <= h}: two rows per distinct generator direction.
  void HalfSpaces(Eigen::Matrix<double, Eigen::Dynamic, 2>* h_mat, Eigen::VectorXd* h_vec) const;
  // An outer approximation with `directions` facet pairs at evenly spaced angles (each at Z's support):
  // contains Z, for transport (rattle/tube) when the exact one has too many facets.
  void OuterHalfSpaces(int directions, Eigen::Matrix<double, Eigen::Dynamic, 2>* h_mat, Eigen::VectorXd* h_vec) const;
  // True when z satisfies every half-space with slack `tol`.
  bool Contains(const Vec2& z, double tol = 1e-12) const;

  const std::vector<Vec2>& generators() const { return generators_; }
  bool empty() const { return generators_.empty(); }

  // Minkowski sum (generators joined) and scaling.
  Zonotope2 Plus(const Zonotope2& other) const;
  Zonotope2 Scaled(double factor) const;
  // The axis-aligned box with these half-widths (zero ones left out).
  static Zonotope2 Box(const Vec2& half_widths);

 private:
  std::vector<Vec2> generators_;
  mutable Eigen::Matrix<double, Eigen::Dynamic, 2> h_mat_;
  mutable Eigen::VectorXd h_vec_;
};

struct MrpiResult {
  bool ok = false;  // false: A_K not stable enough to reach the tolerance within max_terms
  int terms = 0;    // s
  double alpha = 1.0;
  Zonotope2 set;  // Z
};

// Z for closed loop `a_k` and box half-widths `w`.
MrpiResult ComputeMrpi(const Mat2& a_k, const Vec2& w, const MrpiSettings& settings = MrpiSettings());

}  // namespace rattle_control
