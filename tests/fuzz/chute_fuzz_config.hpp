#pragma once
// The ED chute whose checkpoints seed the chute-checkpoint harness
// (make_seeds.cpp writes them, fuzz_ed_chute_checkpoint.cpp resumes them):
// resume refuses a checkpoint of other parameters before reading its state,
// so both use this one. Small (5 x 5 x 8 d) so the seed is a few kB.
#include "chute_ed.hpp"

namespace bagnold::fuzz {

inline apps::EdChuteConfig chute_fuzz_config() {
  apps::EdChuteConfig c;
  c.geometry = {5, 5, 8};
  c.exclude = 2;
  c.theta = 24;
  c.tc = 1.5717e-4;
  c.t_equil = 1;
  c.t_sample = 12;
  c.block_tau = 3;
  c.seed = 11;
  return c;
}

}  // namespace bagnold::fuzz
