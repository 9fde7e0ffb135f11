// Interoperability with numpy itself. NumpyFiles reads files written by numpy_files.py (np.save,
// np.savez, np.savez_compressed): the committed ones in data/, or a fresh set in $UDIL_NUMPY_DIR
// when CTest has python3-numpy. WriteFilesForNumpy writes files that numpy_files.py then checks
// with np.load (into $UDIL_NUMPY_OUT when set). Values follow the formulas in numpy_files.py.

#include <udil/io/checkpoint.hpp>
#include <udil/io/demonstrations.hpp>
#include <udil/io/npy.hpp>
#include <udil/io/npz.hpp>
#include <udil/nn/serialization.hpp>

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <string>

namespace {

using udil::NpyArray;
using udil::NpyType;

std::string numpy_file(const std::string& name) {
  const char* dir = std::getenv("UDIL_NUMPY_DIR");
  return std::string(dir && *dir ? dir : "data") + "/" + name;
}

// numpy_files.py's grid(): element [i, j] = i - j / 4.
Eigen::MatrixXd grid(Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j)
      m(i, j) = static_cast<double>(i) - static_cast<double>(j) / 4.0;
  return m;
}

TEST(NumpyFiles, ArraysOfEveryTypeAndOrder) {
  for (const char* name : {"f8_c.npy", "f8_fortran.npy", "f8_big.npy", "f8_v2.npy"}) {
    const NpyArray a = udil::read_npy(numpy_file(name));
    EXPECT_EQ(a.type, NpyType::float64) << name;
    EXPECT_EQ(a.to_matrix(), grid(3, 4)) << name;
  }
  EXPECT_TRUE(udil::read_npy(numpy_file("f8_fortran.npy")).fortran_order);
  const NpyArray f4 = udil::read_npy(numpy_file("f4.npy"));
  EXPECT_EQ(f4.type, NpyType::float32);
  EXPECT_EQ(f4.to_matrix<float>(), grid(2, 5).cast<float>());
  Eigen::MatrixXi i4(2, 3);
  i4 << -3, -2, -1, 0, 1, 2;
  EXPECT_EQ(udil::read_npy(numpy_file("i4.npy")).to_matrix<int>(), i4);
  const NpyArray i8 = udil::read_npy(numpy_file("i8_big.npy"));
  EXPECT_EQ(i8.type, NpyType::int64);
  EXPECT_EQ(i8.to_vector<std::int64_t>(),
            (Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>::LinSpaced(6, -3, 2)));
  EXPECT_EQ(udil::read_npy(numpy_file("u1.npy")).to_vector<int>(),
            Eigen::VectorXi::LinSpaced(6, 250, 255));
  const NpyArray b1 = udil::read_npy(numpy_file("b1.npy"));
  EXPECT_EQ(b1.type, NpyType::boolean);
  EXPECT_EQ(b1.data, (std::vector<unsigned char>{1, 0, 0, 1}));
  const NpyArray scalar = udil::read_npy(numpy_file("scalar.npy"));
  EXPECT_TRUE(scalar.shape.empty());
  EXPECT_EQ(scalar.to_matrix()(0, 0), 2.5);
  EXPECT_EQ(udil::read_npy(numpy_file("empty.npy")).shape, (std::vector<std::uint64_t>{0, 3}));
  // arange(24).reshape(2, 3, 4) in Fortran order: row i holds elements [i, j, k] in C order.
  const Eigen::MatrixXd cube = udil::read_npy(numpy_file("f8_3d_fortran.npy")).to_matrix();
  ASSERT_EQ(cube.rows(), 2);
  ASSERT_EQ(cube.cols(), 12);
  for (Eigen::Index i = 0; i < 2; ++i)
    for (Eigen::Index c = 0; c < 12; ++c) EXPECT_EQ(cube(i, c), static_cast<double>(12 * i + c));
}

