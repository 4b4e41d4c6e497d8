// threadLimitFromEnvironment: PENUMBRA_THREADS as a TBB global_control.
#include "core/parallel.h"

#include <cstdlib>
#include <string>

#include "core/error.h"

namespace penumbra {

std::unique_ptr<tbb::global_control> threadLimitFromEnvironment() {
  const char* value = std::getenv("PENUMBRA_THREADS");
  if (value == nullptr || *value == '\0') return nullptr;
  char* end = nullptr;
  long n = std::strtol(value, &end, 10);
  if (*end != '\0' || n < 1 || n > 4096)
    throw InputError(std::string("PENUMBRA_THREADS: '") + value + "' is not a thread count in 1..4096");
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<size_t>(n));
}

}  // namespace penumbra
