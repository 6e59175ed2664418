#pragma once
// How a number is written in a message, an identity or a table cell: printf's
// %.<digits>g ("nan" and "inf" as printf spells them). One spelling for every
// room, so a value named in an error reads as it does in the report.
#include <string>

namespace bagnold::schema {

std::string format_number(double v, int digits = 6);

}  // namespace bagnold::schema
