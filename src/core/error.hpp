// Orogen user-facing errors.
//
// Three kinds of failure, three mechanisms (docs/architecture.md):
//   - a programmer's mistake   -> assert() with a message;
//   - a Vulkan/device failure  -> the renderer's VK_CHECK (file, line, VkResult);
//   - a user's bad file/value  -> orogen::Error carried in a Result<T>, shown to the user, never an abort.
//
// An Error carries the context a user needs to fix the problem: the file and line, the node and the
// parameter. describe() renders it as one line: "FILE:LINE: node 'fbm': parameter 'octaves': message".
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace orogen {

struct ErrorContext {
  std::string file;       // project or image file, empty if none
  int line = 0;           // 1-based line in `file`, 0 if unknown
  std::string node;       // node id (or name), empty if none
  std::string parameter;  // parameter key, empty if none
};

class Error {
 public:
  // Usage: the user asked for something invalid (bad flag, out-of-range value) -> exit code 2.
  // Runtime: something failed while doing valid work (unreadable file, no GPU) -> exit code 1.
  // Cancelled: the work was cancelled by the caller; not shown as an error to users.
  enum class Kind { Usage, Runtime, Cancelled };

  explicit Error(std::string message, Kind kind = Kind::Runtime) : message_(std::move(message)), kind_(kind) {}

  static Error usage(std::string message) { return Error(std::move(message), Kind::Usage); }
  static Error cancelled() { return Error("cancelled", Kind::Cancelled); }

  const std::string& message() const { return message_; }
  const ErrorContext& context() const { return context_; }
  Kind kind() const { return kind_; }
  bool isCancelled() const { return kind_ == Kind::Cancelled; }
  int exitCode() const { return kind_ == Kind::Usage ? 2 : 1; }

  // Context setters only fill what is still empty, so the innermost (most precise) context wins.
  Error& inFile(std::string file, int line = 0) {
    if (context_.file.empty()) {
      context_.file = std::move(file);
      context_.line = line;
    } else if (context_.line == 0 && context_.file == file) {
      context_.line = line;
    }
    return *this;
  }
  Error& atLine(int line) {
    if (context_.line == 0) context_.line = line;
    return *this;
  }
  Error& inNode(std::string node) {
    if (context_.node.empty()) context_.node = std::move(node);
    return *this;
  }
  Error& forParameter(std::string parameter) {
    if (context_.parameter.empty()) context_.parameter = std::move(parameter);
    return *this;
  }
  Error& withKind(Kind kind) {
    kind_ = kind;
    return *this;
  }

  // One line: "FILE:LINE: node 'ID': parameter 'KEY': MESSAGE" (absent parts are left out).
  std::string describe() const;

 private:
  std::string message_;
  ErrorContext context_;
  Kind kind_;
};

// Result<T>: a value or an Error (std::expected is C++23).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}            // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}        // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok() && "Result::value() called on an error; check ok() first");
    return std::get<0>(v_);
  }
  const T& value() const& {
    assert(ok() && "Result::value() called on an error; check ok() first");
    return std::get<0>(v_);
  }
  T&& value() && {
    assert(ok() && "Result::value() called on an error; check ok() first");
    return std::get<0>(std::move(v_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const& {
    assert(!ok() && "Result::error() called on a value");
    return std::get<1>(v_);
  }
  Error& error() & {
    assert(!ok() && "Result::error() called on a value");
    return std::get<1>(v_);
  }
  Error&& error() && {
    assert(!ok() && "Result::error() called on a value");
    return std::get<1>(std::move(v_));
  }

 private:
  std::variant<T, Error> v_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const& {
    assert(!ok_ && "Result::error() called on success");
    return error_;
  }
  Error& error() & {
    assert(!ok_ && "Result::error() called on success");
    return error_;
  }

 private:
  Error error_{""};
  bool ok_ = true;
};

using Status = Result<void>;

// Evaluate EXPR (a Result); on error, return that error from the enclosing function.
#define OROGEN_TRY(expr)                             \
  do {                                               \
    auto orogen_try_result_ = (expr);                \
    if (!orogen_try_result_.ok())                    \
      return std::move(orogen_try_result_.error());  \
  } while (0)

}  // namespace orogen
