#include "cablecell/model/diagnostics.hpp"

namespace cablecell::model {

std::string Problem::to_string() const {
  std::string text = pointer.empty() ? std::string("/") : pointer;
  text += ": ";
  if (!value.empty()) {
    text += value;
    text += " — ";
  }
  text += message;
  return text;
}

}  // namespace cablecell::model
