// Demonstrations files: Stable-Baselines keys, trajectory splitting, round trips through .npz and
// .npy, atomic saving, validation rules and the messages of every rejected file.

#include <udil/io/demonstrations.hpp>

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

using udil::Demonstrations;
using udil::FileError;
using udil::InvalidArgument;
using udil::NpyArray;
using udil::NpzArchive;
using udil::Trajectory;
using udil::test::expect_error;
using udil::test::TempDir;

// Trajectories of `lengths` states (dimension 3); with actions of dimension 2 and rewards, one per
// state, or one fewer when `short_actions`.
Demonstrations make_demos(std::vector<Eigen::Index> lengths, bool actions,
                          bool short_actions = false) {
  Demonstrations d;
  d.source = "made in memory";
  double v = 0.0;
  for (const Eigen::Index t : lengths) {
    Trajectory traj;
    traj.states.resize(t, 3);
    for (Eigen::Index i = 0; i < traj.states.size(); ++i) traj.states.data()[i] = v += 0.5;
    if (actions) {
      const Eigen::Index a = short_actions ? t - 1 : t;
      traj.actions = Eigen::MatrixXd::Constant(a, 2, v);
      traj.rewards = Eigen::VectorXd::LinSpaced(a, -v, v);
    }
    d.trajectories.push_back(traj);
  }
  return d;
}

void expect_same(const Demonstrations& a, const Demonstrations& b) {
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    EXPECT_EQ(a.trajectories[i].states, b.trajectories[i].states) << "trajectory " << i;
    EXPECT_EQ(a.trajectories[i].actions, b.trajectories[i].actions) << "trajectory " << i;
    EXPECT_EQ(a.trajectories[i].rewards, b.trajectories[i].rewards) << "trajectory " << i;
  }
}

TEST(Demonstrations, NpzRoundTripsWithAndWithoutActions) {
  TempDir dir;
  for (const bool compress : {true, false})
    for (const auto& demos : {make_demos({4, 1, 6}, false), make_demos({4, 1, 6}, true),
                              make_demos({3, 1, 5}, true, true)}) {
      const std::string path = dir.file("d.npz");
      udil::save_demonstrations(path, demos, compress);
      const Demonstrations back = udil::load_demonstrations(path);
      EXPECT_EQ(back.source, path);
      expect_same(demos, back);
    }
}

TEST(Demonstrations, SavedFileHasStableBaselinesKeys) {
  TempDir dir;
  const std::string path = dir.file("expert.npz");
  udil::save_demonstrations(path, make_demos({3, 2}, true, true));
  const NpzArchive z = udil::read_npz(path);
  std::vector<std::string> keys;
  for (const auto& [k, v] : z) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"actions", "episode_returns", "episode_starts", "obs",
                                            "rewards"}));
  EXPECT_EQ(z.at("obs").shape, (std::vector<std::uint64_t>{5, 3}));
  EXPECT_EQ(z.at("obs").type, udil::NpyType::float64);
  EXPECT_EQ(z.at("episode_starts").type, udil::NpyType::boolean);
  EXPECT_EQ(z.at("episode_starts").data, (std::vector<unsigned char>{1, 0, 0, 1, 0}));
  EXPECT_EQ(z.at("actions").shape, (std::vector<std::uint64_t>{5, 2}));
  // The last state of each trajectory has no action: NaN action row and NaN reward.
  const Eigen::VectorXd rewards = z.at("rewards").to_vector();
  EXPECT_TRUE(std::isnan(rewards(2)) && std::isnan(rewards(4)));
  EXPECT_FALSE(std::isnan(rewards(0)));
  const Eigen::VectorXd returns = z.at("episode_returns").to_vector();
  ASSERT_EQ(returns.size(), 2);
  EXPECT_EQ(returns(0), rewards(0) + rewards(1));
  EXPECT_EQ(returns(1), rewards(3));
}

TEST(Demonstrations, SplitsAtEpisodeStartsAndConvertsTypes) {
  NpzArchive z;
  Eigen::MatrixXf obs(5, 2);
  obs << 0, 1, 2, 3, 4, 5, 6, 7, 8, 9;
  z["obs"] = NpyArray::from_eigen(obs);
  Eigen::Matrix<bool, Eigen::Dynamic, 1> starts(5);
  starts << false, false, true, false, true;  // row 0 always starts a trajectory
  z["episode_starts"] = NpyArray::from_eigen(starts);
  z["actions"] =
      NpyArray::from_eigen(Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>::LinSpaced(5, 0, 4));
  z["extra"] = NpyArray::from_eigen(Eigen::VectorXd::Zero(1));  // unknown keys are ignored
  const Demonstrations d = udil::demonstrations_from_npz(z, "x.npz");
  ASSERT_EQ(d.trajectories.size(), 3u);
  EXPECT_EQ(d.trajectories[0].states.rows(), 2);
  EXPECT_EQ(d.trajectories[2].states.rows(), 1);
  EXPECT_EQ(d.trajectories[1].states(1, 1), 7.0);
  EXPECT_EQ(d.trajectories[1].actions(0, 0), 2.0);
  EXPECT_EQ(d.trajectories[2].actions.cols(), 1);
  EXPECT_EQ(d.trajectories[2].rewards.size(), 0);
}

