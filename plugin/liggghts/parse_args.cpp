#include "parse_args.h"

#include <cerrno>
#include <cstdlib>

#include "error.h"
#include "lammps.h"

using namespace LAMMPS_NS;

void BagnoldArgs::fail(LAMMPS *lmp, const std::string &who, const std::string &message)
{
  lmp->error->all(FLERR, (who + ": " + message).c_str());
  std::abort();    // error->all does not return (LIGGGHTS is built without exceptions)
}

double BagnoldArgs::number(LAMMPS *lmp, const std::string &who, const std::string &what, const std::string &text)
{
  char *end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || errno == ERANGE)
    fail(lmp, who, what + " = " + text + " is not a number");
  return v;
}

int BagnoldArgs::integer(LAMMPS *lmp, const std::string &who, const std::string &what, const std::string &text)
{
  char *end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end == nullptr || *end != '\0' || errno == ERANGE || v < -2147483647L || v > 2147483647L)
    fail(lmp, who, what + " = " + text + " is not an integer");
  return static_cast<int>(v);
}

bool BagnoldArgs::yes_no(LAMMPS *lmp, const std::string &who, const std::string &what, const std::string &text)
{
  if (text == "yes" || text == "on" || text == "true" || text == "1") return true;
  if (text == "no" || text == "off" || text == "false" || text == "0") return false;
  fail(lmp, who, what + " = " + text + " must be yes or no");
}
