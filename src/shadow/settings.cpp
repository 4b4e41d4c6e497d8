// Method names.
#include "shadow/settings.h"

namespace penumbra::shadow {

namespace {
constexpr struct {
  Method method;
  const char* name;
} kNames[] = {{Method::kNone, "none"}, {Method::kHard, "hard"},   {Method::kPcss, "pcss"},
              {Method::kLam, "lam"},   {Method::kAccum, "accum"}, {Method::kRaytrace, "raytrace"},
              {Method::kCbrt, "cbrt"}};
}  // namespace

const char* methodName(Method m) {
  for (const auto& e : kNames)
    if (e.method == m) return e.name;
  return "?";
}

std::optional<Method> parseMethod(const std::string& name) {
  for (const auto& e : kNames)
    if (name == e.name) return e.method;
  return std::nullopt;
}

}  // namespace penumbra::shadow
