#include "common/nn/mlp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

#include "tests/common/nn/malloc_counter.h"

namespace mact::common {
namespace {

RowMatrix random_matrix(int rows, int cols, Rng& rng, float scale = 1.0f) {
  std::normal_distribution<float> normal(0.0f, scale);
  RowMatrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

// L = sum_ij c_ij y_ij, accumulated in double so the finite differences are
// limited by the float forward only.
double weighted_output(const Mlp& net, const RowMatrix& x, const RowMatrix& c, MlpWorkspace& ws) {
  net.forward(x, ws);
  return (ws.output().cast<double>().array() * c.cast<double>().array()).sum();
}

double relative_error(const Eigen::VectorXd& analytic, const Eigen::VectorXd& numeric) {
  return (analytic - numeric).norm() / std::max(1e-12, numeric.norm());
}

TEST(MlpTest, LayoutIsFlatWithPerLayerViews) {
  Rng rng(1);
  Mlp net({3, 4, 2}, rng);
  EXPECT_EQ(net.num_parameters(), 3 * 4 + 4 + 4 * 2 + 2);
  EXPECT_EQ(net.weight(0).data(), net.parameters().data());
  EXPECT_EQ(net.bias(0).data(), net.parameters().data() + 12);
  EXPECT_EQ(net.weight(1).data(), net.parameters().data() + 16);
  EXPECT_EQ(net.bias(1).data(), net.parameters().data() + 24);
  EXPECT_EQ(net.forward_macs_per_sample(), 3 * 4 + 4 * 2);
  // PyTorch default bound 1/sqrt(fan_in).
  EXPECT_LE(net.weight(0).cwiseAbs().maxCoeff(), 1.0f / std::sqrt(3.0f));
  EXPECT_LE(net.weight(1).cwiseAbs().maxCoeff(), 0.5f);
  EXPECT_GT(net.weight(0).cwiseAbs().maxCoeff(), 0.0f);
}

TEST(MlpTest, ForwardMatchesHandComputation) {
  Mlp net({2, 2, 1});
  net.weight(0) << 1, -1, 2, 0.5;  // W0 (in x out)
  net.bias(0) << 0.5f, -3.0f;
  net.weight(1) << 2, 10;
  net.bias(1) << 1;
  RowMatrix x(2, 2);
  x << 1, 2, -1, 0;
  MlpWorkspace ws;
  net.forward(x, ws);
  // sample 0: z = [1+4+0.5, -1+1-3] = [5.5, -3] -> relu [5.5, 0] -> 2*5.5 + 1 = 12
  // sample 1: z = [-1+0.5, 1-3] = [-0.5, -2] -> relu [0, 0] -> 1
  EXPECT_FLOAT_EQ(ws.output()(0, 0), 12.0f);
  EXPECT_FLOAT_EQ(ws.output()(1, 0), 1.0f);
}

TEST(MlpTest, ParameterAndInputGradientsMatchCentralDifferences) {
  Rng rng(7);
  Mlp net({5, 16, 12, 3}, rng);
  const RowMatrix x = random_matrix(9, 5, rng);
  const RowMatrix c = random_matrix(9, 3, rng);
  MlpWorkspace ws;
  net.forward(x, ws);
  Eigen::VectorXf grad;
  RowMatrix grad_x;
  net.backward(x, c, ws, &grad, &grad_x);

  constexpr float kStep = 1e-3f;
  Eigen::VectorXd numeric(net.num_parameters());
  for (int i = 0; i < net.num_parameters(); ++i) {
    Mlp probe = net;
    probe.parameters()[i] += kStep;
    const double plus = weighted_output(probe, x, c, ws);
    probe.parameters()[i] -= 2 * kStep;
    const double minus = weighted_output(probe, x, c, ws);
    numeric[i] = (plus - minus) / (2.0 * kStep);
  }
  EXPECT_LT(relative_error(grad.cast<double>(), numeric), 1e-2);
  // And per layer, so a wrong bias or a wrong last layer cannot hide.
  for (int l = 0; l < net.num_layers(); ++l) {
    const Eigen::Index begin = net.weight_offset(l);
    const Eigen::Index size = net.weight(l).size() + net.bias(l).size();
    EXPECT_LT(relative_error(grad.segment(begin, size).cast<double>(), numeric.segment(begin, size)),
              1e-2)
        << "layer " << l;
  }

  Eigen::VectorXd numeric_x(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    RowMatrix probe = x;
    probe.data()[i] += kStep;
    const double plus = weighted_output(net, probe, c, ws);
    probe.data()[i] -= 2 * kStep;
    const double minus = weighted_output(net, probe, c, ws);
    numeric_x[i] = (plus - minus) / (2.0 * kStep);
  }
  const Eigen::VectorXd analytic_x = Eigen::Map<const Eigen::VectorXf>(grad_x.data(), grad_x.size()).cast<double>();
  EXPECT_LT(relative_error(analytic_x, numeric_x), 1e-2);
}

TEST(MlpTest, TwoPartInputEqualsConcatenation) {
  Rng rng(3);
  Mlp net({6, 8, 2}, rng);
  const RowMatrix a = random_matrix(4, 4, rng);
  const RowMatrix b = random_matrix(4, 2, rng);
  RowMatrix ab(4, 6);
  ab << a, b;
  const RowMatrix c = random_matrix(4, 2, rng);

  MlpWorkspace ws_cat, ws_two;
  net.forward(ab, ws_cat);
  net.forward(a, b, ws_two);
  EXPECT_TRUE(ws_cat.output().isApprox(ws_two.output(), 1e-6f));

  Eigen::VectorXf grad_cat, grad_two;
  RowMatrix dx, da, db;
  net.backward(ab, c, ws_cat, &grad_cat, &dx);
  net.backward(a, b, c, ws_two, &grad_two, &da, &db);
  EXPECT_TRUE(grad_cat.isApprox(grad_two, 1e-6f));
  EXPECT_TRUE(dx.leftCols(4).isApprox(da, 1e-6f));
  EXPECT_TRUE(dx.rightCols(2).isApprox(db, 1e-6f));

  // Input gradient only: no parameter gradient requested, same input gradient.
  RowMatrix db_only;
  net.backward(a, b, c, ws_two, nullptr, nullptr, &db_only);
  EXPECT_TRUE(db_only.isApprox(db, 1e-6f));
}

TEST(MlpTest, BlocksOfALargerBatchAreAcceptedWithoutCopy) {
  Rng rng(4);
  Mlp net({3, 5, 2}, rng);
  const RowMatrix big = random_matrix(6, 5, rng);  // columns 1..3 are the input
  const RowMatrix x = big.middleCols(1, 3);
  MlpWorkspace ws_block, ws_copy;
  net.forward(big.middleCols(1, 3), ws_block);
  net.forward(x, ws_copy);
  EXPECT_TRUE(ws_block.output().isApprox(ws_copy.output(), 1e-6f));
}

TEST(MlpTest, BatchOneEqualsRowsOfBatchN) {
  Rng rng(5);
  Mlp net({54, 64, 64, 4}, rng);
  const RowMatrix x = random_matrix(10, 54, rng);
  MlpWorkspace ws_batch, ws_one;
  net.forward(x, ws_batch);
  for (int i = 0; i < 10; ++i) {
    net.forward(x.row(i), ws_one);
    EXPECT_TRUE(ws_one.output().isApprox(ws_batch.output().row(i), 1e-5f)) << "row " << i;
  }
}

// A layer's weight gradient left to the caller, computed on another thread
// while backward propagates further down: the same floats as backward(), the
// callback called once, and the deferred block untouched until the caller
// writes it.
TEST(MlpTest, DeferredWeightGradientOnAnotherThreadEqualsBackward) {
  for (const std::vector<int>& sizes : {std::vector<int>{7, 5, 3}, std::vector<int>{55, 128, 128, 4},
                                        std::vector<int>{9, 16, 12, 8, 2}}) {
    Rng rng(11);
    Mlp net(sizes, rng);
    const RowMatrix x = random_matrix(32, sizes.front(), rng);
    const RowMatrix dy = random_matrix(32, sizes.back(), rng);
    MlpWorkspace ws;
    net.forward(x, ws);
    Eigen::VectorXf expected;
    net.backward(x, dy, ws, &expected);
    for (int deferred = 0; deferred + 1 < net.num_layers(); ++deferred) {
      SCOPED_TRACE("layers " + std::to_string(net.num_layers()) + ", deferred " + std::to_string(deferred));
      const std::ptrdiff_t begin = net.weight_offset(deferred);
      const std::ptrdiff_t end = begin + static_cast<std::ptrdiff_t>(sizes[deferred]) * sizes[deferred + 1] +
                                 sizes[deferred + 1];
      struct Context {
        const Mlp* net;
        const RowMatrix* x;
        MlpWorkspace* ws;
        Eigen::VectorXf* grad;
        int layer;
        int calls = 0;
        std::thread thread;
      };
      Eigen::VectorXf grad = Eigen::VectorXf::Constant(net.num_parameters(), -7.0f);
      Context context{&net, &x, &ws, &grad, deferred, 0, std::thread()};
      net.backward_deferring(x, dy, ws, &grad, deferred, [](void* raw) {
        auto& c = *static_cast<Context*>(raw);
        ++c.calls;
        c.thread = std::thread([&c] { c.net->deferred_weight_gradient(*c.x, *c.ws, c.layer, c.grad); });
      }, &context);
      ASSERT_EQ(context.calls, 1);
      context.thread.join();
      EXPECT_EQ(grad, expected);  // bit for bit

      // Without the caller's share the deferred block keeps what it held.
      Eigen::VectorXf partial = Eigen::VectorXf::Constant(net.num_parameters(), -7.0f);
      net.backward_deferring(x, dy, ws, &partial, deferred, [](void*) {}, nullptr);
      EXPECT_TRUE((partial.segment(begin, end - begin).array() == -7.0f).all());
      EXPECT_EQ(partial.head(begin), expected.head(begin));
      EXPECT_EQ(partial.tail(partial.size() - end), expected.tail(expected.size() - end));
    }
  }
}

// The counter the allocation-free tests trust: it sees what it must see.
TEST(AllocationCounterTest, CountsDeliberateAllocationsAndNothingElse) {
  long idle = -1;
  long counted = -1;
  {
    testing::AllocationCounter counter;  // throws if its own probe goes uncounted
    idle = counter.count();
    std::vector<float>* volatile vector = new std::vector<float>(1000);  // two allocations
    delete vector;
    void* (*volatile allocate)(std::size_t) = &std::malloc;
    std::free(allocate(16));
    counted = counter.count();
  }
  EXPECT_EQ(idle, 0);
  EXPECT_EQ(counted, 3);
}

TEST(MlpTest, ForwardAndBackwardAllocateNothingAfterWarmUp) {
  Rng rng(6);
  Mlp net({56, 256, 256, 1}, rng);
  const RowMatrix obs = random_matrix(256, 54, rng);
  const RowMatrix act = random_matrix(256, 2, rng);
  const RowMatrix dy = random_matrix(256, 1, rng);
  MlpWorkspace ws;
  Eigen::VectorXf grad;
  RowMatrix d_act;
  net.forward(obs, act, ws);
  net.backward(obs, act, dy, ws, &grad, nullptr, &d_act);
  long allocations = 0;
  {
    testing::AllocationCounter counter;
    for (int i = 0; i < 3; ++i) {
      net.forward(obs, act, ws);
      net.backward(obs, act, dy, ws, &grad, nullptr, &d_act);
      net.backward(obs, act, dy, ws, nullptr, nullptr, &d_act);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace mact::common
