// Every model's AutoDiff Jacobians (flow, guard, reset; w.r.t. state and parameters)
// against central differences, at a nominal state and at random states.

#include <limits>
#include <random>
#include <tuple>
#include <utility>

#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// Central differences of these smooth closed-form functions are accurate to ~eps^(2/3)
// times the size of their third derivatives (O(1) to O(10) here): 1e-7 leaves margin.
constexpr double kJacobianTol = 1e-7;

class ModelJacobians : public ::testing::TestWithParam<ModelCase> {
 protected:
  // Phase k's sizes: n_k in, n_k+1 out of its reset (the section's after the last phase).
  std::pair<int, int> sizes(int k) const {
    const ModelInfo& info = GetParam().model->info();
    return {info.phase_dim(k), k + 1 < info.phase_count() ? info.phase_dim(k + 1) : info.state_dim()};
  }

  // States of phase k to check: the nominal one and a few random perturbations of it.
  std::vector<Eigen::VectorXd> states(int k) const {
    std::vector<Eigen::VectorXd> out{GetParam().state_of_phase(k)};
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> d(-0.2, 0.2);
    for (int r = 0; r < 4; ++r) {
      Eigen::VectorXd x = out.front();
      for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += d(rng);
      out.push_back(x);
    }
    return out;
  }
};

TEST_P(ModelJacobians, FlowMatchesFiniteDifferences) {
  const auto& [label, model, p] = std::tie(GetParam().label, GetParam().model, GetParam().p);
  const int m = model->info().parameter_count();
  for (int phase = 0; phase < model->info().phase_count(); ++phase) {
    const int n = sizes(phase).first;
    for (const Eigen::VectorXd& x : states(phase)) {
      Eigen::VectorXd f(n), f_plain(n);
      Eigen::MatrixXd A(n, n), B(n, m);
      model->flow(phase, x.data(), p.data(), f.data(), A.data(), B.data());
      model->flow(phase, x.data(), p.data(), f_plain.data(), nullptr, nullptr);
      EXPECT_TRUE(matrices_near(f, f_plain, 0.0)) << "values with and without derivatives";
      auto of_x = [&](const Eigen::VectorXd& xx) {
        Eigen::VectorXd out(n);
        model->flow(phase, xx.data(), p.data(), out.data(), nullptr, nullptr);
        return out;
      };
      auto of_p = [&](const Eigen::VectorXd& pp) {
        Eigen::VectorXd out(n);
        model->flow(phase, x.data(), pp.data(), out.data(), nullptr, nullptr);
        return out;
      };
      EXPECT_TRUE(matrices_near(A, central_difference(of_x, x), kJacobianTol)) << label;
      EXPECT_TRUE(matrices_near(B, central_difference(of_p, p), kJacobianTol)) << label;
      // Only df/dx requested: the same numbers.
      Eigen::MatrixXd A_only(n, n);
      model->flow(phase, x.data(), p.data(), f.data(), A_only.data(), nullptr);
      EXPECT_TRUE(matrices_near(A_only, A, 0.0));
    }
  }
}

TEST_P(ModelJacobians, FlowTangentIsTheVariationalRightHandSide) {
  // flow_tangent (AutoDiff seeded with the columns of Phi and Phip) against the Jacobians
  // multiplied out, as HybridModel's default does: the same numbers up to the order of the
  // sums (a few ulps of the products' size), the flow itself bit for bit.
  const auto& [label, model, p] = std::tie(GetParam().label, GetParam().model, GetParam().p);
  const int m = model->info().parameter_count();
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int phase = 0; phase < model->info().phase_count(); ++phase) {
    const int n = sizes(phase).first;  // Phi and Phip are the phase's own (n_k x n_k, n_k x m)
    for (const Eigen::VectorXd& x : states(phase)) {
      Eigen::MatrixXd Phi(n, n), Phip(n, m);
      for (Eigen::Index k = 0; k < Phi.size(); ++k) Phi.data()[k] = d(rng);
      for (Eigen::Index k = 0; k < Phip.size(); ++k) Phip.data()[k] = d(rng);
      Eigen::VectorXd f(n), f_tangent(n), f_default(n), f_x_only(n);
      Eigen::MatrixXd A(n, n), B(n, m);
      model->flow(phase, x.data(), p.data(), f.data(), A.data(), B.data());
      Eigen::MatrixXd dPhi(n, n), dPhip(n, m), dPhi_default(n, n), dPhip_default(n, m),
          dPhi_x_only(n, n);
      model->flow_tangent(phase, x.data(), p.data(), Phi.data(), Phip.data(), f_tangent.data(),
                          dPhi.data(), dPhip.data());
      model->HybridModel::flow_tangent(phase, x.data(), p.data(), Phi.data(), Phip.data(),
                                       f_default.data(), dPhi_default.data(), dPhip_default.data());
      model->flow_tangent(phase, x.data(), p.data(), Phi.data(), nullptr, f_x_only.data(),
                          dPhi_x_only.data(), nullptr);
      EXPECT_TRUE(matrices_near(f_tangent, f, 0.0)) << label;
      EXPECT_TRUE(matrices_near(f_default, f, 0.0)) << label;
      EXPECT_TRUE(matrices_near(f_x_only, f, 0.0)) << label;
      const double scale = 1.0 + A.cwiseAbs().maxCoeff() * 2.0 * n + B.cwiseAbs().maxCoeff();
      const double tol = 16 * std::numeric_limits<double>::epsilon() * scale;
      EXPECT_TRUE(matrices_near(dPhi, A * Phi, tol)) << label;
      EXPECT_TRUE(matrices_near(dPhip, A * Phip + B, tol)) << label;
      EXPECT_TRUE(matrices_near(dPhi_default, A * Phi, tol)) << label;
      EXPECT_TRUE(matrices_near(dPhip_default, A * Phip + B, tol)) << label;
      EXPECT_TRUE(matrices_near(dPhi_x_only, dPhi, tol)) << label;
    }
  }
}

