#ifndef LMP_BAGNOLD_PARSE_ARGS_H
#define LMP_BAGNOLD_PARSE_ARGS_H

// Argument parsing for the bagnold/ styles in LIGGGHTS, with the messages of
// the LAMMPS side (LIGGGHTS' force->numeric() reports neither the argument
// nor the style). Every error names the style, the argument and its range.

#include <string>

namespace LAMMPS_NS {
class LAMMPS;

namespace BagnoldArgs {

// A floating-point number, or error->all "<who>: <what> = <text> is not a number".
double number(LAMMPS *lmp, const std::string &who, const std::string &what, const std::string &text);
// An integer, or error->all "<who>: <what> = <text> is not an integer".
int integer(LAMMPS *lmp, const std::string &who, const std::string &what, const std::string &text);
// yes/no (also on/off, true/false, 1/0).
bool yes_no(LAMMPS *lmp, const std::string &who, const std::string &what, const std::string &text);
// error->all(who + ": " + message).
[[noreturn]] void fail(LAMMPS *lmp, const std::string &who, const std::string &message);

}    // namespace BagnoldArgs
}    // namespace LAMMPS_NS

#endif
