#include "terraclean/behavior/run.hpp"

namespace terraclean::behavior {

std::string_view to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::cleared:
      return "cleared";
    case RunOutcome::impossible:
      return "impossible";
    case RunOutcome::timeout:
      return "timeout";
    case RunOutcome::failed:
      return "failed";
    case RunOutcome::stopped_by_operator:
      return "stopped_by_operator";
  }
  return "unknown";
}

}  // namespace terraclean::behavior
