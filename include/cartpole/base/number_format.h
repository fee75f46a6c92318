#pragma once
// Number formatting shared by messages, files and the overlay.

#include <string>

namespace cartpole {

// Shortest decimal that reads back as `value` ("60", "0.25", "nan", "inf").
[[nodiscard]] std::string format_number(double value);
// format_number, with ".0" appended to whole numbers so TOML reads a float
// ("3.0", "0.25", "nan").
[[nodiscard]] std::string format_toml_float(double value);
// printf-style formatting into a std::string (C++20 without <format>).
[[nodiscard]] std::string format_printf(const char* format, ...)
    __attribute__((format(printf, 1, 2)));

}  // namespace cartpole
