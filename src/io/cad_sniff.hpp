// Recognising STEP (ISO 10303-21) and IGES files by their first bytes, so
// that file names do not decide how a file is read. Plumbing.
#pragma once

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/file_format.hpp"

namespace silimp {

// "ISO-10303-21;" at the start, after an optional UTF-8 byte-order mark
// and white space.
inline bool looksLikeStep(const std::string& head) {
  std::size_t i = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  return head.compare(i, 13, "ISO-10303-21;") == 0;
}

// Fixed 80-column records with the section letter (S start, G global,
// D directory, P parameter, T terminate) in column 73 and a sequence
// number after it; the file starts with its start or global section.
inline bool looksLikeIges(const std::string& head) {
  int lines = 0;
  std::size_t pos = 0;
  while (pos < head.size() && lines < 4) {
    const std::size_t end = head.find('\n', pos);
    if (end == std::string::npos && lines > 0) break;  // a partial last line
    std::string line = head.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() < 74 || line.size() > 82) return false;
    const char section = line[72];
    if (lines == 0 ? (section != 'S' && section != 'G') : std::string("SGDPT").find(section) == std::string::npos)
      return false;
    bool digit = false;
    for (std::size_t k = 73; k < line.size() && k < 80; ++k) {
      const unsigned char ch = static_cast<unsigned char>(line[k]);
      if (std::isdigit(ch)) {
        digit = true;
      } else if (ch != ' ') {
        return false;
      }
    }
    if (!digit) return false;
    ++lines;
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return lines > 0;
}

// Step, Iges or Unknown: by content first, then by extension (.step/.stp,
// .iges/.igs).
inline FileFormat cadFormat(const std::string& path, const std::string& head) {
  if (looksLikeStep(head)) return FileFormat::Step;
  if (looksLikeIges(head)) return FileFormat::Iges;
  const std::string ext = lowerExtension(path);
  if (ext == ".step" || ext == ".stp") return FileFormat::Step;
  if (ext == ".iges" || ext == ".igs") return FileFormat::Iges;
  return FileFormat::Unknown;
}

// The first bytes of a file. Throws InputError "<file>: <problem>" when it
// is missing, not a regular file, unreadable or empty.
inline std::string fileHead(const std::string& path, std::size_t n = 4096) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(path + ": cannot open file (no such file)");
  if (!std::filesystem::is_regular_file(status)) throw InputError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::string head(n, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) throw InputError(path + ": empty file");
  return head;
}

}  // namespace silimp