TEST(Demonstrations, NpyHoldsStatesOnly) {
  TempDir dir;
  for (const auto& demos : {make_demos({7}, false), make_demos({4, 4, 4}, false)}) {
    udil::save_demonstrations(dir.file("s.npy"), demos);
    const NpyArray raw = udil::read_npy(dir.file("s.npy"));
    EXPECT_EQ(raw.shape.size(), demos.trajectories.size() == 1 ? 2u : 3u);
    expect_same(demos, udil::load_demonstrations(dir.file("s.npy")));
  }
  expect_error<InvalidArgument>(
      [&] {
        udil::save_demonstrations(dir.file("u.npy"), make_demos({4, 5}, false));
      },
      {"u.npy", "trajectories of one length", "trajectory 1 has 5 states"});
  expect_error<InvalidArgument>(
      [&] { udil::save_demonstrations(dir.file("a.NPY"), make_demos({4}, true)); },
      {"holds states only"});
  // A 1-D array is one trajectory of a one-dimensional state.
  udil::write_npy(dir.file("v.npy"), NpyArray::from_eigen(Eigen::VectorXf::LinSpaced(4, 0, 3)));
  const Demonstrations v = udil::load_demonstrations(dir.file("v.npy"));
  ASSERT_EQ(v.trajectories.size(), 1u);
  EXPECT_EQ(v.trajectories[0].states.rows(), 4);
  EXPECT_EQ(v.trajectories[0].states.cols(), 1);
}

TEST(Demonstrations, SavingIsAtomic) {
  TempDir dir;
  const std::string path = dir.file("keep.npz");
  const Demonstrations good = make_demos({3, 3}, true);
  udil::save_demonstrations(path, good);
  Demonstrations bad = make_demos({2, 2}, false);
  bad.trajectories[1].states(1, 2) = std::numeric_limits<double>::quiet_NaN();
  expect_error<InvalidArgument>([&] { udil::save_demonstrations(path, bad); },
                                {"made in memory: trajectory 1, step 1: state dimension 2 is NaN"});
  expect_same(good, udil::load_demonstrations(path));
  // Saving over a directory fails at the rename; the temporary file is removed.
  std::filesystem::create_directory(dir.file("sub.npz"));
  expect_error<FileError>([&] { udil::save_demonstrations(dir.file("sub.npz"), good); },
                          {"sub.npz", "cannot replace"});
  // Replacing works, and nothing but the two names is left in the folder.
  udil::save_demonstrations(path, make_demos({5}, false));
  EXPECT_EQ(udil::load_demonstrations(path).trajectories.size(), 1u);
  auto entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"keep.npz", "sub.npz"}));
}

TEST(Demonstrations, ValidationNamesSourceTrajectoryAndStep) {
  const auto problem = [](const Demonstrations& d) {
    return [d] { udil::validate_demonstrations(d); };
  };
  EXPECT_NO_THROW(udil::validate_demonstrations(make_demos({2, 3}, true)));
  EXPECT_NO_THROW(udil::validate_demonstrations(make_demos({2, 3}, true, true)));
  expect_error<InvalidArgument>(problem(Demonstrations{}), {"demonstrations: no trajectories"});
  auto d = make_demos({2, 3}, false);
  d.trajectories[1].states.resize(0, 3);
  expect_error<InvalidArgument>(problem(d), {"made in memory: trajectory 1 has no states"});
  d = make_demos({2, 3}, false);
  d.trajectories[1].states = Eigen::MatrixXd::Zero(3, 4);
  expect_error<InvalidArgument>(problem(d),
                                {"trajectory 1 has state dimension 4, trajectory 0 has 3"});
  d = make_demos({2, 3}, false);
  d.trajectories[0].states(1, 0) = std::numeric_limits<double>::infinity();
  expect_error<InvalidArgument>(problem(d),
                                {"trajectory 0, step 1: state dimension 0 is infinite"});
  d = make_demos({2, 3}, true);
  d.trajectories[1].actions = Eigen::MatrixXd::Zero(1, 2);
  expect_error<InvalidArgument>(problem(d), {"trajectory 1 has 1 action rows for 3 states"});
  d = make_demos({2, 3}, true);
  d.trajectories[0].actions = Eigen::MatrixXd();
  d.trajectories[0].rewards = Eigen::VectorXd();
  expect_error<InvalidArgument>(problem(d), {"trajectory 0 has action dimension 0, expected 2"});
  d = make_demos({2, 3}, true);
  d.trajectories[1].rewards = Eigen::VectorXd::Zero(2);
  expect_error<InvalidArgument>(problem(d),
                                {"trajectory 1 has 2 rewards for 3 states and 3 actions"});
  d = make_demos({2, 3}, true);
  d.trajectories[1].actions(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_error<InvalidArgument>(problem(d), {"trajectory 1, step 2: action dimension 1 is NaN"});
  d = make_demos({2, 3}, true);
  d.trajectories[0].rewards(0) = -std::numeric_limits<double>::infinity();
  expect_error<InvalidArgument>(problem(d), {"trajectory 0, step 0: reward is infinite"});
}

// The arrays of a valid two-trajectory dataset, to be broken one way at a time.
NpzArchive valid_arrays() { return udil::demonstrations_to_npz(make_demos({3, 2}, true)); }

void expect_file_error(const NpzArchive& z, std::initializer_list<std::string> parts) {
  TempDir dir;
  udil::write_npz(dir.file("bad.npz"), z);
  std::vector<std::string> with_path{dir.file("bad.npz") + ": "};
  with_path.insert(with_path.end(), parts.begin(), parts.end());
  try {
    udil::load_demonstrations(dir.file("bad.npz"));
    ADD_FAILURE() << "loaded a bad file; expected: " << *parts.begin();
  } catch (const FileError& e) {
    for (const auto& p : with_path)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), dir.file("bad.npz"));
  }
}

