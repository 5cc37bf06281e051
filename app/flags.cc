#include "app/flags.h"

#include <charconv>

#include "core/io/sensor.h"

namespace roomslam::app {

void AddSeedFlag(CLI::App* command, std::uint64_t* seed, const std::string& description) {
  command
      ->add_option_function<std::string>(
          "--seed",
          [seed](const std::string& text) {
            std::uint64_t value = 0;
            const char* end = text.data() + text.size();
            const auto [ptr, error] = std::from_chars(text.data(), end, value);
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || ptr != end ||
                error != std::errc()) {
              throw CLI::ValidationError("--seed", "'" + text + "' is not a whole number from 0 to 18446744073709551615");
            }
            *seed = value;
          },
          description)
      ->default_str(std::to_string(*seed));
}

void AddCameraPresetFlag(CLI::App* command, std::string* preset, const std::string& description) {
  command->add_option_function<std::string>(
      "--camera",
      [preset](const std::string& name) {
        if (!CameraPreset(name)) {
          std::string known;
          for (const std::string& n : CameraPresetNames()) known += (known.empty() ? "" : ", ") + n;
          throw CLI::ValidationError("--camera", "unknown camera preset '" + name + "' (known: " + known + ")");
        }
        *preset = name;
      },
      description);
}

}  // namespace roomslam::app
