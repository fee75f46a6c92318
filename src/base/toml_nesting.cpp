#include "cartpole/base/toml_nesting.h"

#include "cartpole/base/errors.h"

namespace cartpole {

void check_toml_nesting(std::string_view text, const std::string& origin) {
  std::size_t depth = 0;
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '#') {  // comment to the end of the line
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool multi = text.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
      const std::string_view close = multi ? text.substr(i, 3) : text.substr(i, 1);
      i += close.size();
      for (; i < text.size(); ++i) {
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\') {
          ++i;
          if (i < text.size() && text[i] == '\n') ++line;
          continue;
        }
        if (text.substr(i, close.size()) == close) break;
        if (!multi && text[i] == '\n') break;  // unterminated: the parser reports it
      }
      if (multi) i += 2;  // the loop stopped on the first quote of the closing three
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxTomlNesting) {
        throw InputError(origin + ":" + std::to_string(line) + ": arrays and tables nested deeper than " +
                         std::to_string(kMaxTomlNesting) + " levels");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace cartpole
