#pragma once
// Small text helpers shared by messages and the overlay.

#include <string>

namespace cartpole {

// Shortest decimal that reads back as `value` ("60", "0.25", "nan", "inf").
[[nodiscard]] std::string format_number(double value);
// printf-style formatting into a std::string (C++20 without <format>).
[[nodiscard]] std::string format_printf(const char* format, ...)
    __attribute__((format(printf, 1, 2)));

}  // namespace cartpole
