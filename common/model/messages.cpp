#include "messages.hpp"

namespace uavcov {

const char* to_string(UavMode mode) {
  switch (mode) {
    case UavMode::idle: return "idle";
    case UavMode::pursuing: return "pursuing";
    case UavMode::avoiding: return "avoiding";
    case UavMode::coverage: return "coverage";
    case UavMode::no_world: return "no_world";
    case UavMode::searching: return "searching";
  }
  return "idle";
}

}  // namespace uavcov
