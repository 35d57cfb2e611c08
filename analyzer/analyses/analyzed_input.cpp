#include "analyses/analyzed_input.h"

namespace tierlint {

const char* InputStatusName(InputStatus status) {
  switch (status) {
    case InputStatus::kOk:
      return "ok";
    case InputStatus::kError:
      return "error";
    case InputStatus::kCrashed:
      return "crashed";
    case InputStatus::kTimeout:
      return "timeout";
  }
  return "error";
}

}  // namespace tierlint
