#include "io/cad/declared_counts.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace silimp::occt {
namespace {

// A statement of the exchange structure starts at the file's start or after
// a ';' outside strings and comments. An instance name is the statement's
// first token when it is '#', digits, optional space and '='.
class InstanceScanner {
 public:
  void feed(char c) {
    if (state_ == State::Comment) {
      if (star_ && c == '/') state_ = afterComment_;
      star_ = c == '*';
      return;
    }
    if (state_ == State::String) {
      if (c == '\'') state_ = State::Body;  // '' (a quote in a string) reopens at once
      return;
    }
    if (slash_) {
      slash_ = false;
      if (c == '*') {
        // A comment separates tokens as white space does.
        afterComment_ = state_ != State::Digits ? state_ : digits_ > 0 ? State::AfterDigits : State::Body;
        state_ = State::Comment;
        star_ = false;
        return;
      }
      state_ = State::Body;  // a '/' that began no comment is no part of a name
    }
    if (c == '/') {
      slash_ = true;
      return;
    }
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    switch (state_) {
      case State::Start:
        if (c == '#') {
          state_ = State::Digits;
          id_ = 0;
          digits_ = 0;
        } else if (!space) {
          body(c);
        }
        return;
      case State::Digits:
        if (std::isdigit(static_cast<unsigned char>(c)) && digits_ < 18) {
          id_ = id_ * 10 + static_cast<std::uint64_t>(c - '0');
          ++digits_;
          return;
        }
        if (digits_ == 0) {
          body(c);
          return;
        }
        state_ = State::AfterDigits;
        [[fallthrough]];
      case State::AfterDigits:
        if (space) return;
        if (c == '=') ids_.push_back(id_);
        body(c);
        return;
      case State::Body:
        body(c);
        return;
      default:
        return;
    }
  }

  StepInstances result() {
    std::sort(ids_.begin(), ids_.end());
    const auto it = std::adjacent_find(ids_.begin(), ids_.end());
    return {ids_.size(), it == ids_.end() ? 0 : *it};
  }

 private:
  enum class State { Start, Digits, AfterDigits, Body, String, Comment };

  void body(char c) {
    state_ = c == ';' ? State::Start : c == '\'' ? State::String : State::Body;
  }

  State state_ = State::Start;
  State afterComment_ = State::Body;
  bool slash_ = false;
  bool star_ = false;
  std::uint64_t id_ = 0;
  int digits_ = 0;
  std::vector<std::uint64_t> ids_;
};

}  // namespace

StepInstances scanStepInstances(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  InstanceScanner scanner;
  std::vector<char> buffer(1 << 16);
  std::string tail;  // the last bytes read, for the end keyword
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) scanner.feed(buffer[static_cast<std::size_t>(i)]);
    // Only the last bytes can hold the end keyword: keep at most 256.
    const std::size_t keep = std::min<std::size_t>(static_cast<std::size_t>(n), 256);
    tail.append(buffer.data() + (n - static_cast<std::streamsize>(keep)), keep);
    if (tail.size() > 256) tail.erase(0, tail.size() - 256);
  }
  StepInstances result = scanner.result();
  const std::size_t last = tail.find_last_not_of(" \t\r\n\x1a");
  const std::string_view end = "END-ISO-10303-21;";
  result.ended = last != std::string::npos && last + 1 >= end.size() &&
                 std::string_view(tail).substr(last + 1 - end.size(), end.size()) == end;
  return result;
}

std::uint64_t igesDeclaredEntities(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  // The terminate line is the last: "S      1G      4D   1302P  11517 ... T0000001".
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 1024);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  std::size_t end = tail.find_last_not_of("\r\n \x1a");
  if (end == std::string::npos) return 0;
  const std::size_t newline = tail.rfind('\n', end);
  const std::size_t start = newline == std::string::npos ? 0 : newline + 1;
  const std::string line = tail.substr(start, end + 1 - start);
  if (line.size() < 73 || line[72] != 'T' || line[16] != 'D') return 0;
  std::uint64_t lines = 0;
  for (std::size_t k = 17; k < 24; ++k) {
    const char c = line[k];
    if (c == ' ') continue;
    if (!std::isdigit(static_cast<unsigned char>(c))) return 0;
    lines = lines * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return lines / 2;
}

}  // namespace silimp::occt
