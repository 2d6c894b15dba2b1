#include "rattle_planner/local_model.h"

#include <cmath>

namespace rattle_planner {
namespace {

using RotJacobian = Eigen::Matrix<double, kZrot, kZrot + 3>;  // d(rotational part) / d[z_rot, tau]

// The rotational derivative f(z, tau) (RotationalDerivative) and its Jacobian applied to a tangent:
// out = [df/dz, df/dtau] dz (16 x 19), written by blocks: q' depends on q and omega, omega' on omega and tau,
// psi' = a(omega) psi + g(omega, tau) on omega, psi and tau. About a third of a dense product's work.
void RotationalTangent(const RotVec<double>& z, const Eigen::Vector3d& inertia, const RotJacobian& dz,
                       RotJacobian* out) {
  const double qx = z(0), qy = z(1), qz = z(2), qw = z(3);
  const double wx = z(4), wy = z(5), wz = z(6);
  const double ix = inertia(0), iy = inertia(1), iz = inertia(2);
  const double c0 = (iz - iy) / ix, c1 = (ix - iz) / iy, c2 = (iy - ix) / iz;
  Eigen::Matrix4d fqq;
  fqq << 0.0, wz, -wy, wx,  //
      -wz, 0.0, wx, wy,     //
      wy, -wx, 0.0, wz,     //
      -wx, -wy, -wz, 0.0;
  fqq *= 0.5;
  Eigen::Matrix<double, 4, 3> fqw;
  fqw << qw, -qz, qy,  //
      qz, qw, -qx,     //
      -qy, qx, qw,     //
      -qx, -qy, -qz;
  fqw *= 0.5;
  Eigen::Matrix3d a;             // d omega' / d omega
  a << 0.0, -c0 * wz, -c0 * wy,  //
      -c1 * wz, 0.0, -c1 * wx,   //
      -c2 * wy, -c2 * wx, 0.0;
  // psi' (row-major psi(i, j) at 3 i + j): d/d psi = a (x) I3 (a has a zero diagonal); d/d omega from a's
  // and g's dependence.
  const double* psi = z.data() + 7;  // psi(l, j) = psi[3 l + j]
  Eigen::Matrix<double, 9, 3> fpw;
  for (int j = 0; j < 3; ++j) {
    // sum_l (d a_il / d omega_n) psi_lj
    fpw.row(j) << 0.0, -c0 * psi[6 + j], -c0 * psi[3 + j];
    fpw.row(3 + j) << -c1 * psi[6 + j], 0.0, -c1 * psi[j];
    fpw.row(6 + j) << -c2 * psi[3 + j], -c2 * psi[j], 0.0;
  }
  // g = [-fx/ix, wy wz/ix, -wy wz/ix; -wz wx/iy, -fy/iy, wz wx/iy; wx wy/iz, -wx wy/iz, -fz/iz].
  const Eigen::RowVector3d d_yz(0.0, wz, wy), d_zx(wz, 0.0, wx), d_xy(wy, wx, 0.0);
  fpw.row(0) -= a.row(0) / ix;
  fpw.row(1) += d_yz / ix;
  fpw.row(2) -= d_yz / ix;
  fpw.row(3) -= d_zx / iy;
  fpw.row(4) -= a.row(1) / iy;
  fpw.row(5) += d_zx / iy;
  fpw.row(6) += d_xy / iz;
  fpw.row(7) -= d_xy / iz;
  fpw.row(8) -= a.row(2) / iz;
  // lazyProduct: coefficient-wise products; Eigen's blocked GEMM, which it picks for these sizes, spent
  // most of the time packing.
  out->topRows<4>().noalias() = fqq.lazyProduct(dz.topRows<4>());
  out->topRows<4>().noalias() += fqw.lazyProduct(dz.middleRows<3>(4));
  out->middleRows<3>(4).noalias() = a.lazyProduct(dz.middleRows<3>(4));
  out->bottomRows<9>().noalias() = fpw.lazyProduct(dz.middleRows<3>(4));
  for (int i = 0; i < 3; ++i) {
    for (int l = 0; l < 3; ++l) {
      if (l != i) out->middleRows<3>(7 + 3 * i) += a(i, l) * dz.middleRows<3>(7 + 3 * l);
    }
  }
  // d/d tau: omega' through I^-1, psi' through g's diagonal -f_i / I_i.
  (*out)(4, kZrot) += 1.0 / ix;
  (*out)(5, kZrot + 1) += 1.0 / iy;
  (*out)(6, kZrot + 2) += 1.0 / iz;
  (*out)(7, kZrot) -= 1.0 / (ix * ix);
  (*out)(11, kZrot + 1) -= 1.0 / (iy * iy);
  (*out)(15, kZrot + 2) -= 1.0 / (iz * iz);
}

}  // namespace

void TranslationalStepJacobians(double m, double dt, Eigen::Matrix<double, kZ, kZ>* a,
                                Eigen::Matrix<double, kZ, kU>* b) {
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
  // RK4 of the rotational part with its tangent carried through the stages (the same arithmetic as
  // RotationalStep for the value), then the quaternion's normalisation.
  const Eigen::Vector3d tau = u.tail<3>();
  const double h = dt;
  const RotVec<double> r = z.segment<kZrot>(kZq);
  RotJacobian identity = RotJacobian::Zero();
  identity.leftCols<kZrot>().setIdentity();
  const RotVec<double> k1 = RotationalDerivative<double>(r, tau, inertia);
  const RotVec<double> r2 = r + (h * 0.5) * k1;
  const RotVec<double> k2 = RotationalDerivative<double>(r2, tau, inertia);
  const RotVec<double> r3 = r + (h * 0.5) * k2;
  const RotVec<double> k3 = RotationalDerivative<double>(r3, tau, inertia);
  const RotVec<double> r4 = r + h * k3;
  const RotVec<double> k4 = RotationalDerivative<double>(r4, tau, inertia);
  RotJacobian dk1, dk2, dk3, dk4, stage;
  RotationalTangent(r, inertia, identity, &dk1);
  stage = identity + (h * 0.5) * dk1;
  RotationalTangent(r2, inertia, stage, &dk2);
  stage = identity + (h * 0.5) * dk2;
  RotationalTangent(r3, inertia, stage, &dk3);
  stage = identity + h * dk3;
  RotationalTangent(r4, inertia, stage, &dk4);
  RotVec<double> out = r + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  RotJacobian d_out = identity + (h / 6.0) * (dk1 + 2.0 * dk2 + 2.0 * dk3 + dk4);
  const double n = std::sqrt(out(0) * out(0) + out(1) * out(1) + out(2) * out(2) + out(3) * out(3));
  for (int i = 0; i < 4; ++i) out(i) /= n;
  // d(q / |q|) = (I - q_hat q_hat^T) dq / |q|.
  const Eigen::Vector4d q_hat = out.head<4>();
  const Eigen::Matrix<double, 4, kZrot + 3> dq = d_out.topRows<4>();
  d_out.topRows<4>().noalias() = (dq - q_hat.lazyProduct(q_hat.transpose().lazyProduct(dq))) / n;
  next->segment<kZrot>(kZq) = out;
  a->block<kZrot, kZrot>(kZq, kZq) = d_out.leftCols<kZrot>();
  b->block<kZrot, 3>(kZq, 3) = d_out.rightCols<3>();
  if (forget != 1.0) {
    for (int j = 0; j < 9; ++j) {
      (*next)(kZpw + j) *= forget;
      a->row(kZpw + j) *= forget;
      b->row(kZpw + j) *= forget;
    }
  }
}

}  // namespace rattle_planner
