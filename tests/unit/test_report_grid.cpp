// bridge_scour's report grid (apps/bridge/report_grid.hpp): the reporting times of a run, the
// slots of its time-averaged diagnostics, and what an extension to a later end time may and may
// not continue from a checkpoint.
#include <bridge/report_grid.hpp>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

using namespace bridge;

namespace {

/// A checkpoint record set holding only the run's end time.
sph::io::CheckpointData checkpoint_of_end(Real end) {
  sph::io::CheckpointData d;
  d.put("bridge.end_time", end);
  return d;
}

}  // namespace

TEST_CASE("report grid: paper times within the run, then the end; fixed slots", "[bridge]") {
  const ReportGrid g(0, 12);
  CHECK(g.times == std::vector<Real>{1.8, 5, 10, 12});
  CHECK(g.slot == std::vector<std::size_t>{0, 1, 2, kEndSlot});
  CHECK(g.from[kEndSlot] == 10);  // the end's window starts at the last paper time before it
  CHECK(g.from[3] == 10);         // 15 s collects (10, 15] whether the run reaches it or not
  CHECK(g.used(3));
  const ReportGrid p(0, 15);
  CHECK(p.times == std::vector<Real>{1.8, 5, 10, 15});
  CHECK_FALSE(p.used(kEndSlot));  // the end is a paper time: no end slot
  const ReportGrid s(0, 1);
  CHECK(s.times == std::vector<Real>{1});
  CHECK(s.from[kEndSlot] == 0);
}

TEST_CASE("report grid: extending a run keeps what the longer run has at the checkpoint",
          "[bridge]") {
  std::vector<std::vector<Real>> profiles = {{0}, {1}, {2}};  // t = 0, 1.8 s, 12 s (old end)
  std::vector<Real> shear = {3, 4};
  int shear_n = 5;
  sph::BedProfileMean mean;
  mean.sum = {6};
  mean.samples = 7;
  const std::string none = "/nonexistent";
  SECTION("12 s -> 14 s: no paper time between, the end's bed shear carries over") {
    extend_report(checkpoint_of_end(12), ReportGrid(0, 14), 11.999, 1.0, profiles, shear, shear_n,
                  mean, none);
    CHECK(shear == std::vector<Real>{3, 4});
    CHECK(shear_n == 5);
    CHECK(mean.samples == 0);     // the 1 s before 14 s starts after the checkpoint
    CHECK(profiles.size() == 3);  // 0, 1.8, 5, 10 s reached: kept as they are (3 < 4 + 1)
  }
  SECTION("12 s -> 17 s: 15 s lies between, the end's window starts after the checkpoint") {
    extend_report(checkpoint_of_end(12), ReportGrid(0, 17), 11.999, 1.0, profiles, shear, shear_n,
                  mean, none);
    CHECK(shear == std::vector<Real>{0, 0});
    CHECK(shear_n == 0);
  }
  SECTION("a profile of the shorter run's own end is dropped") {
    std::vector<std::vector<Real>> p = {{0}, {1}, {2}};  // t = 0, 1.8 s, and the old end 2.2 s
    extend_report(checkpoint_of_end(2.2), ReportGrid(0, 5), 2.2, 1.0, p, shear, shear_n, mean,
                  none);
    CHECK(p.size() == 2);
  }
  SECTION("12 s -> 12.5 s: the 1 s mean before 12.5 s began before the checkpoint") {
    CHECK_THROWS_WITH(extend_report(checkpoint_of_end(12), ReportGrid(0, 12.5), 11.999, 1.0,
                                    profiles, shear, shear_n, mean, none),
                      Catch::Contains("extend to at least 12.999"));
    CHECK(mean.samples == 7);  // nothing changed
  }
  SECTION("14.5 s -> 15 s: a paper time, allowed although under 1 s away") {
    // The 15 s slot collected its window all along; only the unused end slot is cleared.
    CHECK_NOTHROW(extend_report(checkpoint_of_end(14.5), ReportGrid(0, 15), 14.499, 1.0, profiles,
                                shear, shear_n, mean, none));
    CHECK(shear_n == 0);
  }
}
