#pragma once
// vc::Error: the one exception type of viscomp. Its message names the operation, the
// argument or file, and the reason: "resize: argument 'size': width must be > 0".

#include <stdexcept>
#include <string>
#include <string_view>

namespace vc {

enum class ErrorCode {
  InvalidArgument,  // a parameter out of range, mismatched sizes or types
  Io,               // the operating system refused: open, read, write, rename
  BadFormat,        // a file or stream that is corrupt, truncated or not what it claims
  Unsupported,      // valid input that this build does not handle
  LimitExceeded,    // input that would need more memory or work than the configured limit
};

std::string_view to_string(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, std::string_view operation, std::string_view subject,
        std::string_view reason);
  ErrorCode code() const noexcept { return code_; }
  const std::string& operation() const noexcept { return operation_; }

 private:
  ErrorCode code_;
  std::string operation_;
};

// Named validation helpers: throw InvalidArgument naming `op` and the argument.
[[noreturn]] void throw_invalid(std::string_view op, std::string_view arg, std::string_view reason);
inline void check_arg(bool ok, std::string_view op, std::string_view arg, std::string_view reason) {
  if (!ok) throw_invalid(op, arg, reason);
}

}  // namespace vc
