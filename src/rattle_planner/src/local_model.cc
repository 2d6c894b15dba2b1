#include "rattle_planner/local_model.h"

#include <unsupported/Eigen/AutoDiff>

namespace rattle_planner {

void TranslationalStepJacobians(double m, double dt, Eigen::Matrix<double, kZ, kZ>* a, Eigen::Matrix<double, kZ, kU>* b) {
  a->setZero();
  b->setZero();
  for (int i = 0; i < 3; ++i) {
    (*a)(kZr + i, kZr + i) = 1.0;
    (*a)(kZr + i, kZv + i) = dt;
    (*a)(kZv + i, kZv + i) = 1.0;
    (*a)(kZpv + i, kZpv + i) = 1.0;
    (*b)(kZr + i, i) = 0.5 * dt * dt / m;
    (*b)(kZv + i, i) = dt / m;
    (*b)(kZpv + i, i) = -dt / (m * m);
  }
}

void AugmentedStepJacobians(const ZVec<double>& z, const UVec<double>& u, double m, const Eigen::Vector3d& inertia,
                            double dt, ZVec<double>* next, Eigen::Matrix<double, kZ, kZ>* a,
                            Eigen::Matrix<double, kZ, kU>* b, double forget) {
  TranslationalStepJacobians(m, dt, a, b);
  for (int i = 0; i < 3; ++i) {
    (*next)(kZr + i) = z(kZr + i) + z(kZv + i) * dt + u(i) * 0.5 * dt * dt / m;
    (*next)(kZv + i) = z(kZv + i) + u(i) * dt / m;
    (*next)(kZpv + i) = z(kZpv + i) - u(i) * dt / (m * m);
  }
  using Derivatives = Eigen::Matrix<double, kZrot + 3, 1>;
  using Ad = Eigen::AutoDiffScalar<Derivatives>;
  RotVec<Ad> za;
  Eigen::Matrix<Ad, 3, 1> ta;
  for (int i = 0; i < kZrot; ++i) za(i) = Ad(z(kZq + i), kZrot + 3, i);
  for (int i = 0; i < 3; ++i) ta(i) = Ad(u(3 + i), kZrot + 3, kZrot + i);
  const RotVec<Ad> out = RotationalStep<Ad>(za, ta, inertia, dt);
  for (int i = 0; i < kZrot; ++i) {
    (*next)(kZq + i) = out(i).value();
    a->block<1, kZrot>(kZq + i, kZq) = out(i).derivatives().head<kZrot>().transpose();
    b->block<1, 3>(kZq + i, 3) = out(i).derivatives().tail<3>().transpose();
  }
  if (forget != 1.0) {
    for (int j = 0; j < 9; ++j) {
      (*next)(kZpw + j) *= forget;
      a->row(kZpw + j) *= forget;
      b->row(kZpw + j) *= forget;
    }
  }
}

}  // namespace rattle_planner
