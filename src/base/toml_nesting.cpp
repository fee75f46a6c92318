#include "cartpole/base/toml_nesting.h"

#include <vector>

#include "cartpole/base/errors.h"

namespace cartpole {

namespace {

// Every way TOML nests counts one level: each part of a table header
// ([a.b.c] is three tables deep, [[a.b]] four: the array holds a table), each
// part of a dotted key (a.b.c = 1 makes two tables, the value sits a third
// level down), each array and each inline table. A nesting level remembers the
// depth its own values start at and whether it holds keys ({) or values ([).
class NestingScan {
 public:
  NestingScan(std::string_view text, const std::string& origin) : text_(text), origin_(origin) {}

  void run() {
    while (i_ < text_.size()) {
      if (at_statement_) {
        statement();
      } else {
        value_char();
      }
    }
  }

 private:
  struct Level {
    std::size_t outer_depth;  // the depth of the array or inline table itself
    bool holds_keys;          // an inline table, else an array
  };

  // At the start of a line outside any array or inline table: a header, a key or nothing.
  void statement() {
    skip_blanks();
    if (i_ >= text_.size()) return;
    const char c = text_[i_];
    if (c == '\n' || c == '\r') {
      newline();
    } else if (c == '#') {
      skip_comment();
    } else if (c == '[') {
      const bool array_of_tables = text_.substr(i_, 2) == "[[";
      i_ += array_of_tables ? 2 : 1;
      table_depth_ = key_parts() + (array_of_tables ? 1 : 0);
      require(table_depth_);
      at_statement_ = false;
      depth_ = table_depth_;
      after_header_ = true;
      if (i_ < text_.size() && text_[i_] == ']') i_ += array_of_tables && text_.substr(i_, 2) == "]]" ? 2 : 1;
    } else {
      key(table_depth_);
    }
  }

  // A key (possibly dotted) whose first part sits at depth base + 1; the value follows.
  void key(std::size_t base) {
    depth_ = base + key_parts();
    require(depth_);
    at_statement_ = false;
    after_header_ = false;
    if (i_ < text_.size() && text_[i_] == '=') ++i_;
  }

  // The parts of a dotted key, up to (not past) what ends it: '=', ']', a newline or
  // anything a key cannot hold. Dots inside quoted parts do not count.
  std::size_t key_parts() {
    std::size_t parts = 1;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '"' || c == '\'') {
        skip_string();
      } else if (c == '.') {
        ++parts;
        ++i_;
      } else if (c == ' ' || c == '\t' || c == '_' || c == '-' || (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ||
                 (c >= 'A' && c <= 'Z')) {
        ++i_;
      } else {
        break;
      }
    }
    return parts;
  }

  // One character of a value (or of what follows a header on its line).
  void value_char() {
    const char c = text_[i_];
    if (c == '"' || c == '\'') {
      skip_string();
      return;
    }
    if (c == '#') {
      skip_comment();
      return;
    }
    if ((c == '\n' || c == '\r') && levels_.empty()) {
      newline();
      return;
    }
    if (c == '\n') ++line_;
    ++i_;
    if (after_header_) return;  // only a comment may follow a header; the parser says so
    if (c == '[' || c == '{') {
      levels_.push_back({depth_, c == '{'});
      require(++depth_);
      if (c == '{') key_after_blanks();
    } else if ((c == ']' || c == '}') && !levels_.empty()) {
      depth_ = levels_.back().outer_depth;
      levels_.pop_back();
    } else if (c == ',' && !levels_.empty()) {
      depth_ = levels_.back().outer_depth + 1;
      if (levels_.back().holds_keys) key_after_blanks();
    }
  }

  // Inside an inline table, after '{' or ',': the next key, unless the table ends.
  void key_after_blanks() {
    while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t' || text_[i_] == '\n' || text_[i_] == '\r')) {
      if (text_[i_] == '\n') ++line_;
      ++i_;
    }
    if (i_ < text_.size() && text_[i_] != '}' && text_[i_] != '#') key(levels_.back().outer_depth + 1);
  }

  void newline() {
    if (text_[i_] == '\n') ++line_;
    ++i_;
    at_statement_ = true;
    after_header_ = false;
    depth_ = table_depth_;
  }

  void skip_blanks() {
    while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t')) ++i_;
  }

  void skip_comment() {
    while (i_ < text_.size() && text_[i_] != '\n') ++i_;
  }

  // A basic or literal string, single- or multi-line, from its opening quote past its close.
  void skip_string() {
    const char q = text_[i_];
    const bool multi = text_.substr(i_, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''");
    const std::string_view close = multi ? text_.substr(i_, 3) : text_.substr(i_, 1);
    i_ += close.size();
    for (; i_ < text_.size(); ++i_) {
      if (text_[i_] == '\n') {
        if (!multi) return;  // unterminated: the parser reports it
        ++line_;
      }
      if (q == '"' && text_[i_] == '\\') {
        ++i_;
        if (i_ < text_.size() && text_[i_] == '\n') ++line_;
        continue;
      }
      if (text_.substr(i_, close.size()) == close) {
        i_ += close.size();
        return;
      }
    }
  }

  void require(std::size_t depth) const {
    if (depth > kMaxTomlNesting) {
      throw InputError(origin_ + ":" + std::to_string(line_) + ": arrays and tables nested deeper than " +
                       std::to_string(kMaxTomlNesting) + " levels (each part of a dotted key or table header is a table)");
    }
  }

  std::string_view text_;
  const std::string& origin_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  bool at_statement_ = true;
  bool after_header_ = false;
  std::size_t table_depth_ = 0;  // the depth of the last [header]'s table
  std::size_t depth_ = 0;        // the depth of the value being read
  std::vector<Level> levels_;
};

}  // namespace

void check_toml_nesting(std::string_view text, const std::string& origin) { NestingScan(text, origin).run(); }

}  // namespace cartpole
