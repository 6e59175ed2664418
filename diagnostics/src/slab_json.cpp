#include "bagnold/diagnostics/slab_json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>

#include <nlohmann/json.hpp>

#include "bagnold/schema/atomic_file.hpp"
#include "json_number.hpp"

namespace bagnold::diagnostics {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return detail::json_number(v); }

Json estimate_json(const Estimate& e, std::size_t blocks) {
  return {{"mean", number(e.mean)}, {"err", number(e.error)}, {"blocks", blocks}};
}

Json estimate_json(const BlockSeries& series) { return estimate_json(series.result(), series.block_means().size()); }

// A series with unmeasured (NaN) samples has no estimate: null, 0 blocks.
Json measured_json(const BlockSeries& series) {
  const Estimate e = series.result();
  return estimate_json(e, std::isfinite(e.mean) ? series.block_means().size() : 0);
}

template <class T, class Get>
Json column(const std::vector<T>& rows, Get get) {
  Json c = Json::array();
  for (const auto& r : rows) c.push_back(number(get(r)));
  return c;
}

Json numbers(const std::vector<double>& v) {
  return column(v, [](double x) { return x; });
}

Json block_series(const SlabAverager& averager, const SlabContactSeries& contacts) {
  const auto blocks = averager.block_bulk();
  Json j = Json::object();
  j["phi"] = column(blocks, [](const BulkValues& b) { return b.phi; });
  j["ux"] = column(blocks, [](const BulkValues& b) { return b.ux; });
  j["gammadot"] = column(blocks, [](const BulkValues& b) { return b.gammadot; });
  j["Bxx"] = column(blocks, [](const BulkValues& b) { return b.bxx; });
  j["Byy"] = column(blocks, [](const BulkValues& b) { return b.byy; });
  j["Bzz"] = column(blocks, [](const BulkValues& b) { return b.bzz; });
  j["Bxy"] = column(blocks, [](const BulkValues& b) { return b.bxy; });
  if (contacts.z != nullptr) j["Z"] = numbers(contacts.z->block_means());
  if (contacts.collision_rate != nullptr) j["collision_rate"] = numbers(contacts.collision_rate->block_means());
  if (contacts.force_ratio != nullptr) j["force_ratio"] = numbers(contacts.force_ratio->block_means());
  j["stress_ratio"] = column(blocks, [](const BulkValues& b) { return b.stress_ratio; });
  return j;
}

Json profile(const std::vector<SlabProfile>& prof, const std::vector<SlabAverager::SlabErrors>& err) {
  Json j = Json::object();
  j["y"] = column(prof, [](const SlabProfile& p) { return p.y; });
  j["phi"] = column(prof, [](const SlabProfile& p) { return p.fields.phi; });
  j["ux"] = column(prof, [](const SlabProfile& p) { return p.fields.u[0]; });
  j["gammadot"] = column(prof, [](const SlabProfile& p) { return p.gammadot; });
  const char* names[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  for (std::size_t k = 0; k < 6; ++k) {
    j[std::string("Pkin_") + names[k]] = column(prof, [k](const SlabProfile& p) { return p.fields.p_kin[k]; });
    j[std::string("Pcon_") + names[k]] = column(prof, [k](const SlabProfile& p) { return p.fields.p_con[k]; });
  }
  j["Byy"] = column(prof, [](const SlabProfile& p) { return p.byy; });
  j["Bxy"] = column(prof, [](const SlabProfile& p) { return p.bxy; });
  // The local rheology slab by slab: each slab's stress ratio, and the block
  // errors of the columns it is read from.
  j["mu"] = column(prof, [](const SlabProfile& p) { return p.p[1] != 0 ? -p.p[3] / p.p[1] : std::nan(""); });
  j["phi_err"] = column(err, [](const SlabAverager::SlabErrors& e) { return e.phi; });
  j["gammadot_err"] = column(err, [](const SlabAverager::SlabErrors& e) { return e.gammadot; });
  j["Byy_err"] = column(err, [](const SlabAverager::SlabErrors& e) { return e.byy; });
  j["Bxy_err"] = column(err, [](const SlabAverager::SlabErrors& e) { return e.bxy; });
  j["mu_err"] = column(err, [](const SlabAverager::SlabErrors& e) { return e.stress_ratio; });
  return j;
}

}  // namespace

