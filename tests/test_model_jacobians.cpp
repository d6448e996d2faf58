// Every model's AutoDiff Jacobians (flow, guard, reset; w.r.t. state and parameters)
// against central differences, at a nominal state and at random states.

#include <random>
#include <tuple>

#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// Central differences of these smooth closed-form functions are accurate to ~eps^(2/3)
// times the size of their third derivatives (O(1) to O(10) here): 1e-7 leaves margin.
constexpr double kJacobianTol = 1e-7;

class ModelJacobians : public ::testing::TestWithParam<ModelCase> {
 protected:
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
  const ModelInfo& info = model->info();
  const int m = info.parameter_count();
  for (int phase = 0; phase < info.phase_count(); ++phase) {
    // Phase sizes: n in, n_next out of the reset (the section's after the last phase).
    const int n = info.phase_dim(phase);
    const int n_next = phase + 1 < info.phase_count() ? info.phase_dim(phase + 1) : info.state_dim();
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

TEST_P(ModelJacobians, GuardAndResetMatchFiniteDifferences) {
  const auto& [label, model, p] = std::tie(GetParam().label, GetParam().model, GetParam().p);
  const ModelInfo& info = model->info();
  const int m = info.parameter_count();
  for (int phase = 0; phase < info.phase_count(); ++phase) {
    // Phase sizes: n in, n_next out of the reset (the section's after the last phase).
    const int n = info.phase_dim(phase);
    const int n_next = phase + 1 < info.phase_count() ? info.phase_dim(phase + 1) : info.state_dim();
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
