#pragma once
/// Problems found in a scenario, each tied to the JSON path of the value at
/// fault, and the exception that carries them.

#include <stdexcept>
#include <string>
#include <vector>

namespace terraclean::scenario {

/// One broken rule: `/objects/3/radius: must be > 0, got -0.1`.
struct Problem {
  std::string path;   ///< JSON pointer of the offending value ("" for the whole file), or a text position.
  std::string rule;   ///< What the value must be, e.g. "must be > 0".
  std::string value;  ///< What it was, as JSON or a short description; may be empty.

  /// "path: rule, got value".
  std::string message() const;
};

/// Thrown when a scenario cannot be read or breaks a rule. Its what() lists
/// every problem, one per line, each prefixed with the source name.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string source, std::vector<Problem> problems);

  /// The file name, example name or "<string>" the scenario came from.
  const std::string& source() const { return source_; }
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::string source_;
  std::vector<Problem> problems_;
};

}  // namespace terraclean::scenario
