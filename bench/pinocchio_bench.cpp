// Side-by-side reference timings of Pinocchio's C++ (header-only algorithms, -O3) on the same
// URDFs as crates/rbd/benches/dynamics.rs (the iiwa7; the generated chains of
// bench/scaling.sh). Usage: pinocchio_bench URDF [FRAME]. Built by bench/pinocchio_bench.sh.
#include <pinocchio/parsers/urdf.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/compute-all-terms.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace pinocchio;

template <class F> double time_ns(F f, int n_states) {
  // Median over 15 batches of the mean time per call.
  std::vector<double> batches;
  const int reps = 20000;
  for (int b = 0; b < 15; ++b) {
    auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) f(r % n_states);
    auto t1 = std::chrono::steady_clock::now();
    batches.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / reps);
  }
  std::sort(batches.begin(), batches.end());
  return batches[batches.size() / 2];
}

int main(int argc, char** argv) {
  Model model;
  pinocchio::urdf::buildModel(argv[1], model);
  Data data(model);
  // The frame of the Jacobian: argv[2], default "tool" (the iiwa7's).
  const FrameIndex tool = model.getFrameId(argc > 2 ? argv[2] : "tool");
  const int N = 64;
  std::vector<Eigen::VectorXd> qs, vs, as;
  srand(1);
  for (int i = 0; i < N; ++i) {
    qs.push_back(randomConfiguration(model));
    vs.push_back(Eigen::VectorXd::Random(model.nv));
    as.push_back(Eigen::VectorXd::Random(model.nv));
  }
  Data::Matrix6x J(6, model.nv);
  volatile double sink = 0;
  auto report = [&](const char* name, double ns) { std::printf("%-12s %8.1f ns\n", name, ns); };
  report("fk", time_ns([&](int i) { forwardKinematics(model, data, qs[i]); sink += data.oMi[model.njoints - 1].translation()[0]; }, N));
  report("fk_jacobian", time_ns([&](int i) {
    J.setZero();
    computeFrameJacobian(model, data, qs[i], tool, LOCAL_WORLD_ALIGNED, J);
    sink += J(0, 0);
  }, N));
  report("rnea", time_ns([&](int i) { rnea(model, data, qs[i], vs[i], as[i]); sink += data.tau[0]; }, N));
  report("crba", time_ns([&](int i) { crba(model, data, qs[i]); sink += data.M(0, 0); }, N));
  // Pinocchio fills the upper triangle of M and M⁻¹ only; ours fill both. The same result
  // (a full symmetric matrix, as a factorisation or a product needs it) costs the copy too.
  report("crba_full", time_ns([&](int i) {
    crba(model, data, qs[i]);
    data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
    sink += data.M(model.nv - 1, 0);
  }, N));
  report("aba", time_ns([&](int i) { aba(model, data, qs[i], vs[i], as[i]); sink += data.ddq[0]; }, N));
  report("minv", time_ns([&](int i) { computeMinverse(model, data, qs[i]); sink += data.Minv(0, 0); }, N));
  report("minv_full", time_ns([&](int i) {
    computeMinverse(model, data, qs[i]);
    data.Minv.triangularView<Eigen::StrictlyLower>() = data.Minv.transpose().triangularView<Eigen::StrictlyLower>();
    sink += data.Minv(model.nv - 1, 0);
  }, N));
  report("gravity", time_ns([&](int i) { computeGeneralizedGravity(model, data, qs[i]); sink += data.g[0]; }, N));
  report("nle", time_ns([&](int i) { nonLinearEffects(model, data, qs[i], vs[i]); sink += data.nle[0]; }, N));
  return 0;
}