// numpy_files.py's expert(): obs row r = [r + c / 8], actions [-(2 r + k)], rewards r / 4.
void expect_expert(const udil::Demonstrations& d, std::vector<Eigen::Index> lengths,
                   Eigen::Index dim, Eigen::Index action_dim) {
  ASSERT_EQ(d.trajectories.size(), lengths.size());
  Eigen::Index row = 0;
  for (std::size_t e = 0; e < lengths.size(); ++e) {
    const udil::Trajectory& t = d.trajectories[e];
    ASSERT_EQ(t.states.rows(), lengths[e]);
    ASSERT_EQ(t.states.cols(), dim);
    for (Eigen::Index s = 0; s < lengths[e]; ++s, ++row) {
      for (Eigen::Index c = 0; c < dim; ++c)
        EXPECT_EQ(t.states(s, c), static_cast<double>(row) + static_cast<double>(c) / 8.0);
      if (action_dim > 0) {
        for (Eigen::Index k = 0; k < action_dim; ++k)
          EXPECT_EQ(t.actions(s, k), -(2.0 * static_cast<double>(row) + static_cast<double>(k)));
        EXPECT_EQ(t.rewards(s), static_cast<double>(row) * 0.25);
      }
    }
  }
}

TEST(NumpyFiles, StableBaselinesExpertDatasets) {
  expect_expert(udil::load_demonstrations(numpy_file("expert_stored.npz")), {4, 2, 3}, 3, 2);
  const udil::Demonstrations compressed =
      udil::load_demonstrations(numpy_file("expert_compressed.npz"));
  EXPECT_EQ(compressed.source, numpy_file("expert_compressed.npz"));
  expect_expert(compressed, {5, 1, 6}, 4, 1);
  const udil::Demonstrations minimal = udil::load_demonstrations(numpy_file("expert_minimal.npz"));
  expect_expert(minimal, {3, 3}, 2, 0);
  EXPECT_EQ(minimal.trajectories[0].actions.size(), 0);
  udil::test::expect_error<udil::FileError>(
      [] { udil::load_demonstrations(numpy_file("expert_nan.npz")); },
      {"expert_nan.npz: obs row 5 (trajectory 1, step 1), column 1 is NaN"});
  // (E, T, d) states: arange(30).reshape(2, 5, 3) / 2.
  const udil::Demonstrations cube = udil::load_demonstrations(numpy_file("states_3d.npy"));
  ASSERT_EQ(cube.trajectories.size(), 2u);
  EXPECT_EQ(cube.trajectories[1].states(4, 2), 29 / 2.0);
  EXPECT_EQ(cube.trajectories[1].states(0, 0), 15 / 2.0);
}

