#include "rattle_core/ellipsoid.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "rattle_core/yaml_read.h"

namespace rattle {
namespace {

constexpr double kTol = 1e-9;

// Brute-force distance to the surface by dense sampling in spherical coordinates plus local refinement.
double BruteForceDistance(const Ellipsoid& e, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  double best_th = 0, best_ph = 0;
  auto eval = [&](double th, double ph) {
    const Eigen::Vector3d s(e.semi_axes.x() * std::sin(th) * std::cos(ph),
                            e.semi_axes.y() * std::sin(th) * std::sin(ph), e.semi_axes.z() * std::cos(th));
    return (e.center + s - p).norm();
  };
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < 2 * n; ++j) {
      const double th = M_PI * i / n, ph = M_PI * j / n;
      const double d = eval(th, ph);
      if (d < best) best = d, best_th = th, best_ph = ph;
    }
  }
  double step = M_PI / n;
  for (int it = 0; it < 60; ++it, step *= 0.7) {
    for (int a = -1; a <= 1; ++a) {
      for (int b = -1; b <= 1; ++b) {
        const double d = eval(best_th + a * step, best_ph + b * step);
        if (d < best) best = d, best_th += a * step, best_ph += b * step;
      }
    }
  }
  return best;
}

TEST(Ellipsoid, SphereMatchesClosedForm) {
  Ellipsoid e;
  e.center << 1, 2, 3;
  e.semi_axes << 0.5, 0.5, 0.5;
  EXPECT_NEAR(e.SignedDistance({1, 2, 4}), 0.5, kTol);
  EXPECT_NEAR(e.SignedDistance({1, 2, 3.2}), -0.3, kTol);
  EXPECT_NEAR(e.SphereDistance({2, 2, 3}, 0.25), 0.25, kTol);
}

TEST(Ellipsoid, AxisPointsAndCentre) {
  Ellipsoid e;
  e.semi_axes << 0.25, 0.1, 0.55;
  EXPECT_NEAR(e.SignedDistance({1.0, 0, 0}), 0.75, kTol);
  EXPECT_NEAR(e.SignedDistance({0, -0.3, 0}), 0.2, kTol);
  EXPECT_NEAR(e.SignedDistance({0, 0, 0}), -0.1, kTol);  // deepest point: nearest surface is the minor axis
  EXPECT_TRUE(e.Contains({0.2, 0, 0}));
  EXPECT_FALSE(e.Contains({0.2, 0.1, 0}));
}

TEST(Ellipsoid, MatchesBruteForceOutsideAndInside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> axis(0.1, 0.8), coord(-1.5, 1.5);
  for (int trial = 0; trial < 40; ++trial) {
    Ellipsoid e;
    e.center << coord(rng), coord(rng), coord(rng);
    e.semi_axes << axis(rng), axis(rng), axis(rng);
    const Eigen::Vector3d p = e.center + Eigen::Vector3d(coord(rng), coord(rng), coord(rng)) * 0.6;
    Eigen::Vector3d closest;
    const double d = e.SignedDistance(p, &closest);
    EXPECT_NEAR(std::abs(d), BruteForceDistance(e, p), 1e-6) << "trial " << trial;
    EXPECT_NEAR((closest - e.center).cwiseQuotient(e.semi_axes).norm(), 1.0, 1e-9);
    EXPECT_NEAR((closest - p).norm(), std::abs(d), 1e-9);
    EXPECT_EQ(d < 0, e.Contains(p));
  }
}

// The root solve's answer is the true nearest point for many shapes and points (flat and needle-like
// ellipsoids, points far away, near the surface, near an axis): on the surface, with p - x along the
// surface normal at x, and never farther than a brute-force sample of the surface.
TEST(Ellipsoid, TheNearestPointIsOnTheSurfaceAlongItsNormal) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> axis(0.01, 2.0), unit(-1.0, 1.0), scale(0.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    Ellipsoid e;
    e.center << unit(rng), unit(rng), unit(rng);
    e.semi_axes << axis(rng), axis(rng), axis(rng);
    Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
    if (trial % 5 == 0) dir(trial % 3) *= 1e-7;  // near a principal plane
    const double reach = trial % 7 == 0 ? 50.0 : 3.0 * scale(rng);
    const Eigen::Vector3d p = e.center + reach * dir.cwiseProduct(e.semi_axes);
    Eigen::Vector3d x;
    const double d = e.SignedDistance(p, &x);
    ASSERT_TRUE(std::isfinite(d)) << "trial " << trial;
    // On the surface to a micrometre (near a principal plane of a flat ellipsoid the closest point is
    // ill-conditioned: up to 2e-7 m off it, with bisection to the last bit as with Newton's method).
    const Eigen::Vector3d u = (x - e.center).cwiseQuotient(e.semi_axes);
    const double off_surface = std::abs(u.squaredNorm() - 1.0) /
                               (2.0 * (x - e.center).cwiseQuotient(e.semi_axes.cwiseProduct(e.semi_axes)).norm());
    EXPECT_LT(off_surface, 1e-6) << "trial " << trial;
    EXPECT_NEAR((x - p).norm(), std::abs(d), 1e-9 * std::max(1.0, std::abs(d))) << "trial " << trial;
    const Eigen::Vector3d normal = (x - e.center).cwiseQuotient(e.semi_axes.cwiseProduct(e.semi_axes)).normalized();
    if (std::abs(d) > 1e-6) {
      EXPECT_LT(normal.cross((p - x).normalized()).norm(), 1e-6) << "trial " << trial << " d " << d;
    }
    // No surface point of a coarse sample is nearer (inside, the nearest of the stationary points).
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j < 80; ++j) {
        const double th = M_PI * i / 40, ph = M_PI * j / 40;
        const Eigen::Vector3d q(e.semi_axes.x() * std::sin(th) * std::cos(ph),
                                e.semi_axes.y() * std::sin(th) * std::sin(ph), e.semi_axes.z() * std::cos(th));
        sampled = std::min(sampled, (e.center + q - p).norm());
      }
    }
    EXPECT_LE(std::abs(d), sampled + 1e-9) << "trial " << trial;
  }
}

TEST(Ellipsoid, MinSphereDistanceOverSet) {
  std::vector<Ellipsoid> set(2);
  set[0].center << 0, 0, 0;
  set[0].semi_axes << 1, 1, 1;
  set[1].center << 5, 0, 0;
  set[1].semi_axes << 1, 2, 3;
  EXPECT_NEAR(MinSphereDistance(set, {3, 0, 0}, 0.5), 0.5, kTol);
  EXPECT_TRUE(std::isinf(MinSphereDistance({}, {0, 0, 0}, 0.5)));
}

}  // namespace
}  // namespace rattle

// The cases shared with the Python implementation (rattle_tools.geometry, tested in rattle_tools).
TEST(Ellipsoid, MatchesTheSharedCases) {
  const YAML::Node cases =
      YAML::LoadFile(std::string(RATTLE_CORE_TEST_DATA) + "/ellipsoid_distance_cases.yaml")["cases"];
  ASSERT_GE(cases.size(), 10u);
  for (const auto& c : cases) {
    rattle::Ellipsoid e;
    e.center = rattle::yaml::ReadFixed<3>(c["center"], "center");
    e.semi_axes = rattle::yaml::ReadFixed<3>(c["semi_axes"], "semi_axes");
    const Eigen::Vector3d p = rattle::yaml::ReadFixed<3>(c["point"], "point");
    EXPECT_NEAR(e.SignedDistance(p), c["distance"].as<double>(), 1e-6) << p.transpose();
  }
}
