// SPDX-License-Identifier: MIT
#include "rotviz/app/scene/toml_guard.hpp"

#include <cstdio>
#include <vector>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {
namespace {

/// "U+00A7" for the UTF-8 sequence at `at` (or "byte 0xC2" when it is not one).
std::string code_point_at(const std::string& text, std::size_t at) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(k < text.size() ? text[k] : 0); };
  const unsigned char c = byte(at);
  const int extra = (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
  unsigned long cp = extra == 1 ? c & 0x1F : extra == 2 ? c & 0x0F : c & 0x07;
  for (int k = 1; k <= extra; ++k) {
    if ((byte(at + k) & 0xC0) != 0x80) {
      cp = 0;
      break;
    }
    cp = (cp << 6) | (byte(at + k) & 0x3F);
  }
  char out[32];
  if (extra < 0 || cp == 0) {
    std::snprintf(out, sizeof out, "byte 0x%02X", c);
  } else {
    std::snprintf(out, sizeof out, "U+%04lX", cp);
  }
  return out;
}

const char* const kNotAnEscape = "a backslash before a character other than ASCII, which is not a TOML escape";

/// In TOML a string (or quoted key) opens at the start of a line or after `=`, `[`, `,`, `{` or `.`
/// (and spaces); a quote anywhere else is inside a bare key or value.
bool may_open_string(const std::string& text, std::size_t at) {
  std::size_t k = at;
  while (k > 0 && (text[k - 1] == ' ' || text[k - 1] == '\t')) --k;
  if (k == 0 || (k == 3 && text.starts_with("\xEF\xBB\xBF"))) return true;
  const char before = text[k - 1];
  return before == '\n' || before == '\r' || before == '=' || before == '[' || before == ',' || before == '{' ||
         before == '.';
}

/// How deeply the TOML text nests, followed outside strings and comments: the components of a
/// dotted key or table header ([a.b.c], a.b.c = …, [[a.b]]), plus the arrays and inline tables a
/// value opens, plus the dotted keys inside those inline tables. toml++ parses each level by
/// recursion, so without a bound a 70 KB header of 35 000 components overflows the stack.
class NestingDepth {
 public:
  /// The level reached by `c` at this point of the text, after it is taken into account.
  std::size_t step(char c) {
    if (c == '\n') {
      if (open_.empty()) {  // a new line at the top level starts a key or a header
        in_key_ = true;
        key_dots_ = 0;
        in_header_ = false;
      }
      return depth();
    }
    if (in_key_) {
      if (c == '.') {
        ++key_dots_;
      } else if (c == '[' && open_.empty() && !in_header_) {
        in_header_ = true;  // [table] or [[array of tables]]: its components count as keys
        header_dots_ = 0;
      } else if (c == ']' && in_header_) {
        header_dots_ = key_dots_;  // the keys below the header nest inside it
        in_key_ = false;
      } else if (c == '=') {
        in_key_ = false;
      }
      return depth();
    }
    if (c == '[' || c == '{') {
      open_.push_back({c, key_dots_});
      outer_dots_ += key_dots_;
      key_dots_ = 0;
      in_key_ = c == '{';  // an inline table starts with a key
    } else if ((c == ']' || c == '}') && !open_.empty()) {
      outer_dots_ -= open_.back().dots;
      open_.pop_back();
      key_dots_ = 0;
    } else if (c == ',' && !open_.empty() && open_.back().bracket == '{') {
      in_key_ = true;
      key_dots_ = 0;
    }
    return depth();
  }

 private:
  struct Open {
    char bracket;
    std::size_t dots;  ///< the dotted components of the key the container is the value of
  };
  std::size_t depth() const { return 1 + header_dots_ + outer_dots_ + key_dots_ + open_.size(); }

  std::vector<Open> open_;
  std::size_t outer_dots_ = 0, key_dots_ = 0, header_dots_ = 0;
  bool in_key_ = true, in_header_ = false;
};

