#pragma once
// Opening one of the program's modules (cartpole_gl.so, cartpole_bullet.so)
// with dlopen(RTLD_NOW | RTLD_LOCAL): the path in the environment variable
// `env_var` if it is set and not empty, else `built_in` (the build tree's).

#include <string>

namespace cartpole {

// The module's handle, or nullptr with `error` set to one line:
// "cannot load the <what> module <path>: <dlerror()>".
[[nodiscard]] void* open_module(const char* env_var, const std::string& built_in, const std::string& what,
                                std::string& error);

}  // namespace cartpole
