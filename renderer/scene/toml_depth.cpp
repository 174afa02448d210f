#include "renderer/scene/toml_depth.h"

#include <algorithm>

#include "renderer/core/errors.h"

namespace mapray {

namespace {

bool is_bare_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '+';
}

// Walks the text once, tracking line and column, and measures runs of key-like tokens joined
// by dots: bare words and quoted strings separated by '.', with blanks allowed around the dots
// (TOML allows `a . b`).
class KeyDepthScan {
 public:
  KeyDepthScan(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  void run() {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (starts_with("\"\"\"") || starts_with("'''")) {
        skip_multiline_string(text_.substr(i_, 3));
      } else if (c == '"' || c == '\'') {
        skip_string(c);
      } else if (c == '#') {
        while (i_ < text_.size() && text_[i_] != '\n') advance();
        end_run();
      } else if (c == '.') {
        if (parts_ == 0) start_run();
        ++parts_;
        check();
        advance();
      } else if (is_bare_key_char(c)) {
        if (parts_ == 0) start_run();
        advance();
      } else if (c == ' ' || c == '\t') {
        advance();
      } else {
        end_run();
        count_bracket(c);
        advance();
      }
    }
  }

 private:
  bool starts_with(std::string_view s) const { return text_.substr(i_, s.size()) == s; }

  void advance() {
    if (text_[i_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++i_;
  }

  void start_run() {
    parts_ = 1;
    run_line_ = line_;
    run_column_ = column_;
  }
  void end_run() { parts_ = 0; }

  // Arrays, inline tables and headers open with [ or {: bounded too, so that 64-part keys in
  // nested inline tables cannot multiply into thousands of levels.
  void count_bracket(char c) {
    if (c == ']' || c == '}') {
      brackets_ = std::max(brackets_ - 1, 0);
      return;
    }
    if (c != '[' && c != '{') return;
    if (++brackets_ <= kMaxValueNesting) return;
    throw SceneError(FileLoc{source_, line_, column_}, "arrays and inline tables nest more than " +
                                                           std::to_string(kMaxValueNesting) +
                                                           " levels deep here");
  }

  void check() const {
    if (parts_ <= kMaxKeyParts) return;
    throw SceneError(FileLoc{source_, run_line_, run_column_},
                     "a dotted key or table header has more than " + std::to_string(kMaxKeyParts) +
                         " parts; keys may nest at most " + std::to_string(kMaxKeyParts) +
                         " levels deep");
  }

  // A quoted key part continues a run; a quoted value is skipped without effect on it.
  void skip_string(char quote) {
    if (parts_ == 0) start_run();
    advance();
    while (i_ < text_.size() && text_[i_] != quote && text_[i_] != '\n') {
      if (quote == '"' && text_[i_] == '\\' && i_ + 1 < text_.size()) advance();
      advance();
    }
    if (i_ < text_.size() && text_[i_] == quote) advance();
  }

  void skip_multiline_string(std::string_view delimiter) {
    end_run();
    for (int k = 0; k < 3; ++k) advance();
    while (i_ < text_.size() && !starts_with(delimiter)) {
      if (delimiter[0] == '"' && text_[i_] == '\\' && i_ + 1 < text_.size()) advance();
      advance();
    }
    for (int k = 0; k < 3 && i_ < text_.size(); ++k) advance();
  }

  std::string_view text_;
  const std::string& source_;
  size_t i_ = 0;
  int line_ = 1, column_ = 1;
  int parts_ = 0;
  int brackets_ = 0;  // [ and { open at this point
  int run_line_ = 1, run_column_ = 1;
};

}  // namespace

void check_key_depth(std::string_view text, const std::string& source) {
  KeyDepthScan(text, source).run();
}

}  // namespace mapray
