#pragma once
// The JSON summary of fix bagnold/slab, engine-independent so that the LAMMPS
// and LIGGGHTS adapters write byte-identical files for identical samples.
// Keys in a fixed order, numbers to 10 significant digits, null where not
// finite (docs/formats.md); `bagnold chute` parses it for either engine.
#include <cstddef>
#include <string>
#include <vector>

#include "bagnold/diagnostics/slab.hpp"
#include "bagnold/diagnostics/statistics.hpp"

namespace bagnold::diagnostics {

struct SlabRunInfo {
  std::size_t block_size = 1;
  long nevery = 1;
  double dt = 0.0;
  long long first_step = -1;  // -1: nothing sampled
  long long last_step = -1;
};

// Contact diagnostics sampled alongside the slabs (absent ones are omitted).
struct SlabContactSeries {
  const BlockSeries* z = nullptr;          // mean Z per sample
  const std::vector<double>* pz_sum = nullptr;  // sum over samples of P(Z)
  // Collision rate per sample (written beside Z): NaN samples where it is
  // not measured, which make their block's mean and the summary null.
  const BlockSeries* collision_rate = nullptr;
  const BlockSeries* force_ratio = nullptr;
  const BlockSeries* force_ratio_multi = nullptr;
};

// The whole JSON document (ends with a newline). averager's bulk is used as
// given: set it (e.g. from the free surface) before calling.
std::string slab_json(const SlabAverager& averager, const SlabRunInfo& run, const SlabContactSeries& contacts);

// Writes text to path atomically (schema::write_file_atomically); false on
// failure, with error naming the file and the cause.
bool write_file_atomically(const std::string& path, const std::string& text, std::string& error);
// Whether write_file_atomically(path, ...) can create its temporary file
// (checked at set-up, so that a run does not end with its result unwritten).
bool can_write_file_atomically(const std::string& path);

}  // namespace bagnold::diagnostics
