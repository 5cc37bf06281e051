#include "core/io/json_util.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/io/text_table.h"

namespace roomslam::json_util {

JsonNode::JsonNode(std::shared_ptr<const Json> root, const Json* value,
                   std::shared_ptr<const std::string> file, std::string path)
    : root_(std::move(root)), value_(value), file_(std::move(file)), path_(std::move(path)) {}

namespace {

// The 1-based line of the first occurrence of `token` in `text`, or 0.
int LineOf(const std::string& text, const std::string& token) {
  const auto at = token.empty() ? std::string::npos : text.find(token);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string WithoutPrefix(const std::string& message) {
  const auto end = message.find("] ");
  return message.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? message.substr(end + 2)
                                                                                : message;
}

}  // namespace

JsonNode JsonNode::Parse(const std::string& text, const std::string& file) {
  auto root = std::make_shared<Json>();
  try {
    *root = Json::parse(text);
  } catch (const Json::parse_error& error) {
    // "parse error at line 3, column 7: syntax error while parsing value - ..."
    throw InputError(file, 0, "not valid JSON: " + WithoutPrefix(error.what()));
  } catch (const Json::out_of_range& error) {
    // A number too large for a double: "number overflow parsing '1e999'".
    const std::string message = WithoutPrefix(error.what());
    const auto open = message.find('\''), close = message.rfind('\'');
    const std::string token =
        open != std::string::npos && close > open ? message.substr(open + 1, close - open - 1) : "";
    throw InputError(file, LineOf(text, token), "a number out of range: " + message);
  } catch (const Json::exception& error) {
    throw InputError(file, 0, "not valid JSON: " + WithoutPrefix(error.what()));
  }
  const Json* value = root.get();
  return JsonNode(std::move(root), value, std::make_shared<const std::string>(file), "");
}

JsonNode JsonNode::ParseFile(const std::filesystem::path& path, std::uint64_t max_bytes) {
  return Parse(ReadInputFile(path, max_bytes), path.string());
}

std::string JsonNode::ChildPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void JsonNode::Fail(const std::string& message) const {
  if (path_.empty()) throw InputError(*file_, 0, message);
  throw InputError::AtKey(*file_, path_, message);
}

void JsonNode::Expect(bool condition, const char* what) const {
  if (!condition) Fail(std::string("expected ") + what);
}

bool JsonNode::Has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::operator[](std::string_view key) const {
  Expect(value_->is_object(), "an object");
  const auto it = value_->find(key);
  if (it == value_->end()) {
    if (path_.empty()) throw InputError::AtKey(*file_, std::string(key), "missing");
    throw InputError::AtKey(*file_, ChildPath(key), "missing");
  }
  return JsonNode(root_, &*it, file_, ChildPath(key));
}

std::optional<JsonNode> JsonNode::Find(std::string_view key) const {
  if (!Has(key)) return std::nullopt;
  return (*this)[key];
}

std::size_t JsonNode::size() const {
  Expect(value_->is_array(), "an array");
  return value_->size();
}

JsonNode JsonNode::at(std::size_t index) const {
  Expect(value_->is_array(), "an array");
  Expect(index < value_->size(), "more array elements");
  return JsonNode(root_, &(*value_)[index], file_, path_ + "[" + std::to_string(index) + "]");
}

double JsonNode::Number() const {
  Expect(value_->is_number(), "a number");
  const double value = value_->get<double>();
  Expect(std::isfinite(value), "a finite number");
  return value;
}

double JsonNode::NumberIn(double min, double max) const {
  const double value = Number();
  if (value < min || value > max) {
    Fail("expected a number in [" + Json(min).dump() + ", " + Json(max).dump() + "], got " + Json(value).dump());
  }
  return value;
}

double JsonNode::PositiveNumber() const {
  const double value = Number();
  Expect(value > 0.0, "a positive number");
  return value;
}

double JsonNode::NonNegativeNumber() const {
  const double value = Number();
  Expect(value >= 0.0, "a number >= 0");
  return value;
}

int JsonNode::Integer() const {
  Expect(value_->is_number_integer(), "an integer");
  const auto value = value_->get<long long>();
  Expect(value >= -2147483647LL && value <= 2147483647LL, "an integer in the int range");
  return static_cast<int>(value);
}

bool JsonNode::Bool() const {
  Expect(value_->is_boolean(), "true or false");
  return value_->get<bool>();
}

std::string JsonNode::String() const {
  Expect(value_->is_string(), "a string");
  return value_->get<std::string>();
}

Eigen::Vector2d JsonNode::Vector2() const {
  Expect(value_->is_array() && value_->size() == 2, "an array of 2 numbers");
  return {at(0).NumberIn(-kMaxPositionM, kMaxPositionM), at(1).NumberIn(-kMaxPositionM, kMaxPositionM)};
}

Eigen::Vector3d JsonNode::Vector3() const {
  Expect(value_->is_array() && value_->size() == 3, "an array of 3 numbers");
  return {at(0).Number(), at(1).Number(), at(2).Number()};
}

double JsonNode::NumberOr(std::string_view key, double fallback) const {
  const auto child = Find(key);
  return child ? child->Number() : fallback;
}

bool JsonNode::BoolOr(std::string_view key, bool fallback) const {
  const auto child = Find(key);
  return child ? child->Bool() : fallback;
}

void JsonNode::RejectUnknownKeys(std::initializer_list<std::string_view> known) const {
  Expect(value_->is_object(), "an object");
  for (const auto& [name, unused] : value_->items()) {
    bool found = false;
    for (const std::string_view k : known) found = found || (k == name);
    if (!found) throw InputError::AtKey(*file_, ChildPath(name), "unknown key");
  }
}

}  // namespace roomslam::json_util
