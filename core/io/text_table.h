#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace roomslam {

// One data line of a whitespace-separated text file (TUM's rgb.txt, groundtruth.txt, ...):
// its 1-based line number and its fields. Comment lines (#) and blank lines are skipped.
struct TextRow {
  int line = 0;
  std::vector<std::string> fields;
};

// Reads every data row of `path`; a missing file throws InputError.
std::vector<TextRow> ReadTextTable(const std::filesystem::path& path);

// Strict conversions of one field; a malformed, NaN or infinite value throws InputError naming
// `file`, the row's line and `what` (for example "timestamp").
double ParseFiniteDouble(const std::string& file, const TextRow& row, std::size_t field,
                         std::string_view what);
void ExpectFieldCount(const std::string& file, const TextRow& row, std::size_t count,
                      std::string_view layout);

}  // namespace roomslam
