#include "bagnold/schema/format.hpp"

#include <cstdio>

namespace bagnold::schema {

std::string format_number(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace bagnold::schema
