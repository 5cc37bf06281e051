#pragma once

// What every fuzz target shares: the input written to a file of the name a parser expects (they
// read paths, as the program does), and the rule that bad input may only ever be an InputError.
// Any other exception escapes and libFuzzer reports it as a crash, as it does for what the
// sanitizers find.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/error.h"

namespace roomslam::fuzz {

// A folder of this process's own (in memory, /dev/shm, where there is one), removed at exit.
inline const std::filesystem::path& Scratch() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    std::string pattern = (base / "roomslam-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    std::atexit([] { std::error_code ignored; std::filesystem::remove_all(Scratch(), ignored); });
    return std::filesystem::path(pattern);
  }();
  return folder;
}

inline std::filesystem::path WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = Scratch() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs `parse` and accepts an InputError as the answer to bad input.
template <typename Parse>
void Expect(Parse parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
}

}  // namespace roomslam::fuzz
