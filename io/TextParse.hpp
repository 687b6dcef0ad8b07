// Small text-parsing helpers shared by the file readers of io/: a line reader that counts lines,
// whitespace and comma splitting, and strict number parsing whose errors name file and line.
// Internal to io/ (the readers' headers do not include it).
#pragma once

#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace flexwave::textparse {

std::string trim(std::string_view s);
std::string upper(std::string_view s);
// Whitespace-separated tokens.
std::vector<std::string> split_ws(std::string_view s);
// Comma-separated fields, trimmed; one trailing empty field (a line ending in ',') is dropped.
std::vector<std::string> split_commas(std::string_view s);

// Reads lines and counts them; strips a trailing '\r'. where() gives "file:line".
class LineReader {
 public:
  LineReader(std::istream& in, std::string filename) : in_(in), filename_(std::move(filename)) {}
  bool next(std::string& line);
  // The next line that is not blank (after trim); false at the end of the file.
  bool next_nonblank(std::string& line);
  int line_number() const { return line_; }
  const std::string& filename() const { return filename_; }
  std::string where() const { return filename_ + ":" + std::to_string(line_); }

 private:
  std::istream& in_;
  std::string filename_;
  int line_ = 0;
};

// Strict conversions: the whole token must be the number, finite for reals. On failure they throw
// InputError(where, "<what> '<token>' is not a number/an integer", fix).
double to_double(std::string_view token, const std::string& where, const std::string& what);
long long to_integer(std::string_view token, const std::string& where, const std::string& what);
// Non-throwing forms; false when the token is not a finite number / an integer.
bool parse_double(std::string_view token, double& value);
bool parse_integer(std::string_view token, long long& value);

}  // namespace flexwave::textparse