std::string slab_json(const SlabAverager& averager, const SlabRunInfo& run, const SlabContactSeries& contacts) {
  const auto prof = averager.profile();
  const auto s = averager.summary();
  const SlabGrid& grid = averager.grid();
  const double time_sampled =
      run.first_step >= 0 ? static_cast<double>(run.last_step - run.first_step + run.nevery) * run.dt : 0.0;
  const std::size_t nblocks = averager.blocks();

  Json j = Json::object();
  j["style"] = "bagnold/slab";
  j["status"] = schema::to_string(s.status);
  if (s.status == Status::no_steady_state)
    j["status_reason"] = "fewer than " + std::to_string(StatusCriteria{}.min_blocks) + " blocks sampled";
  j["samples"] = averager.samples();
  j["blocks"] = averager.blocks();
  j["block_size"] = run.block_size;
  j["nevery"] = run.nevery;
  j["dt"] = number(run.dt);
  j["first_step"] = run.first_step;
  j["last_step"] = run.last_step;
  j["time_sampled"] = number(time_sampled);
  j["ylo"] = number(grid.y_lo);
  j["yhi"] = number(grid.y_hi);
  j["nslab"] = grid.slabs;
  j["surface"] = number(free_surface(prof));
  j["bulk"] = {number(averager.bulk().lo), number(averager.bulk().hi)};
  j["phi"] = estimate_json(s.phi, nblocks);
  j["ux"] = estimate_json(s.ux, nblocks);
  j["gammadot"] = estimate_json(s.gammadot, nblocks);
  j["Bxx"] = estimate_json(s.bxx, nblocks);
  j["Byy"] = estimate_json(s.byy, nblocks);
  j["Bzz"] = estimate_json(s.bzz, nblocks);
  j["Bxy"] = estimate_json(s.bxy, nblocks);
  j["stress_ratio"] = estimate_json(s.stress_ratio, nblocks);
  j["ux_trend_per_block"] = {{"slope", number(s.ux_trend.mean)}, {"err", number(s.ux_trend.error)}};
  j["P"] = column(std::vector<double>(std::begin(s.mean.p), std::end(s.mean.p)), [](double x) { return x; });
  if (contacts.z != nullptr) {
    j["Z"] = estimate_json(*contacts.z);
    Json pz = Json::array();
    if (contacts.pz_sum != nullptr)
      for (double sum : *contacts.pz_sum) pz.push_back(number(sum / static_cast<double>(contacts.z->samples())));
    j["P_Z"] = pz;
    if (contacts.collision_rate != nullptr) j["collision_rate"] = measured_json(*contacts.collision_rate);
  }
  if (contacts.force_ratio != nullptr) {
    j["force_ratio"] = estimate_json(*contacts.force_ratio);
    if (contacts.force_ratio_multi != nullptr) j["force_ratio_multi"] = estimate_json(*contacts.force_ratio_multi);
  }
  // Bulk values of every completed block in time order: how a run relaxes
  // (e.g. a ladder stage after its k_n ramp) is read from these.
  j["block_series"] = block_series(averager, contacts);
  j["profile"] = profile(prof, averager.slab_errors());
  return j.dump(2) + "\n";
}

bool can_write_file_atomically(const std::string& path) {
  const std::string tmp = path + ".tmp";
  std::FILE* fp = std::fopen(tmp.c_str(), "w");
  if (fp == nullptr) return false;
  std::fclose(fp);
  std::remove(tmp.c_str());
  return true;
}

bool write_file_atomically(const std::string& path, const std::string& text, std::string& error) {
  try {
    schema::write_file_atomically(path, text);
    return true;
  } catch (const schema::WriteError& e) {
    error = e.what();
    return false;
  }
}

}  // namespace bagnold::diagnostics
