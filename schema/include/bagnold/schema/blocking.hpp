#pragma once
// The blocking analysis of a series (Flyvbjerg & Petersen, J. Chem. Phys. 91,
// 461 (1989)): the check that an error of the mean holds. Neighbouring values
// are averaged in pairs, again and again; while the values are correlated the
// standard error of the mean rises with each doubling of the block length,
// and once blocks are longer than the correlation time it stays on a
// plateau, which is then the error of the mean. A series too short to show
// the plateau says so: its error is not confirmed.
//
// The input is any series whose mean is wanted: raw samples or the block
// means a route already keeps (level 0 is the series as given, so a block
// length counts values of that series).
#include <cstddef>
#include <vector>

#include "bagnold/schema/estimate.hpp"

namespace bagnold::schema {

struct BlockingLevel {
  std::size_t block_length = 1;  // values of the input series per block
  std::size_t blocks = 0;
  double error = 0.0;        // standard error of the mean, blocks taken as independent
  double uncertainty = 0.0;  // its own standard error, error / sqrt(2 (blocks - 1))
};

struct Blocking {
  std::vector<BlockingLevel> levels;  // level k has blocks of 2^k values, while >= 2 blocks
  bool plateau = false;               // the criterion below holds at some level
  std::size_t plateau_level = 0;      // the first such level (meaningful when plateau)
  Estimate plateau_error;             // {error, its uncertainty} there; NaN without a plateau
};

// Levels with fewer blocks are shown but neither judge a plateau nor an
// understated error: their own uncertainty is above 41 %.
constexpr std::size_t kBlockingMinBlocks = 4;

// The blocking levels of series and its plateau. The plateau is the first
// level k that
//  1. is long enough that the bias of its error from the correlation left
//     between blocks is below the error's own statistical error: with B =
//     2^k and N values, B^3 > 2 N (error_k / error_0)^4 (Lee, Conduit, Nemec,
//     Lopez Rios & Drummond, Phys. Rev. E 83, 066706 (2011), the optimal
//     block length of a blocking analysis);
//  2. is confirmed by a doubling: level k + 1 exists with at least
//     kBlockingMinBlocks blocks (so level k has 8 or more);
//  3. is not followed by a rise: no later level of at least
//     kBlockingMinBlocks blocks exceeds level k's error by more than 2 of
//     that level's uncertainties;
//  4. is not a dip: no shorter level's error exceeds level k's by more than
//     2 of level k's uncertainties (for positively correlated values the
//     error does not fall as blocks lengthen, so a level far below a shorter
//     one meets 1 by chance; anticorrelated values get no plateau).
// Fewer than 2 values: no level. A series spanning only a few tens of
// correlation times can still show a plateau too early (AR(1), rho = 0.95,
// 1024 values, ~26 correlation times: a plateau in 48 % of series, at 0.72
// of the true error); error_understated still flags such a series' short-
// block error (94 % there).
Blocking blocking_analysis(const std::vector<double>& series);

// Whether a reported error of the series' mean is understated by the
// blocking levels: some level of at least kBlockingMinBlocks blocks exceeds
// it by more than 2 of that level's uncertainties (one-sided, ~2.3 % false
// alarms per level for a correct error). This judges an error whether or not
// a plateau is reached; NaN reported: false (nothing to judge).
bool error_understated(double reported_error, const Blocking& blocking);

// The check a summary records beside a reported error of a series' mean:
// the plateau's error with its uncertainty (NaN without a plateau) and
// whether the levels show the reported error understated. A series with a
// NaN value (a quantity not measured in some block) is not judged.
struct ErrorCheck {
  Estimate plateau;
  bool understated = false;
};
ErrorCheck check_error(const std::vector<double>& series, double reported_error);

}  // namespace bagnold::schema
