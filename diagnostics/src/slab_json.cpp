#include "bagnold/diagnostics/slab_json.hpp"

#include <cmath>
#include <cstdio>

namespace bagnold::diagnostics {

namespace {

std::string integer(long long v) { return std::to_string(v); }

std::string estimate_json(const Estimate& e, std::size_t blocks) {
  return "{\"mean\": " + json_number(e.mean) + ", \"err\": " + json_number(e.error) +
         ", \"blocks\": " + std::to_string(blocks) + "}";
}

std::string estimate_json(const BlockSeries& series) {
  return estimate_json(series.result(), series.block_means().size());
}

// A series with unmeasured (NaN) samples has no estimate: null, 0 blocks.
std::string measured_json(const BlockSeries& series) {
  const Estimate e = series.result();
  return estimate_json(e, std::isfinite(e.mean) ? series.block_means().size() : 0);
}

template <class Get>
std::string column(const std::vector<SlabProfile>& prof, Get get) {
  std::string c;
  for (std::size_t k = 0; k < prof.size(); ++k) c += (k ? ", " : "") + json_number(get(prof[k]));
  return "[" + c + "]";
}

}  // namespace

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string slab_json(const SlabAverager& averager, const SlabRunInfo& run, const SlabContactSeries& contacts) {
  const auto prof = averager.profile();
  const auto s = averager.summary();
  const double surface = free_surface(prof);
  const SlabGrid& grid = averager.grid();
  const double time_sampled =
      run.first_step >= 0 ? static_cast<double>(run.last_step - run.first_step + run.nevery) * run.dt : 0.0;

  const std::size_t nblocks = averager.blocks();
  std::string out = "{\n";
  out += "  \"style\": \"bagnold/slab\",\n  \"status\": \"" + std::string(schema::to_string(s.status)) + "\",\n";
  if (s.status == Status::no_steady_state)
    out += "  \"status_reason\": \"fewer than " + std::to_string(StatusCriteria{}.min_blocks) + " blocks sampled\",\n";
  out += "  \"samples\": " + std::to_string(averager.samples()) + ",\n  \"blocks\": " +
         std::to_string(averager.blocks()) + ",\n  \"block_size\": " + std::to_string(run.block_size) +
         ",\n  \"nevery\": " + integer(run.nevery) + ",\n";
  out += "  \"dt\": " + json_number(run.dt) + ",\n  \"first_step\": " + integer(run.first_step) +
         ",\n  \"last_step\": " + integer(run.last_step) + ",\n  \"time_sampled\": " + json_number(time_sampled) +
         ",\n";
  out += "  \"ylo\": " + json_number(grid.y_lo) + ",\n  \"yhi\": " + json_number(grid.y_hi) + ",\n  \"nslab\": " +
         std::to_string(grid.slabs) + ",\n  \"surface\": " + json_number(surface) + ",\n";
  out += "  \"bulk\": [" + json_number(averager.bulk().lo) + ", " + json_number(averager.bulk().hi) + "],\n";
  out += "  \"phi\": " + estimate_json(s.phi, nblocks) + ",\n  \"ux\": " + estimate_json(s.ux, nblocks) + ",\n  \"gammadot\": " +
         estimate_json(s.gammadot, nblocks) + ",\n";
  out += "  \"Bxx\": " + estimate_json(s.bxx, nblocks) + ",\n  \"Byy\": " + estimate_json(s.byy, nblocks) + ",\n  \"Bzz\": " +
         estimate_json(s.bzz, nblocks) + ",\n  \"Bxy\": " + estimate_json(s.bxy, nblocks) + ",\n";
  out += "  \"stress_ratio\": " + estimate_json(s.stress_ratio, nblocks) + ",\n";
  out += "  \"ux_trend_per_block\": {\"slope\": " + json_number(s.ux_trend.slope) + ", \"err\": " +
         json_number(s.ux_trend.error) + "},\n";
  out += "  \"P\": [";
  for (int k = 0; k < 6; ++k) out += (k ? ", " : "") + json_number(s.mean.p[k]);
  out += "],\n";
  if (contacts.z != nullptr) {
    out += "  \"Z\": " + estimate_json(*contacts.z) + ",\n";
    std::string pz;
    if (contacts.pz_sum != nullptr)
      for (std::size_t k = 0; k < contacts.pz_sum->size(); ++k)
        pz += (k ? ", " : "") +
              json_number((*contacts.pz_sum)[k] / static_cast<double>(contacts.z->samples()));
    out += "  \"P_Z\": [" + pz + "],\n";
    if (contacts.collision_rate != nullptr)
      out += "  \"collision_rate\": " + measured_json(*contacts.collision_rate) + ",\n";
  }
  if (contacts.force_ratio != nullptr) {
    out += "  \"force_ratio\": " + estimate_json(*contacts.force_ratio) + ",\n";
    if (contacts.force_ratio_multi != nullptr)
      out += "  \"force_ratio_multi\": " + estimate_json(*contacts.force_ratio_multi) + ",\n";
  }
  // Bulk values of every completed block in time order: how a run relaxes
  // (e.g. a ladder stage after its k_n ramp) is read from these.
  const auto blocks = averager.block_bulk();
  auto block_column = [&](auto get) {
    std::string c;
    for (std::size_t k = 0; k < blocks.size(); ++k) c += (k ? ", " : "") + json_number(get(blocks[k]));
    return "[" + c + "]";
  };
  auto series_column = [](const std::vector<double>& v) {
    std::string c;
    for (std::size_t k = 0; k < v.size(); ++k) c += (k ? ", " : "") + json_number(v[k]);
    return "[" + c + "]";
  };
  out += "  \"block_series\": {\n";
  out += "    \"phi\": " + block_column([](const BulkValues& b) { return b.phi; }) + ",\n";
  out += "    \"ux\": " + block_column([](const BulkValues& b) { return b.ux; }) + ",\n";
  out += "    \"gammadot\": " + block_column([](const BulkValues& b) { return b.gammadot; }) + ",\n";
  out += "    \"Bxx\": " + block_column([](const BulkValues& b) { return b.bxx; }) + ",\n";
  out += "    \"Byy\": " + block_column([](const BulkValues& b) { return b.byy; }) + ",\n";
  out += "    \"Bzz\": " + block_column([](const BulkValues& b) { return b.bzz; }) + ",\n";
  out += "    \"Bxy\": " + block_column([](const BulkValues& b) { return b.bxy; }) + ",\n";
  if (contacts.z != nullptr) out += "    \"Z\": " + series_column(contacts.z->block_means()) + ",\n";
  if (contacts.collision_rate != nullptr)
    out += "    \"collision_rate\": " + series_column(contacts.collision_rate->block_means()) + ",\n";
  if (contacts.force_ratio != nullptr)
    out += "    \"force_ratio\": " + series_column(contacts.force_ratio->block_means()) + ",\n";
  out += "    \"stress_ratio\": " + block_column([](const BulkValues& b) { return b.stress_ratio; }) + "\n";
  out += "  },\n";
  out += "  \"profile\": {\n";
  out += "    \"y\": " + column(prof, [](const SlabProfile& p) { return p.y; }) + ",\n";
  out += "    \"phi\": " + column(prof, [](const SlabProfile& p) { return p.fields.phi; }) + ",\n";
  out += "    \"ux\": " + column(prof, [](const SlabProfile& p) { return p.fields.u[0]; }) + ",\n";
  out += "    \"gammadot\": " + column(prof, [](const SlabProfile& p) { return p.gammadot; }) + ",\n";
  const char* names[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  for (std::size_t k = 0; k < 6; ++k) {
    out += std::string("    \"Pkin_") + names[k] + "\": " +
           column(prof, [k](const SlabProfile& p) { return p.fields.p_kin[k]; }) + ",\n";
    out += std::string("    \"Pcon_") + names[k] + "\": " +
           column(prof, [k](const SlabProfile& p) { return p.fields.p_con[k]; }) + ",\n";
  }
  out += "    \"Byy\": " + column(prof, [](const SlabProfile& p) { return p.byy; }) + ",\n";
  out += "    \"Bxy\": " + column(prof, [](const SlabProfile& p) { return p.bxy; }) + "\n";
  out += "  }\n}\n";
  return out;
}

bool can_write_file_atomically(const std::string& path) {
  const std::string tmp = path + ".tmp";
  std::FILE* fp = std::fopen(tmp.c_str(), "w");
  if (fp == nullptr) return false;
  std::fclose(fp);
  std::remove(tmp.c_str());
  return true;
}

bool write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* fp = std::fopen(tmp.c_str(), "w");
  if (fp == nullptr) return false;
  const bool ok = std::fputs(text.c_str(), fp) >= 0;
  if (std::fclose(fp) != 0 || !ok) {
    std::remove(tmp.c_str());
    return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace bagnold::diagnostics
