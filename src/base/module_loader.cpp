#include "cartpole/base/module_loader.h"

#include <dlfcn.h>

#include <cstdlib>

namespace cartpole {

void* open_module(const char* env_var, const std::string& built_in, const std::string& what,
                  std::string& error) {
  const char* from_env = std::getenv(env_var);
  const std::string path = from_env != nullptr && *from_env != '\0' ? from_env : built_in;
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) error = "cannot load the " + what + " module " + path + ": " + ::dlerror();
  return handle;
}

}  // namespace cartpole
