// Uses one thing of each linked room: the schema's error model, the theory's
// g_c, the ED's box, and the analysis' result file (written and read back).
#include <cmath>
#include <cstdio>
#include <string>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/summary_file.hpp"
#include "bagnold/ed/initial_state.hpp"
#include "bagnold/schema/estimate.hpp"
#include "bagnold/theory/pair_distribution.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto e = bagnold::schema::block_estimate({1.0, 2.0, 3.0});
  const auto box = bagnold::ed::box_for(500, 0.55);
  bagnold::schema::ChuteSummary c;
  c.status = bagnold::schema::Status::steady;
  c.Z = {1.25, 0.5};
  {
    bagnold::analysis::ResultWriter w(argv[1], "chute");
    bagnold::analysis::write_summary(w, c, bagnold::schema::chute_fields());
    w.commit();
  }
  const auto back = bagnold::analysis::read_summary(bagnold::analysis::ResultFile::read(argv[1]),
                                                    bagnold::schema::chute_fields());
  std::printf("mean %g gc %.4f box %.4f Z %g +- %g\n", e.mean, bagnold::theory::gc_torquato(0.55), box.x, back.Z.mean,
              back.Z.error);
  return back.Z.mean == 1.25 && back.status == bagnold::schema::Status::steady ? 0 : 1;
}
