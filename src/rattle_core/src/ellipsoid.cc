#include "rattle_core/ellipsoid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rattle {
namespace {

constexpr int kMaxIterations = 200;

// Root s of F(s) = sum_i (r_i z_i / (s + r_i))^2 - 1 = 0 (r sorted with r_last = 1 the smallest, the last z
// positive). F is strictly decreasing and convex for s > -1, so Newton's method from the left of the root
// climbs to it monotonically (each tangent lies below F); the bracket [s0, s1] with F(s0) >= 0 >= F(s1)
// guards against rounding, a bisection taking any step that would leave it. A few iterations where
// bisection to the last bit took some sixty.
template <int N>
double NewtonRoot(const std::array<double, N>& r, const std::array<double, N>& z, double g) {
  std::array<double, N> n;
  double nsq = 0.0;
  for (int i = 0; i < N; ++i) {
    n[i] = r[i] * z[i];
    nsq += n[i] * n[i];
  }
  // A lower bound of the root to start from (F(s0) >= 0): each term alone reaches 1 at r_i (z_i - 1), and
  // all of them with the largest r at sqrt(nsq) - r_0.
  double s0 = std::sqrt(nsq) - r[0];
  for (int i = 0; i < N; ++i) s0 = std::max(s0, r[i] * (z[i] - 1.0));
  double s1 = g < 0.0 ? 0.0 : std::sqrt(nsq) - 1.0;  // F(s1) <= 0
  double s = s0;
  for (int it = 0; it < kMaxIterations; ++it) {
    double f = -1.0, df = 0.0;
    for (int i = 0; i < N; ++i) {
      const double inv = 1.0 / (s + r[i]);
      const double ratio = n[i] * inv;
      f += ratio * ratio;
      df -= 2.0 * ratio * ratio * inv;
    }
    if (f > 0.0) {
      s0 = s;
    } else if (f < 0.0) {
      s1 = s;
    } else {
      return s;
    }
    double next = df < 0.0 ? s - f / df : 0.5 * (s0 + s1);
    if (!(next >= s0 && next <= s1)) next = 0.5 * (s0 + s1);
    // The closest point is x_i = r_i y_i / (s + r_i): a step below 1e-12 of the smallest s + r_i (the last)
    // moves it by less than that share, and with quadratic convergence the error left is smaller still.
    if (std::abs(next - s) <= 1e-12 * (next + r[N - 1]) ||
        s1 - s0 <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(s))) {
      return next;
    }
    s = next;
  }
  return s;
}

// Distance from y (first quadrant) to the ellipse with semi-axes e0 >= e1 > 0; x gets the closest point.
double DistanceEllipse(double e0, double e1, double y0, double y1, double* x0, double* x1) {
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1;
      const double g = z0 * z0 + z1 * z1 - 1.0;
      if (g != 0.0) {
        const double r0 = (e0 / e1) * (e0 / e1);
        const double s = NewtonRoot<2>({r0, 1.0}, {z0, z1}, g);
        *x0 = r0 * y0 / (s + r0);
        *x1 = y1 / (s + 1.0);
      } else {
        *x0 = y0;
        *x1 = y1;
      }
    } else {
      *x0 = 0.0;
      *x1 = e1;
    }
  } else {
    const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
    if (numer0 < denom0) {
      const double xde0 = numer0 / denom0;
      *x0 = e0 * xde0;
      *x1 = e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0));
    } else {
      *x0 = e0;
      *x1 = 0.0;
    }
  }
  return std::hypot(*x0 - y0, *x1 - y1);
}

// Distance from y (first octant) to the ellipsoid with semi-axes e0 >= e1 >= e2 > 0.
double DistanceEllipsoidSorted(const std::array<double, 3>& e, const std::array<double, 3>& y,
                               std::array<double, 3>* x) {
  auto& xo = *x;
  if (y[2] > 0.0) {
    if (y[1] > 0.0) {
      if (y[0] > 0.0) {
        const std::array<double, 3> z = {y[0] / e[0], y[1] / e[1], y[2] / e[2]};
        const double g = z[0] * z[0] + z[1] * z[1] + z[2] * z[2] - 1.0;
        if (g != 0.0) {
          const std::array<double, 3> r = {(e[0] / e[2]) * (e[0] / e[2]), (e[1] / e[2]) * (e[1] / e[2]), 1.0};
          const double s = NewtonRoot<3>(r, z, g);
          for (int i = 0; i < 3; ++i) xo[i] = r[i] * y[i] / (s + r[i]);
        } else {
          xo = y;
        }
      } else {
        xo[0] = 0.0;
        DistanceEllipse(e[1], e[2], y[1], y[2], &xo[1], &xo[2]);
      }
    } else {
      xo[1] = 0.0;
      if (y[0] > 0.0) {
        DistanceEllipse(e[0], e[2], y[0], y[2], &xo[0], &xo[2]);
      } else {
        xo[0] = 0.0;
        xo[2] = e[2];
      }
    }
  } else {
    const double denom0 = e[0] * e[0] - e[2] * e[2], denom1 = e[1] * e[1] - e[2] * e[2];
    const double numer0 = e[0] * y[0], numer1 = e[1] * y[1];
    bool computed = false;
    if (numer0 < denom0 && numer1 < denom1) {
      const double xde0 = numer0 / denom0, xde1 = numer1 / denom1;
      const double discr = 1.0 - xde0 * xde0 - xde1 * xde1;
      if (discr > 0.0) {
        xo[0] = e[0] * xde0;
        xo[1] = e[1] * xde1;
        xo[2] = e[2] * std::sqrt(discr);
        computed = true;
      }
    }
    if (!computed) {
      xo[2] = 0.0;
      DistanceEllipse(e[0], e[1], y[0], y[1], &xo[0], &xo[1]);
    }
  }
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) d2 += (xo[i] - y[i]) * (xo[i] - y[i]);
  return std::sqrt(d2);
}

}  // namespace

bool Ellipsoid::Contains(const Eigen::Vector3d& p) const {
  return (p - center).cwiseQuotient(semi_axes).squaredNorm() <= 1.0;
}

double Ellipsoid::SignedDistance(const Eigen::Vector3d& p, Eigen::Vector3d* closest) const {
  const Eigen::Vector3d rel = p - center;
  // Sort the axes in decreasing length and fold the point into the first octant.
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [this](int a, int b) { return semi_axes(a) > semi_axes(b); });
  std::array<double, 3> e, y, x;
  for (int i = 0; i < 3; ++i) {
    e[i] = semi_axes(order[i]);
    y[i] = std::abs(rel(order[i]));
  }
  const double dist = DistanceEllipsoidSorted(e, y, &x);
  if (closest) {
    for (int i = 0; i < 3; ++i) {
      const int axis = order[i];
      (*closest)(axis) = center(axis) + std::copysign(x[i], rel(axis));
    }
  }
  return Contains(p) ? -dist : dist;
}

double Ellipsoid::SphereDistance(const Eigen::Vector3d& p, double radius) const { return SignedDistance(p) - radius; }

double MinSphereDistance(const std::vector<Ellipsoid>& obstacles, const Eigen::Vector3d& p, double radius) {
  double best = std::numeric_limits<double>::infinity();
  for (const Ellipsoid& e : obstacles) best = std::min(best, e.SphereDistance(p, radius));
  return best;
}

}  // namespace rattle