TEST(Demonstrations, RejectedFilesNameTheFileAndTheProblem) {
  auto z = valid_arrays();
  z.erase("obs");
  expect_file_error(
      z, {"no 'obs' array (keys present: actions, episode_returns, episode_starts, rewards)"});
  z = valid_arrays();
  z["obs"] = NpyArray::from_eigen(Eigen::MatrixXi::Zero(5, 3));
  expect_file_error(z, {"obs has dtype 'i4'; expected float32"});
  z = valid_arrays();
  z.erase("episode_starts");
  expect_file_error(z, {"no 'episode_starts' array"});
  z = valid_arrays();
  z["episode_starts"] = NpyArray::from_eigen(Eigen::VectorXd::Zero(5));
  expect_file_error(z, {"episode_starts has dtype 'f8'; expected bool"});
  z = valid_arrays();
  z["episode_starts"] =
      NpyArray::from_eigen(Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(4, false));
  expect_file_error(z, {"episode_starts has shape (4,), obs has 5 rows"});
  z = valid_arrays();
  z["actions"] = NpyArray::from_eigen(Eigen::MatrixXd::Zero(6, 2));
  expect_file_error(z, {"actions has shape (6, 2), obs has 5 rows"});
  z = valid_arrays();
  z["rewards"] = NpyArray::from_eigen(Eigen::MatrixXd::Zero(5, 2));
  expect_file_error(z, {"rewards has shape (5, 2)"});
  z = valid_arrays();
  z["episode_returns"] = NpyArray::from_eigen(Eigen::VectorXd::Zero(3));
  expect_file_error(z, {"episode_returns has shape (3,) but episode_starts marks 2 trajectories"});
  z = valid_arrays();
  z["obs"] = NpyArray::from_eigen(Eigen::MatrixXd::Zero(0, 3));
  expect_file_error(z, {"obs has no rows"});
  z = valid_arrays();
  Eigen::MatrixXd obs = z["obs"].to_matrix();
  obs(4, 2) = -std::numeric_limits<double>::infinity();
  z["obs"] = NpyArray::from_eigen(obs);
  expect_file_error(z, {"obs row 4 (trajectory 1, step 1), column 2 is infinite"});
  z = valid_arrays();
  Eigen::VectorXd rewards = z["rewards"].to_vector();
  rewards(1) = std::numeric_limits<double>::quiet_NaN();
  z["rewards"] = NpyArray::from_eigen(rewards);
  expect_file_error(z, {"trajectory 0, step 1: reward is NaN"});
}

TEST(Demonstrations, UnreadableFilesNameTheFile) {
  TempDir dir;
  expect_error<FileError>([&] { udil::load_demonstrations(dir.file("missing.npz")); },
                          {"missing.npz: cannot open for reading"});
  udil::test::write_bytes(dir.file("empty.npz"), {});
  expect_error<FileError>([&] { udil::load_demonstrations(dir.file("empty.npz")); },
                          {"empty.npz: the file is empty"});
  udil::test::write_bytes(dir.file("text.npz"), {'h', 'e', 'l', 'l', 'o'});
  expect_error<FileError>([&] { udil::load_demonstrations(dir.file("text.npz")); },
                          {"text.npz: bad magic: neither an .npz (zip) nor an .npy file"});
  udil::write_npy(dir.file("i.npy"), NpyArray::from_eigen(Eigen::MatrixXi::Zero(2, 2)));
  expect_error<FileError>([&] { udil::load_demonstrations(dir.file("i.npy")); },
                          {"i.npy: the array has dtype 'i4'"});
  NpyArray cube = NpyArray::from_eigen(Eigen::VectorXd::Zero(0));
  cube.shape = {1000000, 0, 3};
  udil::write_npy(dir.file("c.npy"), cube);
  expect_error<FileError>([&] { udil::load_demonstrations(dir.file("c.npy")); },
                          {"c.npy: the array has shape (1000000, 0, 3): no states"});
}

}  // namespace
