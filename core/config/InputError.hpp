#pragma once
// The one error type for bad user input (configs, meshes, command-line options). Its message
// names the file, the line and column (1-based; 0 = unknown) and what was expected:
//   "configs/cook.yaml:12:5: error: key 'youngs_modulus' must be > 0 (got -3)"
// The application maps it to exit code 1.
#include <stdexcept>
#include <string>

namespace fsci::core {

struct SourceLocation {
  std::string file;  // or "--set a.b=c" for command-line overrides
  int line = 0, column = 0;
  std::string str() const;  // "file:line:column" (omitting zeros)
};

class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace fsci::core
