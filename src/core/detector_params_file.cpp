#include "laser_moving_obstacles/core/detector_params_file.h"

#include <mrpt/containers/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <type_traits>
#include <utility>

#include <unistd.h>

#include "laser_moving_obstacles/core/error_message.h"

namespace laser_moving_obstacles {

namespace {

std::string trimmed(const std::string& text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

/// A top-level `name: value` line of the file: its number (1-based) and its value's text, without
/// a trailing comment or quotes.
struct KeyLine {
  int number = 0;
  std::string value;
};

/// The top-level keys of a flat YAML text, each with every line that sets it.
std::map<std::string, std::vector<KeyLine>> keyLines(const std::string& text) {
  std::map<std::string, std::vector<KeyLine>> lines;
  std::istringstream stream(text);
  std::string line;
  for (int number = 1; std::getline(stream, line); ++number) {
    if (line.empty() || !(std::isalpha(static_cast<unsigned char>(line[0])) || line[0] == '_')) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    const std::size_t comment = value.find(" #");
    if (comment != std::string::npos) value.resize(comment);
    value = trimmed(value);
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
      value = value.substr(1, value.size() - 2);
    lines[trimmed(line.substr(0, colon))].push_back(KeyLine{number, value});
  }
  return lines;
}

/// Whether `text` is UTF-8 without NUL bytes: a text file, not a binary or UTF-16 one.
bool isUtf8Text(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t length = c == 0 ? 0 : c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return false;
    i += length;
  }
  return true;
}

constexpr std::size_t kMaxNesting = 64;  ///< a parameter file is flat: a map of names to single values

/// An upper bound of the nesting depth of a YAML text: the flow collections ([ or {) open at once
/// plus the column where a line's content starts after its indentation and "- " or "? "
/// indicators (a block collection nests deeper only further right). MRPT's parser recurses once
/// per level: 30 000 of them overflow the stack.
std::size_t nestingBound(const std::string& text) {
  std::size_t bound = 0;
  long open = 0;
  std::istringstream stream(text);
  std::string line;
  while (std::getline(stream, line)) {
    const std::size_t column = line.find_first_not_of(" -?");
    if (column == std::string::npos || line[column] == '#') continue;
    for (const char c : line) {
      open += (c == '[' || c == '{') - (c == ']' || c == '}');
      bound = std::max(bound, column + static_cast<std::size_t>(std::max(open, 0L)));
    }
  }
  return bound;
}

/// Sends what is written to stderr (file descriptor 2) to a temporary file while it lives.
/// libfyaml, under MRPT's YAML parser, prints its syntax errors there and MRPT keeps the
/// document up to the error as if it were whole.
class StderrCapture {
 public:
  StderrCapture() : file_(std::tmpfile()), saved_(dup(2)) {
    std::fflush(stderr);
    if (file_ && saved_ >= 0) dup2(fileno(file_), 2);
  }
  ~StderrCapture() {
    restore();
    if (file_) std::fclose(file_);
  }
  /// What was written, stderr restored.
  std::string text() {
    restore();
    std::string written;
    if (!file_) return written;
    std::rewind(file_);
    for (int c; (c = std::fgetc(file_)) != EOF;) written.push_back(static_cast<char>(c));
    return written;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    saved_ = -1;
  }
  std::FILE* file_;
  int saved_;
};

/// The line and message of libfyaml's first diagnostic, "<memory-@0x..>:LINE:COLUMN: error: WHAT".
std::pair<int, std::string> firstDiagnostic(const std::string& diagnostics) {
  const std::string first = diagnostics.substr(0, diagnostics.find('\n'));
  const std::size_t place = first.find(">:");
  const std::size_t what = first.find(": error: ");
  const int line = place == std::string::npos ? 0 : std::atoi(first.c_str() + place + 2);
  return {line, what == std::string::npos ? trimmed(first) : trimmed(first.substr(what + 9))};
}

/// Parses `text` into `document`; returns what is wrong with it (empty if nothing) and sets `line`
/// to where, if known.
std::string parseYaml(const std::string& text, mrpt::containers::yaml& document, int& line) {
  if (nestingBound(text) > kMaxNesting)
    return "nested more than " + std::to_string(kMaxNesting) + " levels deep (parameters are a flat map)";
  StderrCapture capture;
  std::string problem;
  try {
    document = mrpt::containers::yaml::FromText(text);
  } catch (const std::exception& error) {
    problem = conciseErrorMessage(error.what());
  }
  const std::string diagnostics = capture.text();
  if (diagnostics.empty()) return problem;
  std::string what;
  std::tie(line, what) = firstDiagnostic(diagnostics);
  return "not valid YAML: " + what;
}

/// Reads `text` into `field`, or says what is wrong with it.
template <typename Field>
std::string parseValue(const std::string& text, Field& field) {
  if constexpr (std::is_same_v<Field, bool>) {
    if (text == "true" || text == "True" || text == "TRUE") field = true;
    else if (text == "false" || text == "False" || text == "FALSE") field = false;
    else return "expected true or false, not '" + text + "'";
  } else if constexpr (std::is_floating_point_v<Field>) {
    // YAML writes infinity and NaN as .inf, -.inf and .nan.
    const std::string bare = !text.empty() && (text[0] == '-' || text[0] == '+') ? text.substr(1) : text;
    if (bare == ".inf" || bare == ".Inf" || bare == ".INF" || bare == ".nan" || bare == ".NaN" || bare == ".NAN")
      return "expected a finite number, not '" + text + "'";
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') return "expected a number, not '" + text + "'";
    if (!std::isfinite(value) || errno == ERANGE) return "expected a finite number, not '" + text + "'";
    field = static_cast<Field>(value);
  } else {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0') return "expected an integer, not '" + text + "'";
    if (errno == ERANGE || value < static_cast<long long>(std::numeric_limits<Field>::min()) ||
        static_cast<unsigned long long>(std::max(value, 0LL)) >
            static_cast<unsigned long long>(std::numeric_limits<Field>::max()))
      return "'" + text + "' is out of range (" + std::to_string(std::numeric_limits<Field>::min()) + " to " +
             std::to_string(std::numeric_limits<Field>::max()) + ")";
    field = static_cast<Field>(value);
  }
  return std::string();
}

}  // namespace

ParamsFileResult loadDetectorParamsFile(const std::string& path, DetectorParams& params) {
  ParamsFileResult result;
  const auto fail = [&](int line, const std::string& what) {
    if (result.error.empty()) result.error = path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what;
  };
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    fail(0, std::string("cannot open: ") + std::strerror(errno));
    return result;
  }
  const std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (!isUtf8Text(text)) {
    fail(0, "not a text file (binary, or not UTF-8)");
    return result;
  }
  mrpt::containers::yaml document;
  int problem_line = 0;
  const std::string problem = parseYaml(text, document, problem_line);
  if (!problem.empty()) {
    fail(problem_line, problem);
    return result;
  }
  try {
    if (!document.isMap()) {
      fail(0, "not a map of parameter names to values");
      return result;
    }
    const std::map<std::string, std::vector<KeyLine>> lines = keyLines(text);
    for (const auto& [name, places] : lines) {
      if (places.size() > 1)
        fail(places[1].number, name + " is set twice (first on line " + std::to_string(places[0].number) + ")");
    }
    std::set<std::string> known;
    forEachParameter(params, [&](const char* name, auto& field) {
      known.insert(name);
      if (!document.has(name)) return;
      const auto place = lines.find(name);
      const int line = place == lines.end() ? 0 : place->second.front().number;
      if (!document[name].isScalar()) return fail(line, std::string(name) + ": expected a single value, not a list or map");
      // The text as written (a value in a flow map on one line is read through the YAML parser).
      std::string text;
      if (place != lines.end()) {
        text = place->second.front().value;
      } else {
        try {
          text = document[name].template as<std::string>();
        } catch (const std::exception& error) {
          return fail(line, std::string(name) + ": " + conciseErrorMessage(error.what()));
        }
      }
      const std::string problem = parseValue(text, field);
      if (!problem.empty()) fail(line, std::string(name) + ": " + problem);
    });
    for (const auto& entry : document.asMap()) {
      const std::string key = entry.first.as<std::string>();
      if (!known.count(key)) result.unknown_keys.push_back(key);
    }
  } catch (const std::exception& error) {
    fail(0, conciseErrorMessage(error.what()));
  }
  return result;
}

}  // namespace laser_moving_obstacles
