#include "core/io/text_table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/error.h"
#include "core/common/input_file.h"

namespace roomslam {
namespace {

std::string FormatBound(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// Lines of an input file, read through a buffer.
class LineReader {
 public:
  explicit LineReader(InputFile* file) : file_(file) {}

  // Reads one line of at most kMaxLineLength characters into `line` (without the newline); false
  // at the end of the input. A longer line throws, quoting its start, before it is all read.
  bool Next(int number, std::string* line) {
    line->clear();
    for (int c; (c = Get()) >= 0;) {
      if (c == '\n') return true;
      if (c == '\0') throw InputError(file_->path().string(), number, "holds a NUL byte: not a text file");
      if (line->size() == kMaxLineLength) {
        throw InputError(file_->path().string(), number,
                         "line longer than " + std::to_string(kMaxLineLength) + " characters: '" +
                             QuoteStart(*line) + "'");
      }
      line->push_back(static_cast<char>(c));
    }
    return !line->empty();
  }

 private:
  int Get() {
    if (at_ == end_) {
      end_ = file_->Read(buffer_, sizeof(buffer_));
      at_ = 0;
      if (end_ == 0) return -1;
    }
    return static_cast<unsigned char>(buffer_[at_++]);
  }

  InputFile* file_;
  char buffer_[65536];
  std::size_t at_ = 0, end_ = 0;
};

// The data rows in order, while `visit` returns true.
void VisitTextRows(const std::filesystem::path& path, const std::function<bool(const TextRow&)>& visit) {
  InputFile file(path, kMaxTextFileBytes);
  LineReader lines(&file);
  TextRow row;
  int number = 0;
  for (std::string line; lines.Next(number + 1, &line);) {
    ++number;
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a byte order mark
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    row.line = number;
    row.fields.clear();
    std::istringstream fields(line);
    for (std::string field; fields >> field;) row.fields.push_back(std::move(field));
    if (!visit(row)) return;
  }
}

}  // namespace

std::string QuoteStart(std::string_view text) {
  constexpr std::size_t kQuoted = 80;
  if (text.size() <= kQuoted) return std::string(text);
  return std::string(text.substr(0, kQuoted)) + "...";
}


void ForEachTextRow(const std::filesystem::path& path, const std::function<void(const TextRow&)>& visit) {
  VisitTextRows(path, [&](const TextRow& row) {
    visit(row);
    return true;
  });
}

std::optional<TextRow> FirstTextRow(const std::filesystem::path& path) {
  std::optional<TextRow> first;
  VisitTextRows(path, [&](const TextRow& row) {
    first = row;
    return false;
  });
  return first;
}

std::vector<TextRow> ReadTextTable(const std::filesystem::path& path) {
  std::vector<TextRow> rows;
  ForEachTextRow(path, [&](const TextRow& row) { rows.push_back(row); });
  return rows;
}

double ParseFiniteDouble(const std::string& file, const TextRow& row, std::size_t field,
                         std::string_view what, double min, double max) {
  const std::string& text = row.fields.at(field);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error == std::errc::result_out_of_range) {
    throw InputError(file, row.line,
                     "the " + std::string(what) + " '" + QuoteStart(text) + "' is out of range");
  }
  if (error != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(file, row.line,
                     "expected a finite number for the " + std::string(what) + ", got '" +
                         QuoteStart(text) + "'");
  }
  if (value < min || value > max) {
    throw InputError(file, row.line,
                     "the " + std::string(what) + " " + QuoteStart(text) + " is outside [" +
                         FormatBound(min) + ", " + FormatBound(max) + "]");
  }
  return value;
}

double ParseTimestamp(const std::string& file, const TextRow& row, std::size_t field) {
  return ParseFiniteDouble(file, row, field, "timestamp", -kMaxTimestampS, kMaxTimestampS);
}

double ParsePosition(const std::string& file, const TextRow& row, std::size_t field,
                     std::string_view what) {
  return ParseFiniteDouble(file, row, field, std::string(what) + " (m)", -kMaxPositionM, kMaxPositionM);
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
