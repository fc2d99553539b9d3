// The tokens of IRIT's text data format (.itd): brackets, bare words and
// quoted strings, each with its line number. Plumbing.
#pragma once

#include <cstddef>
#include <string_view>

namespace silimp {

struct IritToken {
  enum class Kind { Open, Close, Word, String, End };
  Kind kind = Kind::End;
  std::string_view text;  // the word, or a string without its quotes
  int line = 0;
};

// Splits the text lazily: '[' and ']' stand alone, '"' starts a string that
// runs to the next '"' (no escapes in the format), '#' at the start of a
// token comments out the rest of its line, anything else up to white space
// or one of those characters is a word ("200,0,200" is one word). The text
// must outlive the lexer and its tokens. Throws InputError "line L: ..." on
// a string that never ends.
class IritLexer {
 public:
  explicit IritLexer(std::string_view text) : text_(text) {}

  IritToken next();
  const IritToken& peek();
  // Bytes after the last token scanned: an upper bound on what is left to
  // read, used to refuse counts the file cannot hold before allocating.
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  IritToken scan();

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  bool peeked_ = false;
  IritToken peekedToken_;
};

}  // namespace silimp
