// Errors: InputError for bad user input (exit code 2), check() for broken invariants (exit 1).
#pragma once
#include <stdexcept>
#include <string>

namespace penumbra {

// Bad input: an unreadable or malformed file, or a flag out of range. The message is one line
// that names the file (or flag) and the problem; the app prints it and exits with code 2.
// A NUL byte in the message (quoted from a hostile file) is kept as the two characters "\0":
// what() is a C string, and would end there.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(withoutNul(what)) {}
  explicit InputError(const char* what) : std::runtime_error(what) {}

 private:
  static std::string withoutNul(const std::string& s) {
    if (s.find('\0') == std::string::npos) return s;
    std::string out;
    for (char c : s) out += c == '\0' ? std::string("\\0") : std::string(1, c);
    return out;
  }
};

// Internal failure: a violated precondition or a driver error. The app exits with code 1.
class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The user interrupted a long run (Ctrl-C): nothing was written. The app exits with 130.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void throwInternal(const char* expr, const char* file, int line, const std::string& what);

}  // namespace penumbra

#define PENUMBRA_CHECK(cond, what)                                                 \
  do {                                                                             \
    if (!(cond)) ::penumbra::throwInternal(#cond, __FILE__, __LINE__, (what));     \
  } while (0)
