// docs/config.md's reference tables are generated from the schema's key table: the doc in the
// repository must be what the schema gives (refresh_config_reference), so a key added to the
// schema without its doc row, or a doc row edited by hand, fails here.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sph/scene/config.hpp>
#include <sstream>
#include <string>

using namespace sph;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("docs/config.md reference tables are the schema's", "[config][docs]") {
  const std::string path = std::string(SPH_SOURCE_DIR) + "/docs/config.md";
  const std::string doc = read(path);
  REQUIRE(!doc.empty());
  const std::string fresh = refresh_config_reference(doc);
  if (fresh != doc) {
    const std::string expected = std::string(SPH_BIN_DIR) + "/config.md.expected";
    std::ofstream(expected) << fresh;
    FAIL("docs/config.md is not what the schema gives: cp " + expected + " " + path);
  }
  // Every table of the schema has its place in the doc.
  for (const char* t : {"top", "domain", "time", "gravity", "discretisation", "numerics", "phases",
                        "phases.hbp", "phases.carreau", "blocks", "walls", "gates", "output",
                        "checkpoint", "checks", "diagnostics", "neighbors"})
    CHECK(doc.find(std::string("<!-- schema: ") + t + " -->") != std::string::npos);
}

TEST_CASE("a reference row states the key's type, unit, default, range and meaning",
          "[config][docs]") {
  const std::string numerics = config_reference_table("numerics");
  CHECK(numerics.find("| `cfl` | float | | `0.2` | (0, 1] | acoustic CFL number |") !=
        std::string::npos);
  CHECK(numerics.find("| `dt` | float | s | `1e-5` | (0, 1] |") != std::string::npos);
  CHECK(numerics.find("| `viscous_max_iterations` | int | | `500` | [1, 100000] |") !=
        std::string::npos);
  const std::string hbp = config_reference_table("phases.hbp");
  CHECK(hbp.find("| `viscosity_cap` | float | Pa s | — | (0, 1e9] |") != std::string::npos);
  CHECK(config_reference_table("phases.carreau")
            .find("| `power_index` | float | | `0.5` | "
                  "[0.2, 1] |") != std::string::npos);
  CHECK_THROWS_AS(config_reference_table("bridge"), std::invalid_argument);
}
