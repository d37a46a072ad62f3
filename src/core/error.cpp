#include "vc/core/error.hpp"

namespace vc {

std::string_view to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument: return "invalid argument";
    case ErrorCode::Io: return "I/O error";
    case ErrorCode::BadFormat: return "bad format";
    case ErrorCode::Unsupported: return "unsupported";
    case ErrorCode::LimitExceeded: return "limit exceeded";
  }
  return "error";
}

static std::string compose(std::string_view operation, std::string_view subject,
                           std::string_view reason) {
  std::string msg(operation);
  if (!subject.empty()) {
    msg += ": ";
    msg += subject;
  }
  msg += ": ";
  msg += reason;
  return msg;
}

Error::Error(ErrorCode code, std::string_view operation, std::string_view subject,
             std::string_view reason)
    : std::runtime_error(compose(operation, subject, reason)), code_(code), operation_(operation) {}

void throw_invalid(std::string_view op, std::string_view arg, std::string_view reason) {
  throw Error(ErrorCode::InvalidArgument, op, "argument '" + std::string(arg) + "'", reason);
}

}  // namespace vc
