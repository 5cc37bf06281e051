#pragma once

// Private to the core's .cc files: reading JSON with messages that name the file and the key.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace roomslam::json_util {

using Json = nlohmann::json;

// One value of a parsed JSON document together with the file it came from and its key path
// ("walls[2].height"), so that every error can name both. Errors throw InputError.
class JsonNode {
 public:
  // Parses `text`; `file` labels messages. A syntax error names the line and column.
  static JsonNode Parse(const std::string& text, const std::string& file);
  // The file must be a regular file of at most `max_bytes` (core/common/input_file.h).
  static JsonNode ParseFile(const std::filesystem::path& path, std::uint64_t max_bytes);

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  const Json& raw() const { return *value_; }

  bool IsObject() const { return value_->is_object(); }
  bool IsArray() const { return value_->is_array(); }
  bool Has(std::string_view key) const;
  // The member `key`, which must exist.
  JsonNode operator[](std::string_view key) const;
  std::optional<JsonNode> Find(std::string_view key) const;
  // Array access.
  std::size_t size() const;
  JsonNode at(std::size_t index) const;

  double Number() const;  // a finite number
  double NumberIn(double min, double max) const;
  double PositiveNumber() const;
  double NonNegativeNumber() const;
  int Integer() const;
  bool Bool() const;
  std::string String() const;
  // A position in metres [x, y], each within kMaxPositionM (100 km).
  Eigen::Vector2d Vector2() const;
  Eigen::Vector3d Vector3() const;

  double NumberOr(std::string_view key, double fallback) const;
  bool BoolOr(std::string_view key, bool fallback) const;

  // Fails on the first member whose name is not in `known` (for configuration files, where a
  // misspelt key must not pass silently).
  void RejectUnknownKeys(std::initializer_list<std::string_view> known) const;

  [[noreturn]] void Fail(const std::string& message) const;

 private:
  JsonNode(std::shared_ptr<const Json> root, const Json* value,
           std::shared_ptr<const std::string> file, std::string path);
  std::string ChildPath(std::string_view key) const;
  void Expect(bool condition, const char* what) const;

  std::shared_ptr<const Json> root_;  // keeps the document alive
  const Json* value_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

}  // namespace roomslam::json_util
