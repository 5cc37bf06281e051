#pragma once

// Flags that several commands share, each checked as the command line is parsed: a bad value is
// CLI11's error (exit 2, the flag named) before the command does any work.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>

#include "core/common/enum_table.h"
#include "core/common/error.h"

namespace roomslam::app {

// A flag parsed by a core function that throws InputError: CLI11 reports the error as its own.
template <typename Assign>
std::function<void(const std::string&)> Validated(const std::string& flag, Assign assign) {
  return [flag, assign](const std::string& text) {
    try {
      assign(text);
    } catch (const InputError& e) {
      // CLI11 names the flag itself: "--topics: 'rgb' is not role=/topic", not "--topics: --topics: ...".
      const std::string message = e.what(), prefix = flag + ": ";
      throw CLI::ValidationError(flag, message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message);
    }
  };
}

// A flag whose value is one of an EnumTable's names; `what` names the kind in the error.
template <typename Enum, std::size_t N>
void AddEnumFlag(CLI::App* command, const std::string& flag, const EnumTable<Enum, N>& table, Enum* target,
                 const std::string& what, const std::string& description) {
  command
      ->add_option_function<std::string>(
          flag,
          [flag, &table, target, what](const std::string& name) {
            const auto value = table.Parse(name);
            if (!value) {
              throw CLI::ValidationError(flag, "unknown " + what + " '" + name + "' (known: " + table.List() + ")");
            }
            *target = *value;
          },
          description)
      ->default_str(std::string(table.Name(*target)));
}

// --seed: a whole number from 0 to 2^64 - 1, written in decimal digits only (no sign: "-1" would
// otherwise wrap round to the largest seed).
void AddSeedFlag(CLI::App* command, std::uint64_t* seed, const std::string& description);

// --camera: a camera preset's name (fr1, fr2, fr3, ros), checked whether or not the sequence turns
// out to need it.
void AddCameraPresetFlag(CLI::App* command, std::string* preset, const std::string& description);

}  // namespace roomslam::app
