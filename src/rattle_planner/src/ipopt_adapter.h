#pragma once
// Ipopt's TNLP interface over LocalNlp (private header), for all of its variables or one part of
// them: the forces and the torques are separable (the translation depends on the world-frame forces
// only, the attitude on the torques only, the mass information on the forces, the inertias' on the
// torques; no constraint has both), so each part is its own NLP of half the size, the other part
// held at its value in x0.

#include <IpTNLP.hpp>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rattle_planner/local_nlp.h"

namespace rattle_planner {

enum class NlpPart { kAll, kForces, kTorques };

class IpoptAdapter final : public Ipopt::TNLP {
 public:
  // x0: all of LocalNlp's variables (the part's start and the rest's fixed values).
  IpoptAdapter(LocalNlp* nlp, const Eigen::VectorXd& x0, NlpPart part = NlpPart::kAll);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  const Eigen::VectorXd& solution() const { return x_; }  // all variables
  bool finite() const { return finite_; }

 private:
  const Eigen::VectorXd& Full(const Ipopt::Number* x);  // x_full_ with the part's variables from x

  LocalNlp* nlp_;
  Eigen::VectorXd x0_, x_, x_full_, scratch_, lambda_full_;
  std::vector<int> vars_, rows_;        // the part's variables and constraint rows (LocalNlp's indices)
  std::vector<int> jac_, jac_row_, jac_col_;  // the part's Jacobian entries: index in LocalNlp's, row, column
  std::vector<int> hess_;               // the part's Hessian entries: index in LocalNlp's lower triangle
  bool finite_ = true;
};

}  // namespace rattle_planner
