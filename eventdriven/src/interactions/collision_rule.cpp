#include "bagnold/ed/interactions/collision_rule.hpp"

#include <string>

#include "bagnold/ed/error.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {

void check_restitution(double en, double et) {
  if (!(en > 0.0 && en <= 1.0))
    throw InvalidInput("e_n = " + schema::format_number(en) + " is outside the valid range 0 < e_n <= 1");
  if (!(et >= -1.0 && et <= 1.0))
    throw InvalidInput("e_t = " + schema::format_number(et) + " is outside the valid range -1 <= e_t <= 1");
}

}  // namespace bagnold::ed
