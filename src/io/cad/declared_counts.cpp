#include "io/cad/step_instances.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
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

  std::uint64_t smallestRepeated() {
    std::sort(ids_.begin(), ids_.end());
    const auto it = std::adjacent_find(ids_.begin(), ids_.end());
    return it == ids_.end() ? 0 : *it;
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

std::uint64_t repeatedStepInstance(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  InstanceScanner scanner;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) scanner.feed(buffer[static_cast<std::size_t>(i)]);
  }
  return scanner.smallestRepeated();
}

}  // namespace silimp::occt
