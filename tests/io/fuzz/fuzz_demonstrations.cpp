// libFuzzer target for the demonstrations loader and the .npy/.npz parsers beneath it. Any input
// must either parse or throw udil::FileError; whatever parses must survive a write/read round
// trip unchanged. Anything else (a crash, a sanitizer report, another exception) is a bug.

#include <udil/io/demonstrations.hpp>
#include <udil/io/npy.hpp>
#include <udil/io/npz.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_demonstrations: %s\n", what);
    std::abort();
  }
}

void same(const udil::Demonstrations& a, const udil::Demonstrations& b) {
  require(a.trajectories.size() == b.trajectories.size(),
          "round trip changed the trajectory count");
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    const auto& x = a.trajectories[i];
    const auto& y = b.trajectories[i];
    require(x.states == y.states, "round trip changed states");
    require(x.actions.rows() == y.actions.rows() && x.actions.cols() == y.actions.cols() &&
                (x.actions.array() == y.actions.array() ||
                 (x.actions.array().isNaN() && y.actions.array().isNaN()))
                    .all(),
            "round trip changed actions");
    require(x.rewards.size() == y.rewards.size() &&
                (x.rewards.array() == y.rewards.array() ||
                 (x.rewards.array().isNaN() && y.rewards.array().isNaN()))
                    .all(),
            "round trip changed rewards");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const udil::detail::ByteView bytes(data, size);
  // The container layers on their own: parse, re-encode, parse again, compare.
  try {
    if (size >= 2 && data[0] == 'P' && data[1] == 'K') {
      const udil::NpzArchive arrays = udil::parse_npz(bytes, "fuzz.npz");
      for (const bool compress : {false, true})
        require(udil::parse_npz(udil::encode_npz(arrays, compress), "again.npz") == arrays,
                "npz round trip differs");
    } else {
      const udil::NpyArray array = udil::parse_npy(bytes, "fuzz.npy");
      for (const auto order : {udil::ByteOrder::little, udil::ByteOrder::big})
        require(udil::parse_npy(udil::encode_npy(array, order), "again.npy") == array,
                "npy round trip differs");
    }
  } catch (const udil::FileError&) {
  }
  // The demonstrations loader; what loads must save and load back the same (in memory).
  try {
    const udil::Demonstrations demos = udil::parse_demonstrations(bytes, "fuzz-input");
    const auto encoded = udil::encode_npz(udil::demonstrations_to_npz(demos), true);
    same(demos, udil::parse_demonstrations(encoded, "again.npz"));
  } catch (const udil::FileError&) {
  }
  return 0;
}
