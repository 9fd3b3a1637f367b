// A code that builds libsph as its subproject: reads the scene file named on its command line
// with the library and prints what it read (the library is linked, not only its headers seen).
#include <cstdio>
#include <sph/scene/config.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: subproject_consumer SCENE.toml\n");
    return 1;
  }
  const sph::SceneConfig cfg = sph::load_scene_config(argv[1]);
  std::printf("subproject consumer: %s: dx = %g m, h = %g m, %zu block(s), %zu phase(s)\n",
              cfg.source.c_str(), cfg.discretisation.dx, cfg.h(), cfg.blocks.size(),
              cfg.phases.size());
  return cfg.blocks.empty() || cfg.discretisation.dx <= 0 ? 1 : 0;
}