/// The guard's lexer: where each character is (outside a string, in a comment, in one of TOML's
/// four strings), one step per character; fail() throws the UsageError naming file and line.
class TomlScanner {
 public:
  TomlScanner(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  void run() {
    for (i_ = text_.starts_with("\xEF\xBB\xBF") ? 3 : 0; i_ < text_.size(); ++i_) {
      const char c = text_[i_];
      if (c == '\n') ++line_;
      switch (state_) {
        case State::outside: outside(c); break;
        case State::comment: comment(c); break;
        case State::basic: basic(c); break;
        case State::literal: literal(c); break;
        case State::ml_basic: ml_basic(c); break;
        case State::ml_literal: ml_literal(c); break;
      }
    }
  }

 private:
  enum class State { outside, comment, basic, literal, ml_basic, ml_literal };

  [[noreturn]] void fail(const std::string& what, std::size_t at) const {
    throw UsageError(file_ + ":" + std::to_string(line_) + ": " + what + " (" + code_point_at(text_, at) + ")");
  }
  void nest(char c) {
    if (nesting_.step(c) > kMaxTomlNesting) {
      throw UsageError(file_ + ":" + std::to_string(line_) + ": the scene nests deeper than " +
                       std::to_string(kMaxTomlNesting) +
                       " levels (dotted keys, table headers, arrays and inline tables together; a scene needs 4)");
    }
  }
  bool at3(std::size_t i, const char* three) const { return text_.compare(i, 3, three) == 0; }
  static bool ascii(char c) { return static_cast<unsigned char>(c) < 0x80; }
  /// A backslash before a byte ≥ 0x80: toml++ tests it for whitespace (a line-ending backslash).
  void refuse_escaped_non_ascii(char c) const {
    if (c == '\\' && i_ + 1 < text_.size() && static_cast<unsigned char>(text_[i_ + 1]) >= 0x80) fail(kNotAnEscape, i_ + 1);
  }
  void refuse_non_ascii_multiline(char c) const {
    if (!ascii(c)) {
      fail("a character other than ASCII in a multi-line string, which this TOML parser (toml++ 3.3.0) "
           "cannot read safely; use a one-line string",
           i_);
    }
  }

  void outside(char c) {
    if (!ascii(c)) fail("a character other than ASCII outside a string or comment, which TOML does not allow", i_);
    if ((c == '"' || c == '\'') && !may_open_string(text_, i_)) {
      // toml++ reads a bare value on through a quote, into the string's text
      fail("a quote in the middle of a bare key or value, which TOML does not allow", i_);
    }
    nest(c);
    if (c == '#') {
      state_ = State::comment;
    } else if (c == '"') {
      state_ = at3(i_, "\"\"\"") ? State::ml_basic : State::basic;
      if (state_ == State::ml_basic) i_ += 2;
    } else if (c == '\'') {
      state_ = at3(i_, "'''") ? State::ml_literal : State::literal;
      if (state_ == State::ml_literal) i_ += 2;
    }
  }

  void comment(char c) {
    if (c == '\n') {
      state_ = State::outside;
      nest(c);
    }
  }

  void basic(char c) {
    refuse_escaped_non_ascii(c);
    if (c == '\\' && i_ + 1 < text_.size() && text_[i_ + 1] != '\n') {
      ++i_;  // the escaped character
    } else if (c == '"' || c == '\n') {
      state_ = State::outside;
      if (c == '\n') nest(c);
    }
  }

  void literal(char c) {
    if (c == '\'' || c == '\n') state_ = State::outside;
    if (c == '\n') nest(c);
  }

  void ml_basic(char c) {
    // WORKAROUND(toml++ 3.3.0): it reads text after a backslash in a multi-line basic string in ways this
    // guard cannot follow exactly (fuzz/corpus/fuzz_scene/toml_multiline_backslash_*): such
    // strings stay ASCII. A scene needs no multi-line text; one-line strings take any UTF-8.
    refuse_non_ascii_multiline(c);
    refuse_escaped_non_ascii(c);
    if (c == '\\') {
      ++i_;  // the escaped character (a line-ending backslash's newline: line counted below)
      if (i_ < text_.size() && text_[i_] == '\n') ++line_;
    } else if (at3(i_, "\"\"\"")) {
      i_ += 2;
      for (int extra = 0; extra < 2 && i_ + 1 < text_.size() && text_[i_ + 1] == '"'; ++extra) ++i_;
      state_ = State::outside;
    }
  }

  void ml_literal(char c) {
    refuse_non_ascii_multiline(c);
    if (at3(i_, "'''")) {
      i_ += 2;
      for (int extra = 0; extra < 2 && i_ + 1 < text_.size() && text_[i_ + 1] == '\''; ++extra) ++i_;
      state_ = State::outside;
    }
  }

  const std::string& text_;
  const std::string& file_;
  State state_ = State::outside;
  std::size_t line_ = 1;
  std::size_t i_ = 0;
  NestingDepth nesting_;
};

}  // namespace

void check_toml_text(const std::string& text, const std::string& file) { TomlScanner(text, file).run(); }

std::string one_line(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace rotviz::app
