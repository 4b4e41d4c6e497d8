// `penumbra merge`: the tiles of a still (render --tile I/N) joined into the whole EXR.
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/output_paths.h"
#include "app/tiles.h"
#include "core/error.h"
#include "core/image_io.h"

namespace penumbra::app {

CLI::App* addMergeCommand(CLI::App& cli, MergeOptions& o) {
  CLI::App* c = cli.add_subcommand("merge", "join the tiles of a still (render --tile I/N) into the whole EXR");
  c->add_option("tiles", o.tiles, "the tiles' EXR files, in any order")->required();
  c->add_option("--out", o.out, "the whole image: FILE.exr")->required();
  return c;
}

int runMerge(MergeOptions& o) {
  if (std::filesystem::path(o.out).extension() != ".exr") throw InputError(o.out + ": --out must end in .exr");
  checkOutputFiles({{"--out", o.out}}, o.tiles);  // never a tile, nor a folder
  const Image whole = mergeTiles(o.tiles);
  writeExr(o.out, whole);  // atomically: a failed merge leaves no file
  std::printf("%s\n", o.out.c_str());
  return 0;
}

}  // namespace penumbra::app
