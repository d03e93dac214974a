#include "app/config/field_table.h"

#include <charconv>

namespace hmloco::app {

std::string ShortestText(double v) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

std::string ConstraintText(const Any&) { return ""; }

std::string ConstraintText(const Range& r) {
  return "[" + ShortestText(r.min) + ", " + ShortestText(r.max) + "]";
}

std::string ConstraintText(const Length& l) { return std::to_string(l.n) + " numbers"; }

std::string ConstraintText(const OneOf& c) {
  std::string s;
  for (const std::string& choice : c.choices) s += (s.empty() ? "" : " | ") + choice;
  return s;
}

}  // namespace hmloco::app