TEST(NumpyInterop, WriteFilesForNumpy) {
  udil::test::TempDir scratch;
  const char* out = std::getenv("UDIL_NUMPY_OUT");
  const auto file = [&](const std::string& name) {
    return out && *out ? std::string(out) + "/" + name : scratch.file(name);
  };
  std::vector<std::pair<std::string, NpyArray>> written;
  const auto put = [&](const std::string& name, const NpyArray& a,
                       udil::ByteOrder order = udil::ByteOrder::little) {
    udil::write_npy(file(name), a, order);
    written.emplace_back(name, a);
  };
  put("udil_f8.npy", NpyArray::from_eigen(grid(3, 4)));
  put("udil_f8_big.npy", NpyArray::from_eigen(grid(3, 4)), udil::ByteOrder::big);
  put("udil_f4.npy", NpyArray::from_eigen(grid(2, 5).cast<float>()));
  put("udil_i8.npy",
      NpyArray::from_eigen(Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>::LinSpaced(6, -3, 2)));
  Eigen::Matrix<bool, Eigen::Dynamic, 1> flags(4);
  flags << true, false, false, true;
  put("udil_b1.npy", NpyArray::from_eigen(flags));
  NpyArray fortran;  // column-major bytes of grid(3, 4), as Eigen stores it
  const Eigen::MatrixXd g = grid(3, 4);
  fortran.shape = {3, 4};
  fortran.fortran_order = true;
  fortran.data.resize(12 * sizeof(double));
  std::memcpy(fortran.data.data(), g.data(), fortran.data.size());
  put("udil_f8_fortran.npy", fortran);
  for (const auto& [name, a] : written) EXPECT_EQ(udil::read_npy(file(name)), a) << name;

  // The expert dataset of numpy_files.py's expert([4, 2, 3], 3, 2), built trajectory by trajectory.
  udil::Demonstrations demos;
  Eigen::Index row = 0;
  for (const Eigen::Index length : {4, 2, 3}) {
    udil::Trajectory t;
    t.states.resize(length, 3);
    t.actions.resize(length, 2);
    t.rewards.resize(length);
    for (Eigen::Index s = 0; s < length; ++s, ++row) {
      for (Eigen::Index c = 0; c < 3; ++c)
        t.states(s, c) = static_cast<double>(row) + static_cast<double>(c) / 8.0;
      for (Eigen::Index k = 0; k < 2; ++k)
        t.actions(s, k) = -(2.0 * static_cast<double>(row) + static_cast<double>(k));
      t.rewards(s) = static_cast<double>(row) * 0.25;
    }
    demos.trajectories.push_back(t);
  }
  udil::save_demonstrations(file("udil_expert_stored.npz"), demos, false);
  udil::save_demonstrations(file("udil_expert_compressed.npz"), demos, true);
  expect_expert(udil::load_demonstrations(file("udil_expert_stored.npz")), {4, 2, 3}, 3, 2);
  expect_expert(udil::load_demonstrations(file("udil_expert_compressed.npz")), {4, 2, 3}, 3, 2);

  // A checkpoint and an Mlp's parameter file (numpy_files.py checks both, and the shipped experts).
  udil::Checkpoint checkpoint;
  checkpoint.put("f4", grid(2, 5).cast<float>());
  checkpoint.put_integers("steps", {3, 1u << 20});
  checkpoint.save(file("udil_checkpoint.ckpt"));
  EXPECT_EQ(udil::Checkpoint::load(file("udil_checkpoint.ckpt")).matrix<float>("f4"),
            grid(2, 5).cast<float>());
  Eigen::VectorXd flat = Eigen::VectorXd::LinSpaced(6, 0.0, 5.0);
  udil::nn::save_parameters<double>(file("udil_parameters.ckpt"), {2, 3}, flat);
  udil::Rng rng(0);
  udil::nn::Mlp<double> mlp({.sizes = {2, 3, 1}}, rng);
  mlp.parameters() = Eigen::VectorXd::LinSpaced(13, 0.0, 12.0);  // weights by column, then bias
  udil::nn::save_parameters(file("udil_mlp.ckpt"), mlp);

  // Two trajectories with T-1 actions: numpy sees NaN where the last state has no action.
  udil::Demonstrations short_actions;
  short_actions.trajectories.push_back(
      {Eigen::MatrixXd::Zero(3, 1), Eigen::Vector2d(1, 2), Eigen::Vector2d(0.5, 1.5)});
  short_actions.trajectories.push_back({Eigen::MatrixXd::Ones(2, 1),
                                        Eigen::VectorXd::Constant(1, 3),
                                        Eigen::VectorXd::Constant(1, 2.5)});
  udil::save_demonstrations(file("udil_expert_short_actions.npz"), short_actions);
  const udil::Demonstrations back =
      udil::load_demonstrations(file("udil_expert_short_actions.npz"));
  ASSERT_EQ(back.trajectories.size(), 2u);
  EXPECT_EQ(back.trajectories[0].actions, short_actions.trajectories[0].actions);
  EXPECT_EQ(back.trajectories[1].rewards, short_actions.trajectories[1].rewards);

  udil::Demonstrations cube;
  for (int e = 0; e < 2; ++e) {
    Eigen::MatrixXd s(5, 3);
    for (int i = 0; i < 5; ++i)
      for (int c = 0; c < 3; ++c) s(i, c) = (15 * e + 3 * i + c) / 2.0;
    cube.trajectories.push_back({s, {}, {}});
  }
  udil::save_demonstrations(file("udil_states_3d.npy"), cube);
  EXPECT_EQ(udil::read_npy(file("udil_states_3d.npy")).shape,
            (std::vector<std::uint64_t>{2, 5, 3}));
}

}  // namespace
