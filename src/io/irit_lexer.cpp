#include "io/irit_lexer.hpp"

#include <string>

#include "core/error.hpp"

namespace silimp {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool endsWord(char c) { return isSpace(c) || c == '[' || c == ']' || c == '"'; }

}  // namespace

IritToken IritLexer::scan() {
  for (;;) {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ < text_.size() && text_[pos_] == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      continue;
    }
    break;
  }
  IritToken t;
  t.line = line_;
  if (pos_ >= text_.size()) return t;
  const char c = text_[pos_];
  if (c == '[' || c == ']') {
    t.kind = c == '[' ? IritToken::Kind::Open : IritToken::Kind::Close;
    t.text = text_.substr(pos_++, 1);
    return t;
  }
  if (c == '"') {
    const std::size_t close = text_.find('"', pos_ + 1);
    if (close == std::string_view::npos)
      throw InputError("line " + std::to_string(line_) + ": a string starts here and never ends");
    t.kind = IritToken::Kind::String;
    t.text = text_.substr(pos_ + 1, close - pos_ - 1);
    for (char ch : t.text) line_ += ch == '\n';
    pos_ = close + 1;
    return t;
  }
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !endsWord(text_[pos_])) ++pos_;
  t.kind = IritToken::Kind::Word;
  t.text = text_.substr(start, pos_ - start);
  return t;
}

IritToken IritLexer::next() {
  if (peeked_) {
    peeked_ = false;
    return peekedToken_;
  }
  return scan();
}

const IritToken& IritLexer::peek() {
  if (!peeked_) {
    peekedToken_ = scan();
    peeked_ = true;
  }
  return peekedToken_;
}

}  // namespace silimp
