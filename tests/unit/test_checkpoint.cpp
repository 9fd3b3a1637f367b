// Checkpoint files: records round-trip exactly; a truncated file, a flipped byte, another format
// version or another file's header are refused with a message naming the file; list/prune keep
// the newest by step; a run checkpoint's wall-time record goes beside it and with it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sph/io/checkpoint.hpp>
#include <sph/scene/run.hpp>
#include <string>
#include <vector>

using namespace sph::io;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sph_test_checkpoint_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

CheckpointData sample() {
  CheckpointData d;
  d.put("time", 0.125);
  d.put("steps", 42L);
  d.put_vector("rho", std::vector<double>{1000.0, 1000.5, -0.0});
  d.put_vector("empty", std::vector<std::int32_t>{});
  d.put_string("scene", "{\"a\": 1}");
  return d;
}

}  // namespace

TEST_CASE("checkpoint records round-trip bit for bit", "[io][checkpoint]") {
  const auto dir = fresh_dir("roundtrip");
  const std::string path = (dir / checkpoint_name(7)).string();
  write_checkpoint(path, sample());
  CHECK_FALSE(fs::exists(path + ".tmp"));
  const CheckpointData r = read_checkpoint(path);
  CHECK(r.get<double>("time") == 0.125);
  CHECK(r.get<long>("steps") == 42);
  const auto rho = r.get_vector<double>("rho");
  REQUIRE(rho.size() == 3);
  CHECK(rho[1] == 1000.5);
  CHECK(std::signbit(rho[2]));
  CHECK(r.get_vector<std::int32_t>("empty").empty());
  CHECK(r.get_string("scene") == "{\"a\": 1}");
  CHECK_THROWS_WITH(r.bytes("nope"), Catch::Contains("has no record 'nope'"));
  CHECK_THROWS_WITH(r.get<int>("time"), Catch::Contains("record 'time' has 8 bytes, expected 4"));
}

TEST_CASE("damaged checkpoints are refused, naming the file and the damage", "[io][checkpoint]") {
  const auto dir = fresh_dir("damaged");
  const fs::path good = dir / "good.bin";
  write_checkpoint(good.string(), sample());
  const std::string b = bytes_of(good);
  struct Case {
    const char* name;
    std::string bytes;
    const char* message;
  };
  std::string flipped = b, version = b, magic = b;
  flipped[b.size() / 2] ^= 0x10;
  version[8] = 9;
  magic[0] = 'X';
  const std::vector<Case> cases = {
      {"truncated", b.substr(0, b.size() / 2), "truncated (no end marker)"},
      {"flipped", flipped, "checksum mismatch"},
      {"version_edited", version, "checksum mismatch"},  // the header is hashed too
      {"magic", magic, "no checkpoint header"},
      {"empty", "", "no checkpoint header"},
  };
  for (const auto& c : cases) {
    const fs::path p = dir / (std::string(c.name) + ".bin");
    write_bytes(p, c.bytes);
    INFO(c.name);
    CHECK_THROWS_WITH(read_checkpoint(p.string()),
                      Catch::Contains(p.string()) && Catch::Contains(c.message));
  }
  CHECK_THROWS_WITH(read_checkpoint((dir / "missing.bin").string()),
                    Catch::Contains("cannot open checkpoint"));
}

TEST_CASE("checkpoints are listed by step and pruned to the newest", "[io][checkpoint]") {
  const auto dir = fresh_dir("prune");
  for (long s : {5L, 120L, 30L, 7L})
    write_checkpoint((dir / checkpoint_name(s)).string(), sample());
  write_bytes(dir / "checkpoint_0000000999.bin.tmp", "half");  // a write that was killed
  write_bytes(dir / "notes.txt", "x");
  write_bytes(checkpoint_record_path((dir / checkpoint_name(5)).string()), "{}");  // pruned with it
  write_bytes(checkpoint_record_path((dir / checkpoint_name(120)).string()), "{}");  // kept with it
  auto all = list_checkpoints(dir.string());
  REQUIRE(all.size() == 4);
  CHECK(fs::path(all.front()).filename() == checkpoint_name(5));
  CHECK(fs::path(all.back()).filename() == checkpoint_name(120));
  prune_checkpoints(dir.string(), 2);
  all = list_checkpoints(dir.string());
  REQUIRE(all.size() == 2);
  CHECK(fs::path(all.front()).filename() == checkpoint_name(30));
  CHECK(fs::exists(dir / "notes.txt"));
  CHECK_FALSE(fs::exists(checkpoint_record_path((dir / checkpoint_name(5)).string())));
  CHECK(fs::exists(checkpoint_record_path((dir / checkpoint_name(120)).string())));
}

TEST_CASE("a run checkpoint's wall-time record lies beside it and is pruned with it",
          "[io][checkpoint]") {
  const auto dir = fresh_dir("wall_record");
  const auto bin = [&](long s) { return (dir / checkpoint_name(s)).string(); };
  sph::write_run_checkpoint(dir.string(), 10, sample(), 2, {}, 12.5);
  sph::write_run_checkpoint(dir.string(), 20, sample(), 2, {}, 31.25);
  CHECK(sph::checkpoint_wall_time(bin(10)) == 12.5);  // exact: a double through JSON
  CHECK(sph::checkpoint_wall_time(bin(20)) == 31.25);
  // The checkpoint itself is the same whatever the wall time (a resumed run's equal a straight
  // one's).
  sph::write_run_checkpoint((dir / "other").string(), 20, sample(), 2, {}, 99.0);
  CHECK(bytes_of(bin(20)) == bytes_of(dir / "other" / checkpoint_name(20)));
  write_bytes(checkpoint_record_path(bin(25)),
              "{\"wall_time_s\":1}");  // its checkpoint's write was killed
  sph::write_run_checkpoint(dir.string(), 30, sample(), 2, {}, 40.0);  // prunes step 10
  CHECK_FALSE(fs::exists(checkpoint_record_path(bin(25))));
  CHECK_FALSE(fs::exists(bin(10)));
  CHECK_FALSE(fs::exists(checkpoint_record_path(bin(10))));
  CHECK(std::isnan(sph::checkpoint_wall_time(bin(10))));
  // Unknown (a leg resumed from an earlier build's checkpoint): no record, and none left over.
  sph::write_run_checkpoint(dir.string(), 30, sample(), 2, {});
  CHECK(std::isnan(sph::checkpoint_wall_time(bin(30))));
  CHECK(list_checkpoints(dir.string()).size() == 2);
  CHECK(list_checkpoints((dir / "other").string()).size() == 1);
}
