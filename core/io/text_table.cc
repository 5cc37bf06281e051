#include "core/io/text_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/error.h"

namespace roomslam {

std::vector<TextRow> ReadTextTable(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path.string(), 0,
                     std::filesystem::exists(path) ? "cannot be read" : "no such file");
  }
  std::vector<TextRow> rows;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    TextRow row{number, {}};
    std::istringstream fields(line);
    for (std::string field; fields >> field;) row.fields.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  if (in.bad()) throw InputError(path.string(), number, "read error");
  return rows;
}

double ParseFiniteDouble(const std::string& file, const TextRow& row, std::size_t field,
                         std::string_view what) {
  const std::string& text = row.fields.at(field);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(file, row.line,
                     "expected a finite number for the " + std::string(what) + ", got '" + text +
                         "'");
  }
  return value;
}

void ExpectFieldCount(const std::string& file, const TextRow& row, std::size_t count,
                      std::string_view layout) {
  if (row.fields.size() != count) {
    throw InputError(file, row.line,
                     "expected " + std::to_string(count) + " fields '" + std::string(layout) +
                         "', got " + std::to_string(row.fields.size()));
  }
}

}  // namespace roomslam
