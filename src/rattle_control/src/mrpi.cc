#include "rattle_control/mrpi.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rattle_control {

double Zonotope2::Support(const Vec2& a) const {
  double s = 0.0;
  for (const Vec2& g : generators_) s += std::abs(a.dot(g));
  return s;
}

void Zonotope2::HalfSpaces(Eigen::Matrix<double, Eigen::Dynamic, 2>* h_mat, Eigen::VectorXd* h_vec) const {
  // Facet normals are perpendicular to the generators; (anti-)parallel generators share one. Sorted by
  // angle in [0, pi) so that duplicates are neighbours: O(n log n).
  std::vector<std::pair<double, Vec2>> by_angle;
  by_angle.reserve(generators_.size());
  for (const Vec2& g : generators_) {
    const double n = g.norm();
    if (n <= 0.0) continue;
    Vec2 normal(-g.y() / n, g.x() / n);
    if (normal.y() < 0.0 || (normal.y() == 0.0 && normal.x() < 0.0)) normal = -normal;
    by_angle.emplace_back(std::atan2(normal.y(), normal.x()), normal);
  }
  std::sort(by_angle.begin(), by_angle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> normals;
  for (const auto& entry : by_angle) {
    if (!normals.empty() && std::abs(std::abs(normals.back().dot(entry.second)) - 1.0) < 1e-12) continue;
    normals.push_back(entry.second);
  }
  if (normals.size() > 1 && std::abs(std::abs(normals.front().dot(normals.back())) - 1.0) < 1e-12) normals.pop_back();
  h_mat->resize(2 * normals.size(), 2);
  h_vec->resize(2 * normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const double offset = Support(normals[i]);
    h_mat->row(2 * i) = normals[i].transpose();
    h_mat->row(2 * i + 1) = -normals[i].transpose();
    (*h_vec)(2 * i) = offset;
    (*h_vec)(2 * i + 1) = offset;
  }
}

void Zonotope2::OuterHalfSpaces(int directions, Eigen::Matrix<double, Eigen::Dynamic, 2>* h_mat,
                                Eigen::VectorXd* h_vec) const {
  h_mat->resize(2 * directions, 2);
  h_vec->resize(2 * directions);
  for (int i = 0; i < directions; ++i) {
    const Vec2 a(std::cos(M_PI * i / directions), std::sin(M_PI * i / directions));
    h_mat->row(2 * i) = a.transpose();
    h_mat->row(2 * i + 1) = -a.transpose();
    (*h_vec)(2 * i) = (*h_vec)(2 * i + 1) = Support(a);
  }
}

bool Zonotope2::Contains(const Vec2& z, double tol) const {
  if (h_vec_.size() == 0) HalfSpaces(&h_mat_, &h_vec_);
  return ((h_mat_ * z - h_vec_).array() <= tol * (1.0 + h_vec_.array().abs())).all();
}

Zonotope2 Zonotope2::Plus(const Zonotope2& other) const {
  std::vector<Vec2> g = generators_;
  g.insert(g.end(), other.generators_.begin(), other.generators_.end());
  return Zonotope2(std::move(g));
}

Zonotope2 Zonotope2::Scaled(double factor) const {
  std::vector<Vec2> g = generators_;
  for (Vec2& v : g) v *= factor;
  return Zonotope2(std::move(g));
}

Zonotope2 Zonotope2::Box(const Vec2& half_widths) {
  std::vector<Vec2> g;
  if (half_widths(0) > 0.0) g.push_back(Vec2(half_widths(0), 0.0));
  if (half_widths(1) > 0.0) g.push_back(Vec2(0.0, half_widths(1)));
  return Zonotope2(std::move(g));
}

MrpiResult ComputeMrpi(const Mat2& a_k, const Vec2& w, const MrpiSettings& settings) {
  MrpiResult r;
  const double alpha_target = settings.epsilon / (1.0 + settings.epsilon);  // (1 - alpha)^-1 <= 1 + eps
  std::vector<Vec2> generators;
  Mat2 power = Mat2::Identity();  // A_K^i
  for (int s = 0; s < settings.max_terms; ++s) {
    // alpha(s): smallest alpha with A_K^s W inside alpha W (W a box: compare supports on its facets).
    double alpha = 0.0;
    for (int j = 0; j < 2; ++j) {
      if (w(j) <= 0.0) continue;
      const Vec2 dir = power.row(j).transpose();  // (A^s)' e_j
      alpha = std::max(alpha, (std::abs(dir.x()) * w(0) + std::abs(dir.y()) * w(1)) / w(j));
    }
    if (s > 0 && alpha <= alpha_target) {
      r.ok = true;
      r.terms = s;
      r.alpha = alpha;
      const double scale = 1.0 / (1.0 - alpha);
      for (Vec2& g : generators) g *= scale;
      r.set = Zonotope2(std::move(generators));
      return r;
    }
    for (int j = 0; j < 2; ++j) {
      if (w(j) > 0.0) generators.push_back(power.col(j) * w(j));
    }
    power = a_k * power;
  }
  return r;
}

}  // namespace rattle_control
