#include "terraclean/scenario/problem.hpp"

#include <utility>

namespace terraclean::scenario {

std::string Problem::message() const {
  std::string text = path.empty() ? rule : path + ": " + rule;
  if (!value.empty()) {
    text += ", got " + value;
  }
  return text;
}

namespace {

std::string list_problems(const std::string& source, const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& problem : problems) {
    if (!text.empty()) {
      text += '\n';
    }
    text += source + ": " + problem.message();
  }
  return text;
}

}  // namespace

ScenarioError::ScenarioError(std::string source, std::vector<Problem> problems)
    : std::runtime_error(list_problems(source, problems)),
      source_(std::move(source)),
      problems_(std::move(problems)) {}

}  // namespace terraclean::scenario
