#include "laser_moving_obstacles/core/error_message.h"

#include <sstream>

namespace laser_moving_obstacles {

namespace {

std::string trimmedLine(const std::string& line) {
  const std::size_t begin = line.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return std::string();
  const std::size_t end = line.find_last_not_of(" \t\r.");
  return line.substr(begin, end == std::string::npos || end < begin ? 0 : end - begin + 1);
}

bool startsWith(const std::string& text, const std::string& prefix) { return text.compare(0, prefix.size(), prefix) == 0; }

}  // namespace

std::string conciseErrorMessage(const std::string& what) {
  std::istringstream lines(what);
  std::string line, message;
  bool mrpt = false;
  while (std::getline(lines, line)) {
    line = trimmedLine(line);
    if (line.empty()) continue;
    if (startsWith(line, "==== MRPT exception")) {
      mrpt = true;
      continue;
    }
    // An MRPT exception nests its causes: each one's message, never its location or stack.
    if (mrpt && (startsWith(line, "Location:") || startsWith(line, "Call stack") || startsWith(line, "[") ||
                 startsWith(line, "0x")))
      continue;
    if (startsWith(line, "Message:")) line = trimmedLine(line.substr(8));
    if (line.empty() || message.find(line) != std::string::npos) continue;
    message += (message.empty() ? "" : "; ") + line;
  }
  if (message.empty()) message = trimmedLine(what);
  // A corrupt file's bytes quoted in the message (a class name read from it) stay on the line.
  for (char& c : message)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return message;
}

}  // namespace laser_moving_obstacles