TEST_P(ModelJacobians, GuardAndResetMatchFiniteDifferences) {
  const auto& [label, model, p] = std::tie(GetParam().label, GetParam().model, GetParam().p);
  const int m = model->info().parameter_count();
  for (int phase = 0; phase < model->info().phase_count(); ++phase) {
    const int n = sizes(phase).first, n_next = sizes(phase).second;
    for (const Eigen::VectorXd& x : states(phase)) {
      Eigen::RowVectorXd gx(n), gp(m);
      const double g = model->guard(phase, x.data(), p.data(), gx.data(), gp.data());
      EXPECT_EQ(g, model->guard(phase, x.data(), p.data(), nullptr, nullptr));
      auto guard_x = [&](const Eigen::VectorXd& xx) {
        return vec({model->guard(phase, xx.data(), p.data(), nullptr, nullptr)});
      };
      auto guard_p = [&](const Eigen::VectorXd& pp) {
        return vec({model->guard(phase, x.data(), pp.data(), nullptr, nullptr)});
      };
      EXPECT_TRUE(matrices_near(gx, central_difference(guard_x, x), kJacobianTol)) << label;
      EXPECT_TRUE(matrices_near(gp, central_difference(guard_p, p), kJacobianTol)) << label;

      Eigen::VectorXd r(n_next), r_plain(n_next);
      Eigen::MatrixXd Rx(n_next, n), Rp(n_next, m);
      model->reset(phase, x.data(), p.data(), r.data(), Rx.data(), Rp.data());
      model->reset(phase, x.data(), p.data(), r_plain.data(), nullptr, nullptr);
      EXPECT_TRUE(matrices_near(r, r_plain, 0.0));
      auto reset_x = [&](const Eigen::VectorXd& xx) {
        Eigen::VectorXd out(n_next);
        model->reset(phase, xx.data(), p.data(), out.data(), nullptr, nullptr);
        return out;
      };
      auto reset_p = [&](const Eigen::VectorXd& pp) {
        Eigen::VectorXd out(n_next);
        model->reset(phase, x.data(), pp.data(), out.data(), nullptr, nullptr);
        return out;
      };
      EXPECT_TRUE(matrices_near(Rx, central_difference(reset_x, x), kJacobianTol)) << label;
      EXPECT_TRUE(matrices_near(Rp, central_difference(reset_p, p), kJacobianTol)) << label;
    }
  }
}

TEST_P(ModelJacobians, EntryMapMatchesFiniteDifferences) {
  const ModelCase& c = GetParam();
  const ModelInfo& info = c.model->info();
  const int n = info.state_dim(), n0 = info.phase_dim(0), m = info.parameter_count();
  Eigen::VectorXd z(n0), z_plain(n0);
  Eigen::MatrixXd Zx(n0, n), Zp(n0, m);
  c.model->enter(c.x.data(), c.p.data(), z.data(), Zx.data(), Zp.data());
  c.model->enter(c.x.data(), c.p.data(), z_plain.data(), nullptr, nullptr);
  EXPECT_TRUE(matrices_near(z, z_plain, 0.0));
  auto of_x = [&](const Eigen::VectorXd& xx) {
    Eigen::VectorXd out(n0);
    c.model->enter(xx.data(), c.p.data(), out.data(), nullptr, nullptr);
    return out;
  };
  auto of_p = [&](const Eigen::VectorXd& pp) {
    Eigen::VectorXd out(n0);
    c.model->enter(c.x.data(), pp.data(), out.data(), nullptr, nullptr);
    return out;
  };
  EXPECT_TRUE(matrices_near(Zx, central_difference(of_x, c.x), kJacobianTol)) << c.label;
  EXPECT_TRUE(matrices_near(Zp, central_difference(of_p, c.p), kJacobianTol)) << c.label;
}

INSTANTIATE_TEST_SUITE_P(AllModels, ModelJacobians, ::testing::ValuesIn(model_cases()),
                         [](const auto& info) { return info.param.label; });

}  // namespace
}  // namespace gaitcycle::testing
