#pragma once
/// @file
/// Continuing a stopped run from its checkpoint, for the example programs: the load-or-start step
/// of the learners and of `run_agent` runs (the run log keeps its rows up to the checkpoint, see
/// `udil::RunLog`). A continued run writes what the uninterrupted run would have, byte for byte.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
#include <udil/io/settings_record.hpp>
#include <udil/rl/off_policy.hpp>
#include <udil/rl/replay_buffer.hpp>
#include <udil/rl/run_observer.hpp>
#include <udil/rl/run_schedule.hpp>

namespace udil::examples {

/// How a program's `--allow-changed-settings` maps onto the loaders' choice.
inline ChangedSettings settings_policy(bool allow_changed_settings) {
  return allow_changed_settings ? ChangedSettings::allow : ChangedSettings::refuse;
}

/// Calls `load`; a refusal over changed settings is rethrown with the option that allows them.
template <class Load>
auto with_settings_hint(Load load) {
  try {
    return load();
  } catch (const ChangedSettingsError& e) {
    throw InvalidArgument(std::string(e.what()) + " (--allow-changed-settings)");
  }
}

/// Says on stdout that the run continues from `path` at `env_steps`, and lists what changed.
inline void report_resume(const std::string& path, std::uint64_t env_steps,
                          const std::vector<std::string>& changes) {
  std::printf("resumed from %s at %llu env steps\n", path.c_str(),
              static_cast<unsigned long long>(env_steps));
  for (const std::string& change : changes) std::printf("  changed setting %s\n", change.c_str());
}

/// Loads `learner`'s checkpoint (a DacLearner or GwilLearner) from `path` if that file exists and
/// says so on stdout; returns the env steps it holds, or nothing for a new run. A checkpoint
/// written under other training settings is refused (`InvalidArgument` listing them and naming the
/// option that allows them) unless `allow_changed_settings`, when the changes are listed on stdout
/// and the run continues.
template <class Learner>
std::optional<std::uint64_t> resume_from_checkpoint(Learner& learner, const std::string& path,
                                                    bool allow_changed_settings) {
  if (path.empty() || !std::filesystem::exists(path)) return std::nullopt;
  const std::vector<std::string> changes = with_settings_hint(
      [&] { return learner.load_checkpoint(path, settings_policy(allow_changed_settings)); });
  report_resume(path, learner.env_steps(), changes);
  return learner.env_steps();
}

/// Makes a `run_agent` run of `agent` for `steps` env steps in all checkpointed: `schedule` and
/// `observer` save the run to `path` every `interval` env steps (at episode ends), and if `path`
/// exists the agent, buffer and generator are first restored from it (other settings refused or,
/// with `allow_changed_settings`, listed, as by `resume_from_checkpoint`). Returns the env steps
/// the checkpoint held (`run_agent`'s `steps_done`), or nothing for a new run; nothing changes
/// when `path` is empty. Throws `InvalidArgument` if the checkpoint is beyond `steps`.
template <OffPolicyAgent Agent>
std::optional<std::uint64_t> checkpoint_agent_run(const std::string& path, std::uint64_t interval,
                                                  std::uint64_t steps, Agent& agent,
                                                  ReplayBuffer<typename Agent::ScalarType>& buffer,
                                                  Rng& rng, RunSchedule& schedule,
                                                  RunObserver& observer,
                                                  bool allow_changed_settings) {
  if (path.empty()) return std::nullopt;
  schedule.checkpoint_interval = interval;
  observer.on_checkpoint = [path, a = &agent, b = &buffer, r = &rng](std::uint64_t t) {
    save_run_checkpoint(path, *a, *b, *r, t);
  };
  if (!std::filesystem::exists(path)) return std::nullopt;
  const RunResume resume = with_settings_hint([&] {
    return load_run_checkpoint(path, agent, buffer, rng, settings_policy(allow_changed_settings));
  });
  if (resume.env_steps > steps)
    throw InvalidArgument(path + " holds " + std::to_string(resume.env_steps) +
                          " env steps, more than the " + std::to_string(steps) + " of this run");
  report_resume(path, resume.env_steps, resume.changed_settings);
  return resume.env_steps;
}

}  // namespace udil::examples
