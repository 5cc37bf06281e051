#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roomslam {

// What a number read from an input file may be. A position beyond kMaxPositionM (100 km) is
// no indoor map; a timestamp beyond kMaxTimestampS is no clock (Unix time in seconds is 1.7e9).
inline constexpr double kMaxPositionM = 1e5;
inline constexpr double kMaxTimestampS = 1e11;
// An angle in radians (a heading, a wall's direction, a mounting) beyond this was never measured.
inline constexpr double kMaxAngleRad = 1e3;
// The longest line a text input may have (TUM's lines are well under 200 characters).
inline constexpr std::size_t kMaxLineLength = 4096;

// One data line of a whitespace-separated text file (TUM's rgb.txt, groundtruth.txt, ...):
// its 1-based line number and its fields. Comment lines (#) and blank lines are skipped.
struct TextRow {
  int line = 0;
  std::vector<std::string> fields;
};

// Reads every data row of `path`, in order; a missing file, one that is not a regular file or
// holds more than kMaxTextFileBytes, a line longer than kMaxLineLength or a NUL byte throws
// InputError. A UTF-8 byte order mark at the start is skipped.
void ForEachTextRow(const std::filesystem::path& path, const std::function<void(const TextRow&)>& visit);
std::vector<TextRow> ReadTextTable(const std::filesystem::path& path);
// The first data row, read as the others are; nothing for a file without one.
std::optional<TextRow> FirstTextRow(const std::filesystem::path& path);

// At most the first 80 characters of `text`, for messages that quote the input.
std::string QuoteStart(std::string_view text);

// Strict conversions of one field; a malformed, NaN or infinite value, or one outside
// [min, max], throws InputError naming `file`, the row's line and `what` (for example
// "timestamp").
double ParseFiniteDouble(const std::string& file, const TextRow& row, std::size_t field,
                         std::string_view what, double min, double max);
double ParseTimestamp(const std::string& file, const TextRow& row, std::size_t field);
double ParsePosition(const std::string& file, const TextRow& row, std::size_t field,
                     std::string_view what);
void ExpectFieldCount(const std::string& file, const TextRow& row, std::size_t count,
                      std::string_view layout);

}  // namespace roomslam
