#pragma once
/// A Simulation's state in checkpoint records and back: every registered particle field (by its
/// registry name, so sediment, wall and evolving-h fields come along), the clock, the last step and
/// its limit, and the gate state. Restoring gives the saved state bit for bit, in the saved order;
/// the next step() bins and sorts it as the uninterrupted run would.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sph/integrate/time_step.hpp>
#include <sph/integrate/viscous_solve_stats.hpp>
#include <sph/io/checkpoint.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

template <class Sim>
void save_simulation(io::CheckpointData& d, const Sim& sim) {
  d.put_string("scene.physics_json", sim.options().identity);
  d.put("clock.time", sim.time());
  d.put("clock.dt", sim.last_dt());
  d.put("clock.steps", sim.steps());
  d.put("clock.limit_dt", sim.last_limit_dt());
  d.put("clock.limit", static_cast<std::int32_t>(sim.last_limit()));
  const auto& gates = sim.gates_removed();
  d.put_vector("clock.gates_removed", std::vector<std::uint8_t>(gates.begin(), gates.end()));
  const ViscousTotals& v = sim.viscous_totals();
  d.put("viscous.solves", v.solves);
  d.put("viscous.iterations", v.iterations);
  d.put("viscous.max_iterations", v.max_iterations);
  if (!sim.open_boundaries().empty()) {  // what the boundaries have let through
    std::vector<Real> shift, mass_in, mass_out;
    std::vector<long> entered, left;
    for (const auto& c : sim.open_boundaries().counters()) {
      shift.push_back(c.shift);
      entered.push_back(c.entered);
      left.push_back(c.left);
      mass_in.insert(mass_in.end(), c.mass_in.begin(), c.mass_in.end());
      mass_out.insert(mass_out.end(), c.mass_out.begin(), c.mass_out.end());
    }
    d.put_vector("open.shift", shift);
    d.put_vector("open.entered", entered);
    d.put_vector("open.left", left);
    d.put_vector("open.mass_in", mass_in);
    d.put_vector("open.mass_out", mass_out);
  }
  const auto& p = sim.particles();
  d.put("particles.count", p.size());
  d.put("particles.next_id", p.next_id());
  p.registry().for_each_bytes([&](const std::string& name, const void* data, std::size_t bytes) {
    d.put_bytes("field." + name, data, bytes);
  });
}

/// Throws std::runtime_error naming the checkpoint if it is of another scene or lacks a field.
template <class Sim>
void restore_simulation(const io::CheckpointData& d, Sim& sim) {
  if (d.get_string("scene.physics_json") != sim.options().identity)
    throw std::runtime_error("checkpoint '" + d.source +
                             "' is of another scene: only time.end, time.progress_interval and "
                             "[checkpoint] may change on --resume");
  auto& p = sim.particles();
  const auto n = d.get<Index>("particles.count");
  std::vector<std::string> names;
  p.registry().for_each_bytes(
      [&](const std::string& name, const void*, std::size_t) { names.push_back("field." + name); });
  for (const auto& [name, payload] : d.records())
    if (name.rfind("field.", 0) == 0 && std::find(names.begin(), names.end(), name) == names.end())
      throw std::runtime_error("checkpoint '" + d.source + "' has particle " + name +
                               ", which this scene does not register");
  p.registry_for_restart().restore_bytes(n, [&](const std::string& name, void* data,
                                                std::size_t bytes) {
    if (name == "id" && !d.has("field.id")) {  // a checkpoint of a build before ids: number them
      auto* id = static_cast<std::int32_t*>(data);
      for (Index i = 0; i < n; ++i) id[i] = static_cast<std::int32_t>(i);
      return;
    }
    const auto& b = d.bytes("field." + name);
    if (b.size() != bytes)
      throw std::runtime_error("checkpoint '" + d.source + "': field '" + name + "' has " +
                               std::to_string(b.size()) + " bytes, expected " +
                               std::to_string(bytes) + " for " + std::to_string(n) + " particles");
    if (bytes) std::memcpy(data, b.data(), bytes);
  });
  p.restore_next_id(d.has("particles.next_id") ? d.get<std::int32_t>("particles.next_id")
                                               : static_cast<std::int32_t>(n));
  ViscousTotals v;
  v.solves = d.get<long>("viscous.solves");
  v.iterations = d.get<long>("viscous.iterations");
  v.max_iterations = d.get<int>("viscous.max_iterations");
  sim.restore_viscous_totals(v);
  if (!sim.open_boundaries().empty()) {
    auto c = sim.open_boundaries().counters();
    const auto shift = d.get_vector<Real>("open.shift");
    const auto entered = d.get_vector<long>("open.entered");
    const auto left = d.get_vector<long>("open.left");
    const auto mass_in = d.get_vector<Real>("open.mass_in");
    const auto mass_out = d.get_vector<Real>("open.mass_out");
    const std::size_t phases = c.empty() ? 0 : c.front().mass_in.size();
    if (shift.size() != c.size() || mass_in.size() != c.size() * phases ||
        mass_out.size() != mass_in.size() || entered.size() != c.size() || left.size() != c.size())
      throw std::runtime_error("checkpoint '" + d.source + "' has the counters of " +
                               std::to_string(shift.size()) + " open boundaries, the scene has " +
                               std::to_string(c.size()));
    for (std::size_t b = 0; b < c.size(); ++b) {
      c[b].shift = shift[b];
      c[b].entered = entered[b];
      c[b].left = left[b];
      for (std::size_t k = 0; k < phases; ++k) {
        c[b].mass_in[k] = mass_in[b * phases + k];
        c[b].mass_out[k] = mass_out[b * phases + k];
      }
    }
    sim.restore_open_boundaries(std::move(c));
  }
  const auto gates = d.get_vector<std::uint8_t>("clock.gates_removed");
  sim.restore_clock(
      d.get<Real>("clock.time"), d.get<Real>("clock.dt"), d.get<long>("clock.steps"),
      {d.get<Real>("clock.limit_dt"), static_cast<DtLimit>(d.get<std::int32_t>("clock.limit"))},
      std::vector<bool>(gates.begin(), gates.end()));
}

}  // namespace sph
